#pragma once
// The scene: plain drawable values made from the document, rebuilt when the document's
// version or the view options change. The renderer draws it; nothing here knows OpenGL.
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "bone_mesh.hpp"
#include "document.hpp"
#include "tubes.hpp"

namespace sinew::studio {

// Unit shapes the renderer has meshes for: a sphere of radius 1 at the origin, and a
// cylinder of radius 1 along z from 0 to 1.
enum class Shape { sphere, cylinder };

struct Solid {
  Shape shape = Shape::sphere;
  Eigen::Matrix4f world_T_shape = Eigen::Matrix4f::Identity();  // scale included
  Eigen::Vector4f colour = Eigen::Vector4f::Ones();             // RGBA, A < 1 is translucent
};

// Bone meshes of a model, in its body frames, loaded once (bone_meshes.cpp).
struct BoneMeshSet {
  std::vector<TriangleMesh> meshes;
  std::vector<int> body_mesh;          // [n_bodies] index into meshes, or -1: generated shapes
  // The hand's generated shape, in the hand frame: palm normal (out of the palm) and the
  // direction across the palm towards the thumb, from the model's neutral posture.
  Vec3 palm_normal = Vec3::UnitX(), thumb_side = -Vec3::UnitZ();
  bool has(int body) const { return body >= 0 && body < int(body_mesh.size()) && body_mesh[body] >= 0; }
};

struct MeshInstance {
  int mesh = 0;                                                  // BoneMeshSet::meshes
  Eigen::Matrix4f world_T_mesh = Eigen::Matrix4f::Identity();
  Eigen::Vector4f colour = Eigen::Vector4f::Ones();
};

// What the tubes' colour shows.
enum class LineColouring { activation, moment_arm, max_torque };
inline constexpr int kLineColouringCount = 3;
const char* line_colouring_name(LineColouring c);

// Activations shown instead of the document's solve: a result's frame during playback.
struct ShownActivations {
  bool from_result = false;
  const double* values = nullptr;  // [n_lines]; null with from_result: that frame has none
  bool operator==(const ShownActivations&) const = default;
};

// How the scene is drawn (the app's view state, not part of the document).
struct SceneOptions {
  const BoneMeshSet* bones = nullptr;  // null: generated shapes only
  LineColouring colouring = LineColouring::activation;
  int coordinate = 0;                  // moment arm / max torque about this coordinate
  int selected_line = -1;              // drawn highlighted
  ShownActivations shown{};            // activation colouring: a result's frame, or the solve's
  bool operator==(const SceneOptions&) const = default;
};

struct Scene {
  // Which build this is: each build_scene gives a new one (0: none), so the renderer uploads
  // the tubes and the floor only when the scene changed, not every frame it is drawn.
  std::uint64_t serial = 0;
  std::vector<Solid> solids;           // opaque or translucent shaded shapes
  std::vector<Solid> wire_solids;      // obstacles, drawn as wireframes
  std::vector<MeshInstance> bones;
  TubeBatch tubes;                     // every visible line, one batch
  TubeBatch loads;                     // joint-load arrows and the glenoid's cone, one batch (joint_loads.hpp)
  int arrow_count = 0;                 // arrows in `loads`
  // Per line, what its colour shows (activation 0..1, m, N·m); `values_known` false when
  // there is nothing to show (no activation solution); `value_scale` is the legend's end.
  Eigen::VectorXd line_values;
  bool values_known = false;
  double value_scale = 1;
  Eigen::AlignedBox3d bounds;          // m, world: what the default view frames
};

// Colours, shared with the tests that look for them in screenshots.
inline const Eigen::Vector4f kBoneColour(0.90f, 0.85f, 0.72f, 1.0f);
inline const Eigen::Vector4f kThoraxColour(0.85f, 0.78f, 0.70f, 0.30f);
inline const Eigen::Vector4f kObstacleColour(0.35f, 0.65f, 0.95f, 1.0f);
inline const Eigen::Vector4f kSelectedLineColour(1.0f, 0.95f, 0.35f, 1.0f);
inline const Eigen::Vector3f kBackgroundColour(0.16f, 0.17f, 0.20f);

inline const Eigen::Vector4f kUnsolvedLineColour(0.42f, 0.44f, 0.50f, 1.0f);  // no activations known

// Activation 0 → blue, 1 → red (SPEC §5), through cyan, green and orange.
Eigen::Vector4f activation_colour(double a);
// A signed value over its scale, -1 → blue, 0 → grey, +1 → red.
Eigen::Vector4f signed_colour(double v);

Scene build_scene(const Document& doc, const SceneOptions& options = {});

// What a view of the whole model frames (m, world): the bones' vertices (of `bones`, the set the
// scene was built with), points on every shaded shape's surface, and the tubes' vertices.
std::vector<Eigen::Vector3d> framing_points(const Scene& scene, const BoneMeshSet* bones);

// Which way the model faces: the yaw (rad, about world y) that turns sinew's axes (x lateral,
// y up, z posterior: yaw_about_y(θ) x is the model's lateral, of a right arm) onto the model's,
// for the preset views and the orientation key. Models differ: sinew's and DAS3/DAS4's
// thorax frames are x lateral, z posterior; OpenSim's convention (arm26) is x anterior, z
// right; MoBL-ARMS turns its thorax a quarter turn about y. Read from the posture: the lateral
// direction is the horizontal part of root → humerus (st.humerus, or the body named so),
// snapped to the nearest of ±x, ±z; 0 where the model has no humerus.
double facing_yaw(const Document& doc);

// The points a line is drawn through, origin to insertion, along its wrapped path.
void line_path(const Model& model, const Data& data, int line, std::vector<Vec3>& out);

// The bone meshes for `model`: sinew's default model gets the DAS4 bones in
// SINEW_STUDIO_ASSETS/bones; an .osim model gets the .vtp geometry files found next to it
// (or in its Geometry/ folder); bodies without a mesh keep the generated shapes.
BoneMeshSet load_bone_meshes(const Model& model, const std::string& assets_dir);

}  // namespace sinew::studio
