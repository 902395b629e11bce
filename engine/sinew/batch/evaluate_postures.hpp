#pragma once
// Many postures through the evaluation pipeline on several threads, for clients that take the
// evaluated Data rather than table rows (the Python binding's evaluate_many). The frames are
// cut into the same cold-started blocks as run_motion (batch/run_motion.hpp), so a frame's
// result does not depend on the thread count.
#include <functional>

#include "sinew/batch/motion.hpp"
#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"

namespace sinew {

// Called once per frame, from the thread that evaluated it, with the frame's evaluated Data.
// Calls for different frames may run at the same time; write each frame's results apart.
using PostureVisitor = std::function<void(int frame, const Data& data)>;

// Evaluates every frame of `motion` (evaluate_frame) on up to `threads` threads (>= 1).
// An exception thrown by `visit` stops the work and is rethrown here.
void evaluate_postures(const Model& model, const Motion& motion, int threads, const PostureVisitor& visit);

}  // namespace sinew
