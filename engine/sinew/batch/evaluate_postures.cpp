#include "sinew/batch/evaluate_postures.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "sinew/batch/run_motion.hpp"  // kColdStartBlock, evaluate_frame

namespace sinew {

void evaluate_postures(const Model& model, const Motion& motion, int threads, const PostureVisitor& visit) {
  const Data fresh = make_data(model);
  const long n_blocks = (motion.frames() + kColdStartBlock - 1) / kColdStartBlock;
  const int n_threads = static_cast<int>(std::clamp<long>(threads, 1, std::max(1L, n_blocks)));
  std::atomic<long> next{0};
  std::atomic<bool> stop{false};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto work = [&] {
    Data data = fresh;
    for (long block = next++; block < n_blocks && !stop; block = next++) {
      data = fresh;  // cold start at a fixed frame, as run_motion
      const int first = static_cast<int>(block * kColdStartBlock);
      const int end = std::min(motion.frames(), first + kColdStartBlock);
      try {
        for (int f = first; f < end && !stop; ++f) {
          evaluate_frame(model, motion, f, data);
          visit(f, data);
        }
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        stop = true;
      }
    }
  };
  if (n_threads == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < n_threads; ++t) pool.emplace_back(work);
    for (auto& t : pool) t.join();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace sinew
