#pragma once
// Checks of a loaded model's geometry at its default posture: what the loader cannot see in
// the file field by field, because it depends on where the bodies are (`sinew check-model`,
// docs/model_file.md "What check-model adds").
//
// - error: two consecutive fixed points of a line (origin, via points, insertion) coincide in
//   the world. The line has no direction there, so neither its moment arms nor its forces are
//   defined; this is a mistake in the file (e.g. an attachment copied onto the wrong body).
// - warning: an origin, via point or insertion lies inside one of its own line's obstacles.
//   The wrapping has a defined answer (status endpoint_inside: that obstacle is passed over,
//   docs/wrapping.md) and the point may be outside in other postures, but the attachment
//   is probably misplaced.
#include <string>
#include <vector>

#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"

namespace sinew {

// Points closer than this are taken to coincide, m (a micrometre: far below any attachment
// site's size, far above rounding in world transforms).
inline constexpr double kCoincidentPoints = 1e-6;

enum class FindingSeverity { warning, error };

struct ModelFinding {
  FindingSeverity severity = FindingSeverity::warning;
  std::string field;    // e.g. "lines.deltoid_lateral.insertion"
  std::string message;
};

// `data` must hold the model evaluated at its default posture (make_data, evaluate).
std::vector<ModelFinding> check_model_geometry(const Model& model, const Data& data);

}  // namespace sinew
