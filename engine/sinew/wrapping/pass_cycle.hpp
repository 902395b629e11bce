#pragma once
// Exact cycles of the sub-path iteration (wrap_path.cpp). The iteration is deterministic:
// between quasi-Newton steps (no step to judge, no secant kept) the passes to come depend only
// on the results, whether the next pass is a Newton pass, the sweep direction, the failures
// counted and the inverse Jacobian (unless it is marked invalid, touched = 0: it is then
// remade before it is read). When all of these recur exactly, the passes repeat with period λ
// and can never converge (the side and end rules switching a touch state back and forth: a
// path over two obstacles was seen to repeat every 3 passes for all of its 50). Brent's cycle
// detection (Brent 1980, BIT 20:176): the state is kept at passes 1, 3, 7, 15, ... and compared
// with each later one, so a cycle of period λ entered after μ passes is found by pass
// ~2 max(μ, λ) + λ. Once it is found only the passes that bring it to the phase it would have
// reached after `max_passes` are run, so the results (the warm start of the next evaluation)
// are those of the full count, bit for bit.
#include <algorithm>
#include <span>

#include "sinew/wrapping/wrap_kernels.hpp"

namespace sinew {

inline bool same_shot(const GeodesicShot& a, const GeodesicShot& b) {
  return a.entry == b.entry && a.direction == b.direction && a.exit == b.exit && a.exit_tangent == b.exit_tangent &&
         a.length == b.length && std::equal(a.jacobi, a.jacobi + 4, b.jacobi) && a.extension_step == b.extension_step &&
         a.entry_correction == b.entry_correction && a.length_correction == b.length_correction;
}

// Every field: what a kernel warm-started from the result would read.
inline bool same_result(const WrapResult& a, const WrapResult& b) {
  return a.status == b.status && a.entry == b.entry && a.exit == b.exit && a.axis == b.axis &&
         a.arc_angle == b.arc_angle && a.tangent == b.tangent && a.surface_length == b.surface_length &&
         a.length == b.length && a.first_surface_length == b.first_surface_length &&
         a.second_surface_length == b.second_surface_length && a.first_exit == b.first_exit &&
         a.second_entry == b.second_entry && a.second_tangent == b.second_tangent && same_shot(a.shot, b.shot);
}

// The iteration's state besides the results, at the start of a pass.
struct PassKey {
  bool newton = false;
  int sweep_parity = 0, failures = 0;
  unsigned touched = 0;         // the inverse Jacobian's touched set, 0: marked invalid
  long jacobian_version = 0;    // counts changes of the inverse Jacobian and its set

  bool operator==(const PassKey& o) const {
    return newton == o.newton && sweep_parity == o.sweep_parity && failures == o.failures && touched == o.touched &&
           (touched == 0 || jacobian_version == o.jacobian_version);
  }
};

struct PassCycle {
  bool kept = false;
  int kept_pass = 0, next_keep = 1;
  PassKey key;

  // Called at the start of `pass` (with no quasi-Newton step pending) until it returns less
  // than `max_passes`: the pass at which to stop, in the phase of the cycle that `max_passes`
  // passes would end in, or `max_passes` while no cycle is found. `kept_results` (capacity
  // res.size()) holds the results kept for comparison.
  int observe(int pass, int max_passes, std::span<const WrapResult> res, std::span<WrapResult> kept_results,
              const PassKey& now) {
    if (kept && key == now && std::equal(res.begin(), res.end(), kept_results.begin(), same_result)) {
      const int period = pass - kept_pass;
      return pass + (max_passes - pass) % period;
    }
    if (pass >= next_keep) {
      std::copy(res.begin(), res.end(), kept_results.begin());
      *this = {true, pass, 2 * pass + 1, now};
    }
    return max_passes;
  }
};

}  // namespace sinew
