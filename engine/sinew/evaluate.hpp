#pragma once
// The evaluation pipeline, in order. Each stage lives in its own file and is a plain function
// of (const Model&, Data&); evaluate() runs them all, as mj_forward does.
#include <string>

#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"

namespace sinew {

// Posture → body placements: clamp the user coordinates to their limits, set the locked and
// coupled coordinates, solve the scapula on the thorax (AC angles), place every body and
// coordinate motion.
void evaluate_kinematics(const Model& model, Data& data);

// The whole pipeline for the posture in data.q: kinematics, then obstacles placed and every
// action line wrapped.
void evaluate(const Model& model, Data& data);

// Why the evaluated posture in `data` has no pose (the scapulothoracic solve found no contact
// pose), for a message; "" when it has one.
std::string posture_failure(const Data& data);

}  // namespace sinew
