#pragma once
// The joint loads of an optimal solve drawn as arrows (SPEC §10, "the shoulder in
// equilibrium"): the humeral head's push on the glenoid with DAS3's cone of stable directions
// (loads/joint_reactions.hpp, GlenoidLoad), the thorax's push on the scapula at TS and AI and
// the conoid ligament's pull (ThoraxContact). All of it goes into one TubeBatch, drawn with one
// call. No OpenGL here.
#include <vector>

#include <Eigen/Core>

#include "document.hpp"
#include "sinew/model/model.hpp"
#include "tubes.hpp"

namespace sinew::studio {

// A push is drawn as an arrow that ends at the point it pushes on and points along the force:
// 1 mm per 5 N (a 50 N push is 1 cm), capped so that a large force does not cross the scene.
inline constexpr double kArrowMetresPerNewton = 2e-4;
inline constexpr double kMaxArrowLength = 0.2;      // m (1000 N)
inline constexpr double kArrowRadius = 0.0025;      // m, the shaft
inline constexpr double kArrowHeadLength = 0.012;   // m, shortened on short arrows
inline constexpr double kArrowHeadRadius = 0.006;   // m
inline constexpr double kGlenoidConeLength = 0.06;  // m, from apex to rim
inline constexpr int kGlenoidConeRimPoints = 48;
inline constexpr int kGlenoidConeGenerators = 8;    // lines from apex to rim

inline const Eigen::Vector4f kInsideConeColour(0.15f, 0.95f, 0.35f, 1.0f);
inline const Eigen::Vector4f kOutsideConeColour(1.0f, 0.12f, 0.12f, 1.0f);
inline const Eigen::Vector4f kThoraxContactColour(1.0f, 0.55f, 0.0f, 1.0f);
inline const Eigen::Vector4f kConoidColour(0.8f, 0.35f, 1.0f, 1.0f);
inline constexpr double kLigamentRadius = 0.0012;  // m, the conoid ligament's line
inline const Eigen::Vector4f kGlenoidConeColour(0.85f, 0.85f, 0.95f, 1.0f);

// m: the drawn length of an arrow for a force of `newtons`.
double arrow_length(double newtons);

// Appends an arrow for `force` (N, world) ending at `point` (m, world): shaft and conical head,
// tip at `point`, tail at point − arrow_length(|F|) F/|F|. Nothing for a force under 1 mN.
void append_arrow(TubeBatch& batch, const Vec3& point, const Vec3& force, const Eigen::Vector4f& colour);

// Unit directions on the rim of DAS3's elliptical cone, in the glenoid frame (x the normal into
// the glenoid): the directions whose polar angles (θ = asin f_y, φ = atan2(f_z, f_x)) satisfy
// (θ/a_y)² + (φ/a_z)² = 1, at n evenly spaced parameters t (θ = a_y sin t, φ = a_z cos t).
std::vector<Vec3> glenoid_cone_rim(const Glenoid& glenoid, int n);

// The glenoid frame and centre in the world at the evaluated posture (needs glenoid.enabled).
Mat3 world_R_glenoid(const Model& model, const Data& data);
Vec3 glenoid_centre(const Model& model, const Data& data);

// The cone as a wireframe: its rim and a few generators, apex at the glenoid centre, opening
// towards the humeral head (the side a stable push comes from), so an arrow ending at the
// apex lies inside the drawn cone exactly when its force is inside DAS3's.
void append_glenoid_cone(TubeBatch& batch, const Model& model, const Data& data, const Eigen::Vector4f& colour);

// A pull is drawn as an arrow that starts at the point it pulls on: the conoid ligament's on the
// scapula, along the ligament, which is drawn as a thin line from insertion to origin.
// Every load of the document's last optimal solve (nothing otherwise). Returns the arrows drawn.
int append_joint_loads(const Document& doc, TubeBatch& batch);

}  // namespace sinew::studio
