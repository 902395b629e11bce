// The sub-path iteration's cycle detection on its own (pass_cycle.hpp): driven as
// wrap_path.cpp drives it, over deterministic state sequences whose tail μ and period λ are
// known, it must stop in exactly the state that running all the passes reaches, never take a
// state that differs in any field read by the next pass for a recurrence, and find every
// cycle early enough to save passes.
#include <gtest/gtest.h>

#include <array>
#include <functional>

#include "sinew/wrapping/pass_cycle.hpp"

namespace sinew {
namespace {

constexpr int kObstacles = 2;

// One state of a synthetic iteration: the results and the key of a pass.
struct State {
  std::array<WrapResult, kObstacles> res;
  PassKey key;
  int index = 0;  // which state of the sequence: the truth, independent of the comparisons tested
};

// State number k of a sequence (tail μ, period λ): k < μ: distinct tail states; then
// μ + ((k − μ) mod λ). `spread` puts the index into one field of the results or the key.
using Spread = std::function<void(State&, int)>;

State state_at(int k, int tail, int period, const Spread& spread) {
  const int index = k < tail ? k : tail + (k - tail) % period;
  State s;
  s.index = index;
  s.res[0].status = WrapStatus::wrapped;
  s.res[1].status = WrapStatus::wrapped;
  s.key.touched = 3;
  spread(s, index);
  return s;
}

// Runs the sequence as iterate() runs its passes: observe at the start of each pass, stop
// when told. Returns the state stopped in and the passes run.
std::pair<State, int> run_with_detection(int tail, int period, int max_passes, const Spread& spread) {
  PassCycle cycle;
  std::array<WrapResult, kObstacles> kept;
  int stop_at = max_passes;
  for (int pass = 0; pass < max_passes; ++pass) {
    const State s = state_at(pass, tail, period, spread);
    if (stop_at == max_passes) stop_at = cycle.observe(pass, max_passes, s.res, kept, s.key);
    if (pass == stop_at) return {s, pass};
  }
  return {state_at(max_passes, tail, period, spread), max_passes};
}

const std::pair<const char*, Spread> kSpreads[] = {
    {"length", [](State& s, int i) { s.res[0].length = 0.1 + i; }},
    {"second obstacle's entry", [](State& s, int i) { s.res[1].entry = Vec3(0.0, 1e-300 * i, 0.0); }},
    {"shot's last Jacobi value", [](State& s, int i) { s.res[1].shot.jacobi[3] = i; }},
    {"second contact's tangent", [](State& s, int i) { s.res[0].second_tangent.z() = i; }},
    {"status", [](State& s, int i) { s.res[0].status = static_cast<WrapStatus>(i % 6); }},
    {"sweep parity", [](State& s, int i) { s.key.sweep_parity = i; }},
    {"failures", [](State& s, int i) { s.key.failures = i; }},
    {"Jacobian version", [](State& s, int i) { s.key.jacobian_version = i; }},
};

TEST(PassCycle, StopsInTheStateTheFullCountReaches) {
  int saved = 0, runs = 0;
  for (const auto& [name, spread] : kSpreads)
    for (int tail = 0; tail <= 20; tail += 3)
      for (int period = 1; period <= 13; ++period)
        for (int max_passes : {25, 50, 51}) {
          // Status takes 6 values: keep its sequence's states distinct.
          if (std::string(name) == "status" && tail + period > 6) continue;
          const auto [stopped, passes] = run_with_detection(tail, period, max_passes, spread);
          const State full = state_at(max_passes, tail, period, spread);
          ASSERT_EQ(stopped.index, full.index) << name << " tail " << tail << " period " << period << " max " << max_passes;
          ASSERT_LE(passes, max_passes);
          ++runs;
          // Brent's search finds the cycle by pass 2·max(μ, λ) + λ (kept at 2^k − 1).
          if (2 * std::max(tail, period) + period + period < max_passes) {
            EXPECT_LT(passes, max_passes) << name << " tail " << tail << " period " << period;
            saved += passes < max_passes;
          }
        }
  EXPECT_GT(saved, runs / 2);
}

TEST(PassCycle, AStateDifferingInAnyFieldTheNextPassReadsIsNoRecurrence) {
  // A sequence that repeats in everything but one field never recurs: all passes run.
  for (const auto& [name, spread] : kSpreads) {
    if (std::string(name) == "status") continue;  // 6 values only
    PassCycle cycle;
    std::array<WrapResult, kObstacles> kept;
    for (int pass = 0; pass < 200; ++pass) {
      const State s = state_at(pass, 1000, 1, spread);  // all distinct in that field
      ASSERT_EQ(cycle.observe(pass, 200, s.res, kept, s.key), 200) << name << " pass " << pass;
    }
  }
  // The Newton flag and the touched set are read too.
  PassKey a, b;
  a.touched = b.touched = 1;
  b.newton = true;
  EXPECT_FALSE(a == b);
  b = a;
  b.touched = 2;
  EXPECT_FALSE(a == b);
}

TEST(PassCycle, AnInvalidJacobianIsNotCompared) {
  // With touched = 0 the inverse is remade before it is read: its version does not matter.
  PassCycle cycle;
  std::array<WrapResult, kObstacles> kept;
  std::array<WrapResult, kObstacles> res;
  res[0].status = WrapStatus::wrapped;
  int stop = 100;
  int pass = 0;
  for (; pass < 100 && stop == 100; ++pass) {
    PassKey key;
    key.touched = 0;
    key.jacobian_version = pass;  // changes every pass
    stop = cycle.observe(pass, 100, res, kept, key);
  }
  // Period 1 (the same state every pass) is found at pass 2, the first after the first kept.
  EXPECT_EQ(pass, 3);
  EXPECT_EQ(stop, 2);
}

}  // namespace
}  // namespace sinew
