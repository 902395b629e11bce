#pragma once
// The model: the immutable description of an arm, loaded once from a model file
// (models/default_arm.yaml) and never written during evaluation. Everything an
// evaluation computes lives in Data (model/data.hpp), as mjModel/mjData.
//
// Units inside the model are SI: metres, radians, newtons, pascals, square
// metres, kilograms. The file may state cm, mm, degrees or cm²; the loader converts.
#include <string>
#include <vector>

#include "sinew/math/scalar_function.hpp"
#include "sinew/math/spatial.hpp"

namespace sinew {

// What a joint is, for people and for the app's handles; the kinematics read only its axes.
enum class JointType { ball, hinge, weld, custom };

struct Body {
  std::string name;
  int parent = -1;                 // index into Model::bodies; -1 for the root (thorax)
  int joint = -1;                  // index into Model::joints of the joint to the parent
  double mass = 0.0;               // kg
  Vec3 centre_of_mass = Vec3::Zero();  // m, body frame
};

// One elementary motion of a joint: a rotation about, or a translation along, a unit axis, by
// an amount that is a function of one coordinate (or a constant). OpenSim's TransformAxis
// (CustomJoint's SpatialTransform); a ball joint is three rotation axes z, y, x, a hinge one
// rotation about z (docs/conventions.md).
struct JointAxis {
  enum class Motion { rotation, translation };
  Motion motion = Motion::rotation;
  // Unit. Rotations form a body-fixed sequence: each turns about its axis in the frame left by
  // the rotations before it (Simbody's BodyRotationSequence, which OpenSim's CustomJoint uses).
  // Translations are along their axis in the joint's reference frame.
  Vec3 axis = Vec3::UnitZ();
  int coordinate = -1;             // Model::coordinates index; -1: the constant below
  int function = -1;               // Model::functions index: amount = f(q); -1: amount = q
  double constant = 0.0;           // rad or m, when coordinate < 0
};

// A joint connects body `parent` to body `child`. Its reference frame is fixed on the
// parent, its local frame on the child; the joint transform M(q) (rotations, then the
// translation, of the local frame in the reference frame) places the child:
//   parent_T_child = parent_T_reference * M(q) * local_T_child
// where local_T_child = child_T_local.inverse().
struct Joint {
  std::string name;                // e.g. "SC", "GH", "UH"
  JointType type = JointType::ball;
  int parent = -1;
  int child = -1;
  Transform parent_T_reference;    // reference frame on the parent body
  Transform child_T_local;         // local frame on the child body
  std::vector<JointAxis> axes;     // rotations in sequence order, then translations
  int first_coordinate = -1;       // the joint's coordinates are contiguous: ball z, y, x; hinge 1
  int coordinate_count = 0;
};

// Who sets a coordinate's value.
enum class CoordinateDriver {
  user,             // set by the user (posture, motion, sweep)
  scapulothoracic,  // solved to keep the scapula on the thorax
  coupled,          // a function of another coordinate (OpenSim's CoordinateCouplerConstraint)
  locked,           // held at its default value (OpenSim's locked coordinate)
};
const char* to_string(CoordinateDriver driver);

// What a coordinate measures: an angle (rad; degrees on the command line) or a length (m).
enum class CoordinateMotion { rotational, translational };

struct Coordinate {
  std::string name;                // "SC.z", "SC.y", "SC.x", ..., "UH", "UR"
  int joint = -1;
  CoordinateMotion motion = CoordinateMotion::rotational;
  double lower = 0.0, upper = 0.0; // rad or m, physiological range
  double default_value = 0.0;      // rad or m
  CoordinateDriver driver = CoordinateDriver::user;
  bool clamped = true;             // user values beyond [lower, upper] are clamped (OpenSim's `clamped`)
};

// Degrees on the command line and in outputs for angles, metres for lengths.
double display_scale(const Coordinate& c);      // model units (rad or m) → display units
const char* display_unit(const Coordinate& c);  // "deg" or "m"

// Most couplers a model may have (the coupled moment arms keep their chain-rule rates on the stack).
inline constexpr int kMaxCouplers = 64;

// q[dependent] = function(q[independent]), applied in Model::couplers order (independent
// coordinates first) at every evaluation.
struct CoordinateCoupler {
  int dependent = -1;
  int independent = -1;
  int function = -1;               // Model::functions index
};

// The thorax surface the scapula glides on: an ellipsoid fixed to the thorax body.
struct Ellipsoid {
  int body = 0;
  Vec3 centre = Vec3::Zero();      // m, body frame
  Vec3 radii = Vec3::Ones();       // m, semi-axes along the body's x, y, z
};

// One regressed girdle angle (rad) of the scapulohumeral rhythm: offset + elevation * Hz + plane * Hy,
// Hz and Hy the humerus's thoracohumeral elevation and plane of elevation (kinematics/rhythm.hpp).
struct RhythmTerms {
  double offset = 0.0;             // rad, the angle with the arm hanging (Hz = 0)
  double elevation = 0.0;          // rad per rad
  double plane = 0.0;              // rad per rad
};

// How the scapula's one free rotation is set once the two guide points are on the thorax
// (docs/conventions.md). Three forms:
//  - upward rotation on the clavicle: AC.z = offset + ratio * (GH elevation), GH elevation being
//    the angle between the humeral long axis and the GH reference frame's y axis; ratio = 0
//    holds AC.z at `offset`;
//  - regression (the scapulohumeral rhythm of de Groot & Brand 2001, kinematics/rhythm.hpp): the
//    scapula's lateral rotation on the thorax = offset + elevation * Hz + plane * Hy, with Hz and
//    Hy the humerus's thoracohumeral elevation and plane of elevation; SC stays the user's;
//  - regression driving the clavicle too (`clavicle`): the clavicle's protraction and elevation
//    on the thorax follow their regressions as well, the scapula's lateral rotation its own, and
//    AC.z is held at its default; SC and AC are then all solved (kinematics/scapulothoracic.hpp,
//    GirdleEquations).
struct ScapularRhythm {
  double offset = 0.0;             // rad: AC.z, or the lateral rotation with the arm hanging
  double ratio = 0.0;              // rad per rad (upward rotation form)
  double elevation = 0.0;          // rad per rad (regression)
  double plane = 0.0;              // rad per rad (regression)
  bool regression = false;         // the regression form
  bool clavicle = false;           // the regression drives the clavicle (SC) too
  RhythmTerms clavicle_protraction;  // DSEM clavicle Y (Cy) on the thorax (clavicle form)
  RhythmTerms clavicle_elevation;    // DSEM clavicle Z (Cz) on the thorax (clavicle form)
  // Clavicle form: the scapula's protraction (DSEM Y, Sy) follows its regression instead of AC.z
  // being held. Solves fewer postures, mostly far outside DAS3's AC ranges (docs/validation.md).
  bool protraction = false;
  RhythmTerms scapula_protraction;
};

// A ligament from the body the scapula hangs from (the clavicle) to the scapula, held in the
// girdle's equilibrium as a tension of unknown size >= 0 along the line between its two ends
// (loads/girdle_equilibrium.hpp): only its line of action enters, no rest length or stiffness.
struct GirdleLigament {
  bool enabled = false;
  int origin_body = -1;            // the parent body of Scapulothoracic::joint (the clavicle)
  Vec3 origin = Vec3::Zero();      // m, origin body frame
  Vec3 insertion = Vec3::Zero();   // m, scapula frame
};

struct Scapulothoracic {
  bool enabled = false;
  int joint = -1;                  // the joint whose angles are solved (AC)
  int clavicle_joint = -1;         // the joint above it (SC), solved too when the rhythm drives the clavicle
  int scapula = -1;                // body carrying the guide points
  int humerus = -1;                // body whose elevation drives the rhythm
  Ellipsoid thorax;
  Vec3 guide_points[2] = {Vec3::Zero(), Vec3::Zero()};  // m, scapula frame (TS, AI)
  ScapularRhythm rhythm;
  GirdleLigament conoid;           // the conoid ligament, clavicle to coracoid
};

// The glenoid fossa, for judging the direction of the glenohumeral reaction
// (loads/joint_reactions.hpp, docs/joint_loads.md). Its frame is fixed on the parent body of
// `joint` (the scapula), with its origin at the joint centre (the humeral-head centre):
//   x: the glenoid normal, from the joint centre towards the glenoid centre;
//   y: superior, the model file's `superior` direction made perpendicular to x;
//   z = x × y (anterior, for a right scapula).
// A joint force pressing the humerus onto the scapula is inside the glenoid when it points
// along +x and its polar angles (DAS3's: θ towards ±y, φ about y in the x-z plane) satisfy
// (θ/half_angle_y)² + (φ/half_angle_z)² ≤ 1.
struct Glenoid {
  bool enabled = false;
  int joint = -1;                  // index into Model::joints (GH)
  Vec3 centre = Vec3::Zero();      // m, parent body frame
  Transform parent_T_glenoid;      // the glenoid frame above, in the parent body frame
  double half_angle_y = 0.0;       // rad, superior-inferior half-angle of the cone
  double half_angle_z = 0.0;       // rad, anterior-posterior half-angle
};

// Humerothoracic range of motion (docs/model_file.md, Range of motion): where the humerus may point, and
// how far it may turn about its long axis, relative to the thorax, whatever the girdle and GH
// angles that put it there (kinematics/humerothoracic.hpp). Angles (rad), thorax frame:
//   direction d: the long axis, from the GH centre (the humerus origin) to the elbow centre;
//   elevation: the angle between d and the thorax's -y (0: hanging);
//   plane of elevation: atan2(-d_z, d_x): 0 the coronal plane (abduction), +90° forward
//     flexion, -90° extension, ±180° across the body (Pearl et al. 1992's globe);
//   axial rotation: the twist left once the shortest swing from hanging is taken out, with the
//     humerus frame parallel to the thorax frame as neutral (0: forearm forward at the side and
//     at 90° of coronal abduction, elbow flexed); positive internal.
// Allowed: elevation ≤ max_elevation(plane), rotation within [-external, internal] (elevation),
// and, with clear_of_thorax, the segment GH centre to elbow centre outside the scapulothoracic
// ellipsoid.
struct HumerothoracicLimits {
  bool enabled = false;
  int humerus = -1;                 // body index
  int elbow = -1;                   // joint index: its centre ends the long axis
  Vec3 long_axis = -Vec3::UnitY();  // unit, humerus frame
  double length = 0.0;              // m, GH centre to elbow centre
  // Maximum elevation by plane: vertices with planes increasing over less than a turn, linear
  // between them and from the last back round to the first.
  std::vector<double> planes, max_elevations;
  // Axial rotation range by elevation: rows with elevations increasing, linear between them,
  // held beyond the first and last. Both magnitudes ≥ 0.
  std::vector<double> rotation_elevations, max_internal, max_external;
  bool clear_of_thorax = false;
};

struct Limits {
  HumerothoracicLimits humerothoracic;
};

enum class ObstacleShape { sphere, cylinder, ellipsoid, torus };
const char* to_string(ObstacleShape shape);

// A wrapping obstacle fixed to a body. Its frame (body_T_obstacle) has its origin at the
// centre; a cylinder's axis is the frame's z axis and its length is centred on the origin;
// an ellipsoid's semi-axes lie along the frame's x, y, z; a torus's axis is the frame's z
// axis and its ring lies in the frame's x-y plane.
struct Obstacle {
  std::string name;
  int body = -1;
  ObstacleShape shape = ObstacleShape::sphere;
  Transform body_T_obstacle;
  double radius = 0.0;             // m; tori: the tube's radius (OpenSim inner_radius); unused
                                   // for ellipsoids
  double length = 0.0;             // m, cylinders only
  // Cylinders: the side of the axis the line must pass on, a unit vector in the obstacle's
  // x-y plane (e.g. +x); zero = no side preference (wrap only where the straight line
  // would enter the cylinder, the shorter way round). Ellipsoids: any unit vector, the side
  // of the centre a line that enters the ellipsoid must pass on; tori: in the x-y plane, the half of the ring the
  // line bears on (docs/wrapping.md).
  Vec3 side = Vec3::Zero();
  Vec3 radii = Vec3::Zero();       // m, ellipsoids: semi-axes along the frame's x, y, z
  double ring_radius = 0.0;        // m, tori: radius of the tube's centre circle (OpenSim
                                   // outer_radius), > radius
};

struct PathPoint {
  int body = -1;
  Vec3 position = Vec3::Zero();    // m, body frame
  // OpenSim's MovingPathPoint: the position in the body frame is body_T_frame *
  // (f_x(q), f_y(q), f_z(q)) with q = q[moving_coordinate]; functions index Model::functions.
  int moving_coordinate = -1;
  int moving_function[3] = {-1, -1, -1};
  Transform body_T_frame;
  // OpenSim's ConditionalPathPoint: on the path only while q[active_coordinate] lies in
  // [active_lower, active_upper]; -1: always.
  int active_coordinate = -1;
  double active_lower = 0.0, active_upper = 0.0;
};

// One element between origin and insertion, in path order.
struct PathElement {
  enum class Kind { obstacle, via } kind = Kind::obstacle;
  int obstacle = -1;               // index into Model::obstacles (kind == obstacle)
  PathPoint via;                   // kind == via
};

struct ActionLine {
  std::string name;                // e.g. "deltoid_lateral"
  int muscle = -1;
  PathPoint origin;
  PathPoint insertion;
  std::vector<PathElement> path;   // ordered obstacles and via points
  double pcsa_fraction = 1.0;      // share of the muscle's PCSA carried by this line
};

struct Muscle {
  std::string name;
  double pcsa = 0.0;               // m²
  double max_stress = 0.0;         // Pa (σ_max); F_max = pcsa * max_stress (seed eq. 6.3)
  // Kept from an imported OpenSim muscle for fibre dynamics; unused by the action lines.
  double optimal_fibre_length = 0.0;   // m
  double tendon_slack_length = 0.0;    // m
  double pennation_angle = 0.0;        // rad, at optimal fibre length
  std::vector<int> lines;
};

// The frame axis (0 x, 1 y, 2 z) nearest to the first axis of `joint` that coordinate c drives
// (a ball joint's z, y, x; a hinge's z); 2 when c drives none. For labels and handles.
int principal_axis(const Joint& joint, int coordinate);

struct Model {
  std::string name;
  std::string source_file;
  std::vector<Body> bodies;        // topologically ordered: a parent precedes its children
  std::vector<Joint> joints;
  std::vector<Coordinate> coordinates;
  std::vector<CoordinateCoupler> couplers;
  std::vector<ScalarFunction> functions;  // joint axes, couplers, moving path points
  Scapulothoracic scapulothoracic;
  Glenoid glenoid;
  Limits limits;                   // ranges beyond each coordinate's own (optional)
  std::vector<Obstacle> obstacles;
  std::vector<Muscle> muscles;
  std::vector<ActionLine> lines;
  double default_max_stress = 600e3;  // Pa; seed eq. 3.16 (Berme et al. 1987)
  Vec3 gravity = Vec3(0.0, -9.81, 0.0);  // m/s², world (thorax) frame
  // What an import left out or approximated (e.g. OpenSim forces sinew does not model), one
  // line each; check-model prints them.
  std::vector<std::string> import_notes;
  int hand_body = -1;              // body where a hand load is applied
  Vec3 hand_point = Vec3::Zero();  // m, hand body frame

  int body_index(const std::string& name) const;        // -1 if absent
  int joint_index(const std::string& name) const;
  int coordinate_index(const std::string& name) const;
  int line_index(const std::string& name) const;
  double max_force(int line) const;                      // N
};

}  // namespace sinew
