#include "sinew/evaluate.hpp"

#include <cstdio>

#include "sinew/kinematics/couplings.hpp"
#include "sinew/kinematics/forward_kinematics.hpp"
#include "sinew/kinematics/limits.hpp"
#include "sinew/kinematics/scapulothoracic.hpp"
#include "sinew/muscles/moment_arms.hpp"
#include "sinew/wrapping/wrap_lines.hpp"

namespace sinew {

void evaluate_kinematics(const Model& model, Data& data) {
  clamp_to_limits(model, data);         // kinematics/limits.cpp
  apply_couplings(model, data);         // kinematics/couplings.cpp
  solve_scapulothoracic(model, data);   // kinematics/scapulothoracic.cpp
  forward_kinematics(model, data);      // kinematics/forward_kinematics.cpp
}

void evaluate(const Model& model, Data& data) {
  evaluate_kinematics(model, data);
  place_obstacles(model, data);         // wrapping/wrap_lines.cpp
  wrap_lines(model, data);              // wrapping/wrap_lines.cpp
  compute_moment_arms(model, data);     // muscles/moment_arms.cpp
}

std::string posture_failure(const Data& data) {
  const auto& s = data.scapulothoracic;
  if (s.status == ScapulothoracicStatus::converged || s.status == ScapulothoracicStatus::disabled) return "";
  char text[320];
  std::snprintf(text, sizeof text,
                "no solution: scapulothoracic contact: %s: no AC angles put both guide points on the posterior thorax "
                "surface at this SC/GH posture (closest first-order distance %.3g m); no pose is reported",
                to_string(s.status), s.residual);
  return text;
}

}  // namespace sinew
