#pragma once
// Glenohumeral stability as rows of the activation problem (SPEC §10; docs/joint_loads.md):
// the force the humeral head presses on the glenoid, f (glenoid frame, joint_reactions.hpp),
// must point into the glenoid inside DAS3's elliptical cone (θ/a_y)² + (φ/a_z)² <= 1 (Blana et
// al. 2008; Chadwick et al. 2014: a_y = 44.37°, a_z = 38.55°, the model file's glenoid block),
// and compress the joint (f · x >= 0).
//
// f is affine in the activations: the weights and the hand load give f₀, each line l adds
// a_l F_max,l c_l, with c_l the sum of its unit-tension contact forces on the bodies distal to
// GH (the same sums as the joint reactions). The cone is replaced by the polyhedral cone spanned
// by glenoid_polygon_sides directions on its boundary (equally spaced in the ellipse's
// parameter), i.e. a polygon inscribed in it: each side is a plane n_k · f >= 0 through the
// apex, so the rows are linear,
//
//   -n_kᵀ C a <= n_k · f₀     (k = 1..sides),     -xᵀ C a <= x · f₀     (compression)
//
// in newtons (n_k unit normals). Inscribed: every force the rows admit is inside the cone; the
// cone's boundary lies at most polygon_angular_error() outside the polygon.
#include <vector>

#include <Eigen/Core>

#include "sinew/loads/joint_reactions.hpp"
#include "sinew/loads/static_torques.hpp"
#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"
#include "sinew/optimisation/dense_lp.hpp"
#include "sinew/optimisation/problem.hpp"

namespace sinew {

constexpr int glenoid_polygon_sides = 16;

// The rows a model with a glenoid adds (sides + compression), 0 without one.
int glenoid_stability_rows(const Model& model);

// The boundary direction of the cone at ellipse parameter ψ (θ = a_y sin ψ, φ = a_z cos ψ),
// glenoid frame (x normal, y superior, z anterior).
Vec3 glenoid_rim_direction(const Glenoid& glenoid, double psi);

// The largest angle (rad) by which the cone's boundary lies outside the inscribed polygon of
// `sides` sides (sampled finely along each side's arc).
double polygon_angular_error(const Glenoid& glenoid, int sides);

// How far a force direction lies outside the cone, in degrees of DAS3's polar angles: along
// the ray from the normal through (θ, φ), r (1 - 1/√e) with r = |(θ, φ)| and e the ellipse
// value; 0 inside. (A force that pulls the head out of the socket has |φ| > 90°: far outside.)
double degrees_outside_rim(const GlenoidLoad& load);

struct GlenoidStability {
  int first_row = 0;                                 // the rows' first row in G a <= g
  Eigen::Matrix<double, Eigen::Dynamic, 3> normals;  // [sides + 1 x 3] unit, glenoid frame; last: x
  Eigen::Matrix<double, 3, Eigen::Dynamic> per_activation;  // [3 x lines] C, N per unit activation
  std::vector<char> humeral;                         // [bodies] distal to GH (the head passes its loads on)
  Vec3 loads_force = Vec3::Zero();                   // f₀, N, glenoid frame
  // The nearest reachable force of an unstable request (nearest_glenoid_force): an LP
  // min t s.t. A a = τ, G a - t + s = g, on [a, t, s].
  DenseLp nearest_lp;
  Eigen::MatrixXd nearest_e;
  Eigen::VectorXd nearest_b, nearest_c, nearest_lower, nearest_upper;
};

// Sized for `model` (needs model.glenoid.enabled) and `axes` constrained axes; the rows go to
// G a <= g from row `first_row` on.
GlenoidStability make_glenoid_stability(const Model& model, int axes, int first_row = 0);

// Writes the stability rows of the evaluated posture into problem.inequality_matrix and
// inequality_bounds (grown once to hold them), with the loads the torques were computed from
// (hand load, and the weights if `weights`). Allocation-free once sized.
void fill_glenoid_stability(const Model& model, const Data& data, const HandLoad& hand, bool weights,
                            GlenoidStability& stability, ActivationProblem& problem);

// The glenoid load at activations a (f₀ + C a).
GlenoidLoad glenoid_load_at(const Model& model, const GlenoidStability& stability, const Eigen::VectorXd& a);

// For a request whose torques are reachable but not inside the cone: the activations that meet
// the torques with the force least outside the polygon (the largest side violation in N,
// minimised, an LP; other inequality rows of the problem are left out), and its glenoid load.
// Returns false if the LP fails.
bool nearest_glenoid_force(const Model& model, GlenoidStability& stability, const ActivationProblem& problem,
                           Eigen::VectorXd& activations, GlenoidLoad& load);

}  // namespace sinew
