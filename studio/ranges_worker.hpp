#pragma once
// The feasible ranges (SPEC §4: two LPs per axis) off the interaction's thread. A drag of the
// default model asks for a solve (about 0.1 ms) and 14 range LPs (about 0.2 ms warm-started);
// the LPs only draw the torque sliders' bands, so the interactive app hands each solved
// problem over and draws the bands from the last finished one, a frame or two later. The
// worker has its own FeasibleRanges, so its LPs warm-start from its previous posture's bases
// as the solver's do. A problem handed over while the worker is busy replaces the one waiting:
// only the latest is worth computing.
#include <array>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <Eigen/Core>

#include "sinew/optimisation/feasible_range.hpp"
#include "sinew/optimisation/problem.hpp"

namespace sinew::studio {

struct RangesResult {
  std::uint64_t version = 0;      // the document version whose solve posed the problem
  std::vector<int> axes;          // the problem's rows (Model::coordinates indices)
  std::vector<AxisRange> ranges;  // [axes] in the torques as asked (the offsets added)
  double seconds = 0.0;           // the worker's time for them
};

class RangesWorker {
 public:
  RangesWorker();
  RangesWorker(const RangesWorker&) = delete;
  RangesWorker& operator=(const RangesWorker&) = delete;
  ~RangesWorker();  // waits for the LPs under way, then stops

  // Hands over the problem solved for document `version`, the offsets to add to each axis's
  // range (PostureSolver::offsets) and the axes' coordinates. Copies them.
  void submit(std::uint64_t version, const ActivationProblem& problem, const Eigen::VectorXd& offsets,
              const std::vector<int>& axes);
  // The latest finished ranges newer than any collected before, if there are any.
  bool collect(RangesResult& out);
  // Until nothing is waiting or under way (scripts, screenshots and tests draw what is final).
  void wait();

 private:
  void work();
  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  bool stop_ = false, pending_ = false, busy_ = false, finished_ = false;
  std::uint64_t waiting_version_ = 0;
  ActivationProblem waiting_, working_;  // handed over / being solved (swapped, so reused)
  Eigen::VectorXd waiting_offsets_, working_offsets_;
  std::vector<int> waiting_axes_, working_axes_;
  RangesResult done_;
  std::optional<FeasibleRanges> ranges_;  // remade when the problem's size changes
  std::array<int, 3> sized_{};            // its axes, muscles and inequality rows
  std::thread thread_;                    // last: starts once the rest is made
};

}  // namespace sinew::studio
