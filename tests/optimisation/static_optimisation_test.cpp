// Static optimisation as `sinew pose` solves it (static_optimisation.hpp): the girdle in
// equilibrium on the thorax contact and the glenoid cone, over random postures and random
// explicit torque requests (one axis, ±15 N·m), with and without the interior-point fallback for
// the dual method's stalls (which these requests do not reach); and a load dragged through zero
// at rest. Every claim is checked by the solver itself (certificates.hpp); what is measured here
// is how many requests end with one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <random>

#include "sinew/evaluate.hpp"
#include "sinew/loads/static_torques.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/optimisation/feasible_range.hpp"
#include "sinew/optimisation/static_optimisation.hpp"

namespace sinew {
namespace {

struct Counts {
  int optimal = 0, infeasible = 0, not_converged = 0, fallback = 0;
};

Counts solve_random_requests(bool interior_point_fallback, int requests, unsigned seed) {
  const Model model = load_default_model();
  Data data = make_data(model);
  evaluate(model, data);
  StaticOptimisation so = make_static_optimisation(model, data, {});
  so.solver.settings.interior_point_fallback = interior_point_fallback;
  EXPECT_TRUE(so.girdle && so.stability);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const HandLoad no_hand;
  Eigen::VectorXd torques(static_cast<Eigen::Index>(model.coordinates.size()));
  Counts counts;
  for (int r = 0; r < requests; ++r) {
    for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c) {
      const Coordinate& co = model.coordinates[c];
      if (co.driver == CoordinateDriver::user) data.q[c] = co.lower + unit(rng) * (co.upper - co.lower);
    }
    evaluate(model, data);
    if (data.scapulothoracic.status != ScapulothoracicStatus::converged) continue;
    // As `sinew pose --torque X=v`: one axis of the problem asked for a torque, the others zero.
    torques.setZero();
    const int axis = so.axes[static_cast<std::size_t>(rng() % so.axes.size())];
    torques[axis] = 30.0 * (unit(rng) - 0.5);
    const ActivationSolution& s = solve_static_optimisation(model, data, torques, no_hand, false, so);
    if (s.status == SolveStatus::optimal) ++counts.optimal;
    else if (s.status == SolveStatus::infeasible) ++counts.infeasible;
    else {
      ++counts.not_converged;
    }
  }
  return counts;
}

TEST(StaticOptimisation, TheDualMethodAloneSolvesWhatTheFallbackSolves) {
  const Counts with = solve_random_requests(true, 300, 7);
  const Counts without = solve_random_requests(false, 300, 7);
  std::printf("with the interior-point fallback: %d optimal, %d infeasible, %d not converged; "
              "without: %d, %d, %d\n",
              with.optimal, with.infeasible, with.not_converged, without.optimal, without.infeasible,
              without.not_converged);
  // Measured: 221 / 76 / 0 either way with the conoid ligament held (the default), 204 / 93 / 0
  // without it. Before the dual method released its ε-active rows
  // (DualNewton::inequality_step) it stalled on 4 of these, 200 / 93 / 4 without the fallback,
  // which IPOPT then solved (docs/optimisation.md).
  EXPECT_EQ(without.not_converged, 0);
  EXPECT_EQ(with.optimal, without.optimal);
  EXPECT_EQ(with.not_converged, 0);
  EXPECT_EQ(with.infeasible, without.infeasible);
}


// A load dragged at the default posture, as the studio's sliders drag it: a torque about SC.x
// stepped 0.1 N·m each way through zero, with the girdle and the cone. At no load every
// inequality row passes through a = 0, the dual's warm starts sit at kinks of its
// piecewise-smooth dual, and without the ε-active rows the projected Newton steps stalled (IPOPT
// then took 60-80 ms per request). The zero request is answered at once (a = 0), keeping the
// last answer's multipliers, so the next 0.1 N·m starts from its own answer; every request is
// optimal without the fallback.
TEST(StaticOptimisation, ALoadDraggedThroughZeroAtRestNeedsNoFallback) {
  const Model model = load_default_model();
  Data data = make_data(model);
  evaluate(model, data);
  StaticOptimisation so = make_static_optimisation(model, data, {});
  so.solver.settings.interior_point_fallback = false;
  ASSERT_TRUE(so.girdle && so.stability);
  Eigen::VectorXd torques = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.coordinates.size()));
  const int sc_x = model.coordinate_index("SC.x");
  const double steps[] = {0.1, 0.0, 0.1, 0.0, -0.1, 0.0, -0.1, 0.1, -0.1};
  for (std::size_t k = 0; k < std::size(steps); ++k) {
    torques[sc_x] = steps[k];
    const ActivationSolution& s = solve_static_optimisation(model, data, torques, HandLoad{}, false, so);
    ASSERT_EQ(s.status, SolveStatus::optimal) << "request " << k << " (" << steps[k] << " N·m): " << s.reason;
    if (steps[k] == 0.0) {
      EXPECT_EQ(s.activations.maxCoeff(), 0.0);
      EXPECT_EQ(s.iterations, 0);
    } else {
      EXPECT_GT(s.activations.maxCoeff(), 0.0);
      // The same request as two before, with only a zero one between: its own answer's start.
      if (k >= 2 && steps[k - 2] == steps[k] && steps[k - 1] == 0.0) {
        EXPECT_LE(s.iterations, 1) << "request " << k;
      }
    }
  }
}

}  // namespace
}  // namespace sinew

namespace sinew {
namespace {

// The feasible ranges warm-started from the previous posture's bases (as the studio's drags and
// load sliders compute them) equal the cold ones: along a random walk through postures and hand
// loads, with jumps and repeats, on the default model's problem with the girdle's contact and
// the glenoid cone. The walk must start most LPs warm, or it tests nothing.
TEST(FeasibleRanges, WarmStartsEqualColdOnesOverRandomPostures) {
  const Model model = load_default_model();
  Data data = make_data(model);
  evaluate(model, data);
  StaticOptimisation so = make_static_optimisation(model, data, {});
  ASSERT_TRUE(so.girdle && so.stability);
  const int axes = static_cast<int>(so.axes.size()), rows = static_cast<int>(so.problem.inequality_matrix.rows());
  FeasibleRanges warm(axes, static_cast<int>(model.lines.size()), rows);
  FeasibleRanges cold(axes, static_cast<int>(model.lines.size()), rows);
  cold.warm_start = false;
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto random_posture = [&] {
    for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c) {
      const Coordinate& co = model.coordinates[c];
      if (co.driver == CoordinateDriver::user) data.q[c] = co.lower + unit(rng) * (co.upper - co.lower);
    }
  };
  random_posture();
  HandLoad hand;
  Eigen::VectorXd torques(static_cast<Eigen::Index>(model.coordinates.size()));
  int compared = 0, lps = 0, warm_lps = 0;
  for (int step = 0; step < 150; ++step) {
    const double draw = unit(rng);
    if (draw < 0.1) {
      random_posture();  // a jump: the old bases may not fit
    } else if (draw < 0.8) {
      const int c = static_cast<int>(rng() % model.coordinates.size());  // a drag: up to 1 deg
      const Coordinate& co = model.coordinates[c];
      if (co.driver == CoordinateDriver::user)
        data.q[c] = std::clamp(data.q[c] + (unit(rng) - 0.5) * 0.035, co.lower, co.upper);
    } else if (draw < 0.9) {
      hand.force.y() -= 5.0 * unit(rng);  // a load slider: the posture stays
    }  // else: nothing changed (a repeat)
    evaluate(model, data);
    if (data.scapulothoracic.status != ScapulothoracicStatus::converged) continue;
    torques.setZero();
    static_torques(model, data, hand, true, torques);
    const ActivationSolution& s = solve_static_optimisation(model, data, torques, hand, true, so);
    if (&s == &so.indeterminate) continue;
    const std::vector<AxisRange>& w = warm.compute(so.problem);
    const std::vector<AxisRange>& c = cold.compute(so.problem);
    EXPECT_EQ(cold.warm_starts(), 0);
    lps += 2 * axes;
    warm_lps += warm.warm_starts();
    for (int k = 0; k < axes; ++k) {
      ASSERT_EQ(w[k].status, c[k].status) << "step " << step << " axis " << k;
      if (c[k].status != RangeStatus::ok) continue;
      // Relative to the axis's strength: the torques in play (certificates.hpp's scale).
      const double scale = 1.0 + so.problem.torque_per_activation.row(k).cwiseAbs().sum();
      EXPECT_NEAR(w[k].max, c[k].max, 1e-9 * scale) << "step " << step << " axis " << k;
      EXPECT_NEAR(w[k].min, c[k].min, 1e-9 * scale) << "step " << step << " axis " << k;
      ++compared;
    }
  }
  EXPECT_GT(compared, 500);
  EXPECT_GT(warm_lps, lps / 2) << warm_lps << " of " << lps << " LPs started warm";
  std::printf("%d ranges compared; %d of %d LPs started warm\n", compared, warm_lps, lps);
}

}  // namespace
}  // namespace sinew
