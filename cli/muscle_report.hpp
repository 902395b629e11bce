#pragma once
// Reports of the muscle layer of an evaluated posture: line lengths, moment arms, max torques,
// and the activations the optimisation predicts.
#include <string>
#include <vector>

#include "json_writer.hpp"
#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"
#include "sinew/optimisation/problem.hpp"

namespace sinew::cli {

// `axes`: the coordinates shown as columns in the tables.
std::string lines_table(const Model& model, const Data& data, const std::vector<int>& axes);
void lines_json(JsonWriter& json, const Model& model, const Data& data);

struct ActivationReport {
  std::vector<int> axes;            // constrained coordinates
  Eigen::VectorXd requested;        // [axes] N·m
  Eigen::VectorXd offsets;          // [axes] N·m, requested − the problem's right-hand sides (the
                                    // girdle rows' contact share), or empty for none
  const ActivationSolution* solution = nullptr;
  const std::vector<AxisRange>* ranges = nullptr;  // [axes]
  Cost cost = Cost::sum_squares;
  std::string stability;            // how glenohumeral stability entered the solve (one line)
  std::string girdle;               // how the girdle was balanced (one line), or empty
  std::string infeasible_cause;     // infeasible with the torques in reach: why, in words
};
// The nearest achievable torque about axis k of an infeasible request, as the user asked it.
double nearest_torque(const ActivationReport& report, size_t k);
std::string activations_table(const Model& model, const ActivationReport& report);
void activations_json(JsonWriter& json, const Model& model, const ActivationReport& report);

}  // namespace sinew::cli
