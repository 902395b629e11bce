#pragma once
// The shoulder girdle in equilibrium (SPEC §10; docs/joint_loads.md "The girdle in
// equilibrium"): the clavicle and the scapula balanced about all three SC and all three AC axes,
// with the thorax pressing on the scapula at the two guide points (TS, AI), as the Delft shoulder
// model (van der Helm 1994, J Biomech 27:551) and DAS3 (Chadwick et al. 2014, IEEE TBME 61:1947)
// hold it: a force f_k >= 0 along the thorax ellipsoid's outward normal n_k at guide point p_k.
// The seed balances SC about x and z only and leaves the AC moments out.
//
// The clavicle's axial rotation (SC.y) stays free by default, as in the seed: no line of the
// 35 crosses SC to turn the clavicle about its long axis against the others' pull: over 200
// random postures of the default model with 2.4 kg and a random hand load, 58 are solvable with
// SC.y balanced too, 173 with SC.y free, 177 with the seed's seven axes
// (girdle_equilibrium_test.cpp, SolvedGirdleClosesBodyByBody). In the body the conoid and
// costoclavicular ligaments carry that moment (DAS3 and AnyBody model the conoid,
// reference/shoulder_data.md §6); SC's reaction reports it. `balance_clavicle_axial` adds it.
//
// Each contact force adds b_ck = n_k · v_c(p_k) N·m per N to the generalised force of every
// coordinate c whose joint carries the scapula (v_c the coordinate's motion,
// Data::coordinate_motion), so the girdle's equations are  A_g a + B f = τ_g  (g: the six SC and
// AC coordinates). The two contact forces are eliminated: two pivot coordinates P (the pair of
// girdle coordinates where B_P is best conditioned at the posture the equilibrium is made for;
// AC.y and AC.z on the default model) give
//
//   f = B_P⁻¹ (τ_P − A_P a),
//
// and each other girdle coordinate i becomes the row  (A_i − K_i A_P) a = τ_i − K_i τ_P,
// K_i = B_i B_P⁻¹, of the activation problem beside GH, UH and UR; f >= 0 becomes the two
// inequality rows  B_P⁻¹ A_P a <= B_P⁻¹ τ_P  (N). The residual of row i is that of equation i
// with the contact forces included, and the elimination is exact while B_P is regular (over 2000
// random postures of the default model, |det B_P| >= 0.50 σ₁σ₂ of B for P = AC.y, AC.z), so the
// solver, its checks and its certificates see an ordinary problem with inequalities.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "sinew/loads/joint_reactions.hpp"
#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"
#include "sinew/optimisation/problem.hpp"

namespace sinew {

inline constexpr int girdle_contact_rows = 2;  // f_TS >= 0, f_AI >= 0

// Below this |det B_P| / (σ₁σ₂) the contact forces are not determined by the pivot equations.
inline constexpr double kGirdlePivotConditioning = 1e-3;

struct GirdleEquilibrium {
  std::array<int, 2> pivot{-1, -1};  // coordinates whose balance gives the contact forces
  std::vector<int> axes;             // the problem's rows: the other girdle coordinates, then the
                                     // user coordinates of the joints distal to the scapula
  std::vector<bool> girdle;          // [n_coordinates] the joint carries the scapula and its
                                     // coordinate is balanced (SC.y only if asked)
  int first_inequality = 0;          // the contact rows' first row in G a <= g
  // Filled per posture by fill_girdle_equilibrium:
  Eigen::Matrix<double, Eigen::Dynamic, 2> contact_torques;  // [n_coordinates x 2] B, N·m per N
  Eigen::Matrix2d pivot_inverse = Eigen::Matrix2d::Zero();   // B_P⁻¹, 1/m
  Eigen::Matrix<double, 2, Eigen::Dynamic> pivot_torque_per_activation;  // [2 x lines] A_P, N·m
  Eigen::Vector2d pivot_torques = Eigen::Vector2d::Zero();   // τ_P, N·m
  Eigen::VectorXd row_offsets;       // [axes] K_i τ_P (girdle rows; 0 for the others), N·m:
                                     // row i's right-hand side is τ_i minus this
  ThoraxContact contact;             // guide points and outward normals (world); forces on solving
  double conditioning = 0.0;         // |det B_P| / (σ₁σ₂) at the last posture
};

// True when the model has the scapulothoracic contact (Model::scapulothoracic.enabled).
bool has_girdle_equilibrium(const Model& model);

// Chooses the pivots at the evaluated posture in `data` and lists the rows. The contact rows
// go to G a <= g at `first_inequality`. SC.y is balanced only if `balance_clavicle_axial`.
// Needs has_girdle_equilibrium(model).
GirdleEquilibrium make_girdle_equilibrium(const Model& model, const Data& data, int first_inequality,
                                          bool balance_clavicle_axial = false);

// After fill_activation_problem(model, data, girdle.axes, torques, problem) (torques indexed by
// coordinate, N·m): eliminates the contact forces from the girdle rows and writes the contact
// rows into G (sized beforehand to hold them). Returns false when B_P is singular at this
// posture (conditioning below kGirdlePivotConditioning): the rows are then not written.
// Allocation-free.
bool fill_girdle_equilibrium(const Model& model, const Data& data, const Eigen::VectorXd& torques,
                             GirdleEquilibrium& girdle, ActivationProblem& problem);

// The contact forces (N, >= 0 for a solution) at activations a: B_P⁻¹ (τ_P − A_P a); also
// writes them, as world vectors, into girdle.contact.forces.
Eigen::Vector2d thorax_contact_forces(GirdleEquilibrium& girdle, const Eigen::VectorXd& activations);

// The outward unit normal of the model's thorax ellipsoid at a world point near its surface.
Vec3 thorax_normal(const Model& model, const Data& data, const Vec3& point);

}  // namespace sinew
