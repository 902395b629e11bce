#pragma once
// The shoulder girdle in equilibrium (SPEC §10; docs/joint_loads.md "The girdle in
// equilibrium"): the clavicle and the scapula balanced about all three SC and all three AC axes,
// with the thorax pressing on the scapula at the two guide points (TS, AI), as the Delft shoulder
// model (van der Helm 1994, J Biomech 27:551) and DAS3 (Chadwick et al. 2014, IEEE TBME 61:1947)
// hold it: a force f_k >= 0 along the thorax ellipsoid's outward normal n_k at guide point p_k;
// and, where the model has it (Model::scapulothoracic.conoid) and unless left out, the conoid ligament pulling the
// scapula towards the clavicle with a tension t >= 0 along its line, as AnyBody holds it (a
// reaction of unknown size; DAS3 makes it a spring, reference/shoulder_data.md §6). These are the
// girdle's supports. The seed balances SC about x and z only and leaves the AC moments out.
//
// The clavicle's axial rotation is SC.x (clavicle_axial_coordinate: its axis lies 7.7 deg from
// the clavicle's SC-to-AC line at the default posture, SC.y's 86 deg: SC.y is the protraction).
// Without the ligament the muscles and the contact can seldom hold all six girdle moments: over
// 200 random postures of the default model with 2.4 kg and a random hand load (15 N per axis),
// 62 are solvable with all six balanced, 177 with SC.x free, 176 with SC.y free, 178 with the
// seed's seven axes (girdle_equilibrium_test.cpp, SolvedGirdleClosesBodyByBody, prints them).
// Without the ligament SC.y, the protraction, stays free (the seed's problem frees SC.x, the
// axial rotation, instead: its clavicle frame has y along the clavicle).
//
// The ligament joins the clavicle to the scapula, so it adds nothing to the SC equations (an SC
// rotation moves both its ends together) and enters the AC ones. With it all six are balanced:
// 177 of the same 200 postures are solvable, the ligament pulling up to 472 N; so it is held by
// default (optimisation/static_optimisation.hpp).
//
// Each support s adds b_cs N·m per N to the generalised force of every balanced girdle
// coordinate c: n_k · v_c(p_k) for a contact force (v_c the coordinate's motion,
// Data::coordinate_motion), u · v_c(i) − u · v_c(o) for the ligament (u the unit pull on the
// scapula, from its insertion i towards its origin o; the second term only where c moves the
// clavicle), which is −∂L/∂q_c of the ligament's length L. So the girdle's equations are
// A_g a + B s = τ_g (g: the SC and AC coordinates). The r supports are eliminated: r pivot
// coordinates P (those where B_P is best conditioned at the posture the equilibrium is made for;
// AC.z and AC.y on the default model, and SC.x with the ligament) give
//
//   s = B_P⁻¹ (τ_P − A_P a),
//
// and each other girdle coordinate i becomes the row  (A_i − K_i A_P) a = τ_i − K_i τ_P,
// K_i = B_i B_P⁻¹, of the activation problem beside GH, UH and UR; s >= 0 becomes the r
// inequality rows  B_P⁻¹ A_P a <= B_P⁻¹ τ_P  (N). The residual of row i is that of equation i
// with the supports included, and the elimination is exact while B_P is regular, so the
// solver, its checks and its certificates see an ordinary problem with inequalities.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "sinew/loads/joint_reactions.hpp"
#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"
#include "sinew/optimisation/problem.hpp"

namespace sinew {

inline constexpr int kGirdleMaxSupports = 3;  // f_TS, f_AI, the conoid's tension
inline constexpr int kGirdleContactSupports = 2;

// Below this |det B_P| / (σ₁…σ_r) the supports are not determined by the pivot equations.
inline constexpr double kGirdlePivotConditioning = 1e-3;

// Fixed-capacity storage (no allocation on the hot path) for the r <= 3 supports.
using SupportVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kGirdleMaxSupports, 1>;
using SupportSquare = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kGirdleMaxSupports, kGirdleMaxSupports>;

struct GirdleEquilibrium {
  int supports = kGirdleContactSupports;  // r: TS, AI, and the conoid if held
  bool conoid = false;                    // the conoid's tension is the third support
  std::array<int, kGirdleMaxSupports> pivot{-1, -1, -1};  // [r] coordinates whose balance gives the supports
  std::vector<int> axes;             // the problem's rows: the other girdle coordinates, then the
                                     // user coordinates of the joints distal to the scapula
  std::vector<bool> girdle;          // [n_coordinates] the joint carries the scapula and its
                                     // coordinate is balanced (all but free_coordinate)
  int free_coordinate = -1;          // a girdle coordinate left unbalanced; -1: none
  int first_inequality = 0;          // the support rows' first row in G a <= g
  // Filled per posture by fill_girdle_equilibrium:
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, Eigen::Dynamic, kGirdleMaxSupports>
      support_torques;               // [n_coordinates x r] B, N·m per N (columns TS, AI, conoid)
  SupportSquare pivot_inverse;       // [r x r] B_P⁻¹, 1/m
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kGirdleMaxSupports, Eigen::Dynamic>
      pivot_torque_per_activation;   // [r x lines] A_P, N·m
  SupportVector pivot_torques;       // [r] τ_P, N·m
  Eigen::VectorXd row_offsets;       // [axes] K_i τ_P (girdle rows; 0 for the others), N·m:
                                     // row i's right-hand side is τ_i minus this
  ThoraxContact contact;             // guide points, normals, the ligament's ends (world); forces on solving
  double conditioning = 0.0;         // |det B_P| / (σ₁…σ_r) at the last posture
};

// True when the model has the scapulothoracic contact (Model::scapulothoracic.enabled).
bool has_girdle_equilibrium(const Model& model);

// The clavicle's axial rotation: of the coordinates of the joint carrying the clavicle (SC), the
// one whose axis at the evaluated posture in `data` lies closest to the clavicle's long axis,
// the line from that joint's centre to the centre of the joint carrying the scapula (AC). On the
// default model SC.x (docs/conventions.md; girdle_equilibrium_test.cpp measures the angles).
// -1 if the model has no such pair of joints.
int clavicle_axial_coordinate(const Model& model, const Data& data);

// Chooses the pivots at the evaluated posture in `data` and lists the rows. The support rows
// go to G a <= g at `first_inequality`. Every coordinate of the joints carrying the scapula is
// balanced but `free_coordinate` (-1: none). The conoid's tension is a support if `conoid` and
// the model has the ligament. Needs has_girdle_equilibrium(model).
GirdleEquilibrium make_girdle_equilibrium(const Model& model, const Data& data, int first_inequality,
                                          int free_coordinate, bool conoid);

// After fill_activation_problem(model, data, girdle.axes, torques, problem) (torques indexed by
// coordinate, N·m): eliminates the supports from the girdle rows and writes the support rows
// into G (sized beforehand to hold them). Returns false when B_P is singular at this posture
// (conditioning below kGirdlePivotConditioning): the rows are then not written.
// Allocation-free.
bool fill_girdle_equilibrium(const Model& model, const Data& data, const Eigen::VectorXd& torques,
                             GirdleEquilibrium& girdle, ActivationProblem& problem);

// The supports (N, >= 0 for a solution: f_TS, f_AI, then the conoid's tension) at activations a:
// B_P⁻¹ (τ_P − A_P a); also writes them, as world vectors, into girdle.contact.
SupportVector girdle_supports(GirdleEquilibrium& girdle, const Eigen::VectorXd& activations);

// The outward unit normal of the model's thorax ellipsoid at a world point near its surface.
Vec3 thorax_normal(const Model& model, const Data& data, const Vec3& point);

// The conoid's length (m) at the evaluated posture in `data`. Needs model.scapulothoracic.conoid.enabled.
double conoid_length(const Model& model, const Data& data);

}  // namespace sinew
