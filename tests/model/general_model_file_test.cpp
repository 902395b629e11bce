// The general parts of the model file (docs/model_file.md): custom joints, coordinate drivers,
// translational coordinates, functions, moving and conditional path points, obstacle frames,
// muscle fibre properties, import notes. A model using every one of them loads in SI units,
// writes and reads back to the same Model, and every defect in those fields is refused with
// the file, line and field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "sinew/error.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/model/data.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/model/model_writer.hpp"
#include "support/model_differences.hpp"

namespace sinew {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Every feature of the general format, in cm and degrees (the file's units must be converted).
const char* const kEveryFeature = R"YAML(sinew_model: 1
name: every feature
units: {length: cm, angle: deg, area: cm2, stress: kPa, mass: kg}
functions:
  - {name: lift, kind: simm_spline, x: [0, 0.5, 1, 1.5], y: [0, 0.01, 0.03, 0.02]}
  - {name: ramp, kind: piecewise_linear, x: [-1, 0, 1], y: [0.5, 0, 0.25]}
  - {name: half, kind: linear, slope: 0.5, intercept: 0.1}
  - {name: bend, kind: polynomial, coefficients: [0.1, -0.2, 1, 0], scale: 2}
  - {name: fixed, kind: constant, value: 0.02}
bodies:
  - {name: base}
  - {name: arm, parent: base, mass: 2, centre_of_mass: [0, -10, 0]}
  - {name: hand, parent: arm, mass: 0.5, centre_of_mass: [0, -5, 0]}
joints:
  - name: shoulder
    type: custom
    parent: base
    child: arm
    reference: {origin: [0, 0, 0]}
    coordinates:
      - {name: elevation, range: [0, 150], default: 10}
      - {name: rotation, range: [-60, 60], default: 0, driver: coupled, coupled_to: elevation, function: half}
      - {name: slide, motion: translational, range: [-2, 2], default: 0.5, clamped: false}
      - {name: held, range: [-10, 10], default: 5, driver: locked}
    axes:
      - {motion: rotation, axis: [0, 0, 1], coordinate: elevation}
      - {motion: rotation, axis: [0, 1, 0], coordinate: rotation, function: bend}
      - {motion: rotation, axis: [1, 0, 0], constant: 15}
      - {motion: rotation, axis: [1, 1, 0], coordinate: held}
      - {motion: translation, axis: [1, 0, 0], coordinate: slide}
      - {motion: translation, axis: [0, 1, 0], coordinate: elevation, function: fixed}
      - {motion: translation, axis: [0, 0, 1], constant: 1.5}
  - name: elbow
    type: hinge
    parent: arm
    child: hand
    reference: {origin: [0, -30, 0], rotation: [[0, -1, 0], [1, 0, 0], [0, 0, 1]]}
    coordinates:
      - {name: flexion, range: [0, 140], default: 0}
    axes:
      - {motion: rotation, axis: [0.6, 0.8, 0], coordinate: flexion, function: ramp}
hand: {body: hand, point: [0, -5, 0]}
obstacles:
  - {name: head, body: arm, shape: sphere, centre: [0, 0, 0], radius: 2.5, rotation: [[0, 1, 0], [-1, 0, 0], [0, 0, 1]]}
  - {name: shaft, body: arm, shape: cylinder, centre: [1, -15, 0], rotation: [[1, 0, 0], [0, 0, -1], [0, 1, 0]], radius: 1, length: 8, side: [0, -1, 0]}
  - {name: old_style, body: arm, shape: cylinder, centre: [0, -20, 0], axis: [0, 0, 1], radius: 1, length: 5, side: [1, 0, 0]}
muscles:
  - name: "flexor: deep #1"
    pcsa: 5
    optimal_fibre_length: 12
    tendon_slack_length: 20
    pennation_angle: 8
    lines:
      - name: flexor
        origin: {body: base, point: [2, 3, 0], moving: {coordinate: elevation, frame: {origin: [0, 1, 0]}, x: lift, z: ramp}}
        insertion: {body: hand, point: [1, -3, 0]}
        path:
          - {obstacle: head}
          - {via: {body: arm, point: [2, -10, 0], active: {coordinate: elevation, range: [20, 120]}}}
          - {obstacle: shaft}
          - {via: {body: arm, point: [1, -25, 0], moving: {coordinate: slide, y: ramp}}}
import_notes:
  - "a note: with a colon"
  - 'another, with "quotes", a back\slash and a tab	here'
)YAML";

std::string edited(const std::string& from, const std::string& to) {
  std::string text = kEveryFeature;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test edit not applicable: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

TEST(GeneralModelFile, EveryFeatureLoadsInSiUnits) {
  const Model m = load_model_text(kEveryFeature, "every.yaml");
  ASSERT_EQ(m.coordinates.size(), 5u);
  const Coordinate& slide = m.coordinates[m.coordinate_index("slide")];
  EXPECT_EQ(slide.motion, CoordinateMotion::translational);
  EXPECT_DOUBLE_EQ(slide.lower, -0.02);  // 2 cm
  EXPECT_DOUBLE_EQ(slide.default_value, 0.005);
  EXPECT_FALSE(slide.clamped);
  EXPECT_EQ(m.coordinates[m.coordinate_index("held")].driver, CoordinateDriver::locked);
  EXPECT_DOUBLE_EQ(m.coordinates[m.coordinate_index("held")].default_value, 5 * kDeg);
  EXPECT_EQ(m.coordinates[m.coordinate_index("rotation")].driver, CoordinateDriver::coupled);
  ASSERT_EQ(m.couplers.size(), 1u);
  EXPECT_EQ(m.couplers[0].independent, m.coordinate_index("elevation"));
  EXPECT_EQ(m.couplers[0].function, 2);  // "half", the third function
  const Joint& shoulder = m.joints[0];
  EXPECT_EQ(shoulder.type, JointType::custom);
  ASSERT_EQ(shoulder.axes.size(), 7u);
  EXPECT_DOUBLE_EQ(shoulder.axes[2].constant, 15 * kDeg);
  EXPECT_EQ(shoulder.axes[2].coordinate, -1);
  EXPECT_NEAR(shoulder.axes[3].axis.norm(), 1.0, 1e-15);  // [1, 1, 0] made unit
  EXPECT_EQ(shoulder.axes[4].motion, JointAxis::Motion::translation);
  EXPECT_DOUBLE_EQ(shoulder.axes[6].constant, 0.015);  // 1.5 cm
  EXPECT_EQ(m.joints[1].type, JointType::hinge);
  // Functions are SI whatever the units say: the spline's knots are as written.
  EXPECT_EQ(m.functions[0].kind, FunctionKind::simm_spline);
  EXPECT_DOUBLE_EQ(evaluate(m.functions[0], 1.0), 0.03);
  EXPECT_DOUBLE_EQ(evaluate(m.functions[3], 1.0), 2 * (0.1 - 0.2 + 1.0));  // polynomial, scale 2
  EXPECT_DOUBLE_EQ(evaluate(m.functions[4], 7.0), 0.02);
  const ActionLine& line = m.lines[0];
  EXPECT_EQ(line.origin.moving_coordinate, m.coordinate_index("elevation"));
  EXPECT_EQ(line.origin.moving_function[0], 0);
  EXPECT_EQ(line.origin.moving_function[1], -1);
  EXPECT_EQ(line.origin.moving_function[2], 1);
  EXPECT_DOUBLE_EQ(line.origin.body_T_frame.translation.y(), 0.01);
  EXPECT_DOUBLE_EQ(line.origin.position.y(), 0.03);
  const PathPoint& conditional = line.path[1].via;
  EXPECT_EQ(conditional.active_coordinate, m.coordinate_index("elevation"));
  EXPECT_DOUBLE_EQ(conditional.active_lower, 20 * kDeg);
  EXPECT_DOUBLE_EQ(conditional.active_upper, 120 * kDeg);
  const Obstacle& shaft = m.obstacles[1];
  EXPECT_EQ(shaft.body_T_obstacle.rotation.col(2), Vec3(0, -1, 0));  // the given frame's z (third column)
  EXPECT_EQ(shaft.side, Vec3(0, -1, 0));
  EXPECT_DOUBLE_EQ(m.muscles[0].optimal_fibre_length, 0.12);
  EXPECT_DOUBLE_EQ(m.muscles[0].pennation_angle, 8 * kDeg);
  EXPECT_EQ(m.muscles[0].name, "flexor: deep #1");
  ASSERT_EQ(m.import_notes.size(), 2u);
  EXPECT_EQ(m.import_notes[1], "another, with \"quotes\", a back\\slash and a tab\there");
  // It evaluates, with the coupling applied and the locked coordinate at its default.
  Data d = make_data(m);
  d.q[m.coordinate_index("elevation")] = 40 * kDeg;
  evaluate(m, d);
  EXPECT_DOUBLE_EQ(d.q[m.coordinate_index("rotation")], 0.5 * 40 * kDeg + 0.1);
  EXPECT_TRUE(std::isfinite(d.lines[0].length));
}

TEST(GeneralModelFile, EveryFeatureWritesAndReadsBackTheSame) {
  const Model m = load_model_text(kEveryFeature, "every.yaml");
  const std::string text = model_yaml(m);
  const Model again = load_model_text(text, "written.yaml");
  EXPECT_EQ(test::differences(m, again), "");
  // Written again from what was read, the text is the same.
  Model relabelled = again;
  relabelled.source_file = m.source_file;
  EXPECT_EQ(model_yaml(relabelled), text);
  // And the two evaluate identically.
  Data a = make_data(m), b = make_data(again);
  std::mt19937 rng(7);
  for (int p = 0; p < 200; ++p) {
    for (std::size_t c = 0; c < m.coordinates.size(); ++c) {
      const Coordinate& co = m.coordinates[c];
      a.q[c] = b.q[c] = std::uniform_real_distribution<double>(co.lower, co.upper)(rng);
    }
    evaluate(m, a);
    evaluate(again, b);
    for (std::size_t i = 0; i < m.bodies.size(); ++i) {
      EXPECT_EQ(a.world_T_body[i].translation, b.world_T_body[i].translation);
      EXPECT_EQ(a.world_T_body[i].rotation, b.world_T_body[i].rotation);
    }
    EXPECT_EQ(a.lines[0].length, b.lines[0].length);
    EXPECT_EQ(a.moment_arms, b.moment_arms);
  }
}

struct Corruption {
  const char* from;
  const char* to;
  const char* field;
  const char* message;
  const char* line_of = nullptr;  // where the error is reported, when not on the edited text
};

TEST(GeneralModelFile, DefectsAreRefusedWithFileLineAndField) {
  const Corruption cases[] = {
      {"x: [0, 0.5, 1, 1.5]", "x: [0, 0.5, 0.5, 1.5]", "functions.lift", "", "name: lift"},
      {"kind: constant, value: 0.02", "kind: constant, slope: 0.02", "functions.fixed.slope", "no such field"},
      {"kind: linear,", "kind: lineer,", "functions.half.kind", "did you mean 'linear'"},
      {"name: half,", "name: ramp,", "functions.ramp", "duplicate function name", "name: ramp, kind: linear"},
      {"y: [0, 0.01, 0.03, 0.02]", "y: [0, 0.01, 0.03, 2e6]", "functions.lift.y[3]", "must be between"},
      {"value: 0.02", "value: 0.02, scale: .nan", "functions.fixed.scale", ""},
      {"x: [0, 0.5, 1, 1.5], y: [0, 0.01, 0.03, 0.02]", "x: [0, 1e-110, 2e-110, 3e-110], y: [0, 1e6, 0, 1e6]",
       "functions.lift", "overflow", "name: lift"},
      {"function: half}", "function: halve}", "joints.shoulder.coordinates.rotation.function", "did you mean 'half'"},
      {"coupled_to: elevation", "coupled_to: rotation", "joints.shoulder.coordinates.rotation.coupled_to", "itself"},
      {"coupled_to: elevation", "coupled_to: elbow", "joints.shoulder.coordinates.rotation.coupled_to", "unknown coordinate"},
      {"{name: elevation, range: [0, 150], default: 10}",
       "{name: elevation, range: [0, 150], default: 10, driver: coupled, coupled_to: rotation, function: half}",
       "joints.shoulder.coordinates.elevation.coupled_to", "cycle"},
      {"driver: locked", "driver: frozen", "joints.shoulder.coordinates.held.driver", "unknown driver 'frozen'"},
      {"driver: locked", "driver: scapulothoracic", "joints.shoulder.coordinates.held.driver", "scapulothoracic section"},
      {"default: 5, driver: locked", "default: 5, driver: locked, function: half", "joints.shoulder.coordinates.held.function",
       "only a coordinate with 'driver: coupled'"},
      {"driver: coupled, coupled_to: elevation, function: half", "driver: coupled, coupled_to: elevation",
       "joints.shoulder.coordinates.rotation.function", "missing", "name: rotation"},
      {"clamped: false", "clamped: nope", "joints.shoulder.coordinates.slide.clamped", "true or false"},
      {"motion: translational", "motion: sliding", "joints.shoulder.coordinates.slide.motion", "unknown motion"},
      {"default: 0.5, clamped", "default: 1500, clamped", "joints.shoulder.coordinates.slide.default", "must be between"},
      {"{name: held,", "{name: slide,", "joints.shoulder.coordinates.slide", "duplicate coordinate name",
       "{name: slide, range: [-10"},
      {"{name: held, range: [-10, 10]", "{name: held, range: [10, -10]", "joints.shoulder.coordinates.held.range", "below"},
      {"axis: [1, 0, 0], constant: 15}", "axis: [1, 0, 0], constant: 15, coordinate: held}", "joints.shoulder.axes[2]",
       "either a coordinate"},
      {"axis: [1, 0, 0], constant: 15}", "axis: [1, 0, 0], constant: 15, function: half}",
       "joints.shoulder.axes[2].function", "a constant axis has no function"},
      {"axis: [1, 0, 0], constant: 15}", "axis: [1, 0, 0], constant: 400}", "joints.shoulder.axes[2].constant", "must be between"},
      {"{motion: rotation, axis: [0, 0, 1], coordinate: elevation}", "{motion: translation, axis: [0, 0, 1], coordinate: elevation}",
       "joints.shoulder.axes[1].motion", "rotations come before translations", "coordinate: rotation, function: bend"},
      {"{motion: rotation, axis: [0, 0, 1]", "{motion: twist, axis: [0, 0, 1]", "joints.shoulder.axes[0].motion", "unknown motion"},
      {"axis: [1, 1, 0]", "axis: [0, 0, 0]", "joints.shoulder.axes[3].axis", "zero-length"},
      {"axis: [1, 1, 0], coordinate: held}", "axis: [1, 1, 0], coordinate: held, offset: 1}", "joints.shoulder.axes[3].offset",
       "unknown field"},
      {"coordinate: flexion, function: ramp", "coordinate: elevation, function: ramp", "joints.elbow.axes[0].coordinate",
       "not a coordinate of joint 'elbow'"},
      {"type: hinge", "type: ball", "joints.elbow.type", "3 coordinates, not 1"},
      {"type: custom", "type: weld", "joints.shoulder.type", "0 coordinates, not 4"},
      {"    axes:\n      - {motion: rotation, axis: [0.6", "    axis:\n      - {motion: rotation, axis: [0.6", "joints[1].axis",
       "did you mean 'axes'"},
      {"insertion: {body: hand, point: [1, -3, 0]}",
       "insertion: {body: hand, point: [1, -3, 0], active: {coordinate: elevation, range: [0, 10]}}",
       "lines.flexor.insertion.active", "only via points may be conditional"},
      {"moving: {coordinate: slide, y: ramp}", "moving: {coordinate: slide}", "lines.flexor.path[3].via.moving",
       "at least one of x, y, z"},
      {"moving: {coordinate: slide, y: ramp}", "moving: {coordinate: slide, w: ramp}", "lines.flexor.path[3].via.moving.w",
       "unknown field"},
      {"moving: {coordinate: slide, y: ramp}", "moving: {coordinate: slider, y: ramp}",
       "lines.flexor.path[3].via.moving.coordinate", "did you mean 'slide'"},
      {"x: lift, z: ramp", "x: lift, z: rampe", "lines.flexor.origin.moving.z", "unknown function 'rampe'"},
      {"range: [20, 120]", "range: [120, 20]", "lines.flexor.path[1].via.active.range", "must not exceed"},
      {"range: [20, 120]", "range: [20]", "lines.flexor.path[1].via.active.range", "[lower, upper]"},
      {"rotation: [[1, 0, 0], [0, 0, -1], [0, 1, 0]], radius: 1",
       "rotation: [[1, 0, 0], [0, 0, -1], [0, 1, 0]], axis: [0, 0, 1], radius: 1", "obstacles.shaft.axis", "not both"},
      {"side: [0, -1, 0]", "side: [0, 0.5, 1]", "obstacles.shaft.side", "perpendicular to its z axis"},
      {"rotation: [[0, 1, 0], [-1, 0, 0], [0, 0, 1]]", "rotation: [[0, 1, 0], [1, 0, 0], [0, 0, 1]]", "obstacles.head.rotation",
       "left-handed"},
      {"pennation_angle: 8", "pennation_angle: 95", "muscles.flexor: deep #1.pennation_angle", "must be between"},
      {"optimal_fibre_length: 12", "optimal_fibre_length: -12", "muscles.flexor: deep #1.optimal_fibre_length",
       "must be between"},
      {"tendon_slack_length: 20", "tendon_slack_lenght: 20", "muscles[0].tendon_slack_lenght",
       "did you mean 'tendon_slack_length'"},
      {"- \"a note: with a colon\"", "- [1, 2]", "import_notes[0]", "expected a name or word"},
  };
  for (const Corruption& c : cases) {
    const std::string text = edited(c.from, c.to);
    SCOPED_TRACE(std::string(c.from) + " -> " + c.to);
    try {
      load_model_text(text, "edited.yaml");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), c.field) << e.what();
      EXPECT_EQ(e.line(), line_of(text, c.line_of ? c.line_of : c.to)) << e.what();
      EXPECT_NE(std::string(e.what()).find("edited.yaml:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
}

// The short forms take the drivers too; a coupling may not follow a coordinate the
// scapulothoracic contact solves, since couplings are applied before that solve.
TEST(GeneralModelFile, CouplingToAScapulothoracicCoordinateIsRefused) {
  std::ifstream in(SINEW_SOURCE_DIR "/models/default_arm.yaml");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  const std::string ur = "UR: {range: [-85, 70], default: 0}";
  ASSERT_NE(text.find(ur), std::string::npos);
  text.replace(text.find("bodies:"), 7, "functions:\n  - {name: follow, kind: linear, slope: 0.1, intercept: 0}\nbodies:");
  const std::string coupled = "UR: {range: [-85, 70], default: 0, driver: coupled, coupled_to: UH, function: follow}";
  const Model ok = load_model_text(std::string(text).replace(text.find(ur), ur.size(), coupled), "coupled.yaml");
  EXPECT_EQ(ok.coordinates[ok.coordinate_index("UR")].driver, CoordinateDriver::coupled);
  const std::string to_ac = "UR: {range: [-85, 70], default: 0, driver: coupled, coupled_to: AC.y, function: follow}";
  text.replace(text.find(ur), ur.size(), to_ac);
  try {
    load_model_text(text, "edited.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "scapulothoracic.joint") << e.what();
    EXPECT_NE(std::string(e.what()).find("'UR' is coupled to 'AC.y'"), std::string::npos) << e.what();
  }
}

TEST(GeneralModelFile, ImportNotesMustBeAList) {
  std::string text = kEveryFeature;
  text = text.substr(0, text.find("import_notes:")) + "import_notes: one note\n";
  try {
    load_model_text(text, "edited.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "import_notes") << e.what();
    EXPECT_EQ(e.line(), line_of(text, "import_notes:")) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected a list"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sinew
