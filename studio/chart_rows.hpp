#pragma once
// The rows of the bar charts: one per action line, grouped by muscle. Within a muscle, the
// words a line's name shares with the line above are dropped ("trapezius upper", "middle",
// "lower"), so that 35 rows read as 21 muscles and their parts.
#include <string>
#include <vector>

#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"

namespace sinew::studio {

struct ChartRow {
  int line = 0;
  std::string label;             // the full name on a muscle's first row, else what differs; spaces for _
  bool first_of_muscle = true;   // begins a new group
  int group = 0;                 // 0, 1, 2, ... muscle groups in chart order
};

std::vector<ChartRow> chart_rows(const Model& model);

// A line crosses a coordinate where its moment arm about it is larger than this (m).
inline constexpr double kCrossingMomentArm = 1e-4;
// Whether some line has a moment arm about one of `joint`'s coordinates, at `data`'s posture
// (its moment arms computed).
bool joint_crossed(const Model& model, const Data& data, int joint);
// The joint the per-joint charts open on when none is asked for: the shoulder's, that is the
// most proximal joint a person poses and some line crosses between the scapula and the
// humerus (a model may split the shoulder into several, as MoBL-ARMS does); else the first
// joint a person poses that some line crosses; else the first a person poses; else 0. A
// model's ground-to-thorax joint, which no muscle crosses, is never the first choice.
int default_chart_joint(const Model& model, const Data& data);
// The first of `joint`'s coordinates that some line crosses (else its first; -1 without any):
// what the tubes' moment arm and max torque colourings are about when none is asked for.
int default_chart_coordinate(const Model& model, const Data& data, int joint);

}  // namespace sinew::studio
