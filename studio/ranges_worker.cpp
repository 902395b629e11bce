#include "ranges_worker.hpp"

#include <array>
#include <chrono>
#include <utility>

namespace sinew::studio {

RangesWorker::RangesWorker() : thread_([this] { work(); }) {}

RangesWorker::~RangesWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void RangesWorker::submit(std::uint64_t version, const ActivationProblem& problem, const Eigen::VectorXd& offsets,
                          const std::vector<int>& axes) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    waiting_ = problem;  // (Eigen keeps the storage when the sizes are the last ones)
    waiting_offsets_ = offsets;
    waiting_axes_ = axes;
    waiting_version_ = version;
    pending_ = true;
  }
  wake_.notify_one();
}

bool RangesWorker::collect(RangesResult& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!finished_) return false;
  out.version = done_.version;
  out.axes = done_.axes;
  out.ranges = done_.ranges;
  out.seconds = done_.seconds;
  finished_ = false;
  return true;
}

void RangesWorker::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return !pending_ && !busy_; });
}

void RangesWorker::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || pending_; });
    if (stop_) return;
    std::swap(working_, waiting_);
    working_offsets_.swap(waiting_offsets_);
    working_axes_.swap(waiting_axes_);
    const std::uint64_t version = waiting_version_;
    pending_ = false;
    busy_ = true;
    lock.unlock();

    const auto start = std::chrono::steady_clock::now();
    const auto axes = static_cast<int>(working_.torque_per_activation.rows());
    const auto muscles = static_cast<int>(working_.torque_per_activation.cols());
    const auto rows = static_cast<int>(working_.inequality_matrix.rows());
    if (!ranges_ || sized_ != std::array<int, 3>{axes, muscles, rows}) {
      ranges_.emplace(axes, muscles, rows);
      sized_ = {axes, muscles, rows};
    }
    const std::vector<AxisRange>& computed = ranges_->compute(working_);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    lock.lock();
    done_.version = version;
    done_.axes = working_axes_;
    done_.ranges = computed;
    shift_to_requested(done_.ranges, working_offsets_);
    done_.seconds = seconds;
    finished_ = true;
    busy_ = false;
    if (!pending_) idle_.notify_all();
  }
}

}  // namespace sinew::studio
