// compute_joint_reactions allocates nothing once its workspace is made. Eigen allocates with
// malloc, not operator new, so malloc itself is interposed (glibc exports __libc_malloc for this).
#include <gtest/gtest.h>

#include <cstddef>

#include "sinew/evaluate.hpp"
#include "sinew/kinematics/rhythm.hpp"
#include "sinew/kinematics/scapulothoracic.hpp"
#include "sinew/loads/joint_reactions.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/muscles/moment_arms.hpp"

#ifndef __SANITIZE_ADDRESS__
namespace {
bool counting = false;
long allocations = 0;
}  // namespace
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t size) {
  if (counting) ++allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  if (counting) ++allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  if (counting) ++allocations;
  return __libc_realloc(p, size);
}
}
#endif

namespace sinew {
namespace {

TEST(Allocation, JointReactionsAllocateNothing) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "ASan owns malloc; the count is taken in the plain build";
#else
  const Model model = load_default_model();
  Data data = make_data(model);
  data.q[model.coordinate_index("GH.z")] = 0.5;
  evaluate(model, data);
  JointReactions reactions = make_joint_reactions(model);
  const Eigen::VectorXd tensions = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(model.lines.size()), 20.0);
  const HandLoad hand{Vec3(0, -23.5, 0), Vec3::Zero()};
  counting = true;
  allocations = 0;
  for (int k = 0; k < 10; ++k) compute_joint_reactions(model, data, tensions, hand, true, reactions);
  counting = false;
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(reactions.glenoid.evaluated);
  // The counter must be able to fail: an Eigen temporary is counted.
  counting = true;
  const Eigen::VectorXd temporary = tensions * 2.0;
  counting = false;
  EXPECT_GT(allocations, 0);
#endif
}

// Along a raise (GH.z and GH.x stepped together), evaluation and the constrained moment arms
// allocate nothing once the workspace is made.
void expect_raise_allocates_nothing(const Model& model) {
#ifndef __SANITIZE_ADDRESS__
  Data data = make_data(model);
  const int ghz = model.coordinate_index("GH.z"), ghx = model.coordinate_index("GH.x");
  Eigen::MatrixXd constrained(model.coordinates.size(), model.lines.size());
  evaluate(model, data);
  counting = true;
  allocations = 0;
  for (int k = 0; k < 10; ++k) {
    data.q[ghz] = 0.05 * k;
    data.q[ghx] = 0.03 * k;
    evaluate(model, data);
    compute_constrained_moment_arms(model, data, constrained);
  }
  counting = false;
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(data.scapulothoracic.status, ScapulothoracicStatus::converged);
#else
  (void)model;
#endif
}

// The scapula solve and the constrained moment arms along the regression form of the rhythm
// (three equations, kinematics/rhythm.hpp) allocate nothing either.
TEST(Allocation, RegressionRhythmAllocatesNothing) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "ASan owns malloc; the count is taken in the plain build";
#else
  Model model = load_default_model();
  model.scapulothoracic.rhythm = ScapularRhythm{};
  model.scapulothoracic.rhythm.regression = true;
  model.scapulothoracic.rhythm.offset = 0.5387591;  // rad (models/default_arm.yaml)
  model.scapulothoracic.rhythm.elevation = 0.396;
  model.scapulothoracic.rhythm.plane = -0.079;
  expect_raise_allocates_nothing(model);
#endif
}

// And along the rhythm that drives the clavicle (six equations, SC and AC solved).
TEST(Allocation, ClavicleRhythmAllocatesNothing) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "ASan owns malloc; the count is taken in the plain build";
#else
  Model model = load_default_model();
  set_scapular_rhythm(model, default_regression_rhythm(model));
  expect_raise_allocates_nothing(model);
#endif
}

}  // namespace
}  // namespace sinew
