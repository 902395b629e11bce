#pragma once
// The scapulohumeral rhythm: the scapula's orientation on the thorax as a function of the
// humerus's (de Groot & Brand 2001, Clin Biomech 16:735, "A three-dimensional regression model of
// the shoulder rhythm"; coded the same way in DAS3's estimate_shoulder_angles.m).
//
// Angles are those of the Delft shoulder model (DSEM) and DAS3, whose thorax and body frames this
// model's are (x lateral, y up, z posterior), with their Euler orders, not ISB's:
//  - humerus on thorax, Y-Z-Y: R = Ry(Hy) Rz(Hz) Ry(Hyy). Hz (elevation) is the angle between the
//    humerus's y axis and the thorax's; Hy (plane of elevation) is 0 for abduction in the frontal
//    plane and +90 deg for forward flexion;
//  - scapula (and clavicle) on thorax, Y-Z-X: R = Ry(Sy) Rz(Sz) Rx(Sx). Sy protraction, Sz lateral
//    (upward) rotation, Sx tilt. Sz = asin(x_scapula . y_thorax): the elevation of the scapula's x
//    axis above the horizontal.
//
// The regression is linear in Hz, whose apex at the hanging arm is rounded off over 1 deg
// (rhythm.cpp), and in Hy, which is undefined with the arm hanging (Hz = 0) and periodic.
// Two engineering choices keep the rhythm continuous over the whole sphere of humerus
// directions: the plane term fades in over the first kPlaneFadeElevation of elevation
// (smoothstep), and Hy counts from -90 deg (extension) to 180 deg (across the chest), the arc
// behind the back from 180 to 270 deg mapping linearly back from 180 to -90 deg.
#include "sinew/math/spatial.hpp"
#include "sinew/model/model.hpp"

namespace sinew {

inline constexpr double kPlaneFadeElevation = 20.0 * 3.14159265358979323846 / 180.0;  // rad
inline constexpr double kElevationRounding = 1.0 * 3.14159265358979323846 / 180.0;    // rad (rhythm.cpp)

// Thoracohumeral angles (rad) from the humerus's y axis in the thorax frame.
struct HumerusAngles {
  double elevation = 0.0;  // Hz, 0..pi
  double plane = 0.0;      // Hy, -pi..pi (undefined, 0, at the hanging arm)
};
HumerusAngles humerus_angles(const Vec3& humerus_y);

// DSEM Y-Z-X angles (Sy, Sz, Sx) of a rotation, and the rotation from them.
Vec3 angles_yzx(const Mat3& r);
inline Mat3 rotation_yzx(const Vec3& a) { return rotation_y(a[0]) * rotation_z(a[1]) * rotation_x(a[2]); }

// The regression's residual g = Sz(scapula) - (offset + elevation Hz + plane P(Hy, Hz)) and its
// derivatives by the angular velocities of the scapula and of the humerus (both in the thorax
// frame): dg = d_scapula . w_scapula + d_humerus . w_humerus. At the hanging arm (sin Hz < 1e-9)
// the cone apex of Hz has no derivative; it is taken as zero there.
struct RhythmResidual {
  double value = 0.0;
  Vec3 d_scapula = Vec3::Zero();  // by the body's angular velocity (the scapula's, or regression_residual's body)
  Vec3 d_humerus = Vec3::Zero();
};
RhythmResidual rhythm_residual(const ScapularRhythm& rhythm, const Mat3& thorax_R_scapula, const Mat3& thorax_R_humerus);

// The lateral rotation the regression asks for at these humerus angles, rad.
double rhythm_lateral_rotation(const ScapularRhythm& rhythm, const HumerusAngles& h);

// Which Y-Z-X angle of a body on the thorax a regression line sets: the first, Y (protraction:
// atan2(-x_z, x_x) of the body's x axis), or the second, Z (elevation or lateral rotation:
// asin(x_y)). Both depend on the body's x axis only; the third, X, is the axial rotation about it.
enum class YzxAngle { y, z };

// Any regressed angle: offset + elevation * Hz + plane * Hy, with Hz rounded at the apex and the
// plane term faded in and mapped as above, rad.
double rhythm_target(const RhythmTerms& terms, const HumerusAngles& h);

// The residual angle(body) - rhythm_target(humerus) and its derivatives by the angular velocities
// of the body and of the humerus (thorax frame), as rhythm_residual for any regressed angle.
RhythmResidual regression_residual(const RhythmTerms& terms, YzxAngle angle, const Mat3& thorax_R_body,
                                   const Mat3& thorax_R_humerus);

// de Groot & Brand 2001's slopes (deg per deg; as coded in DAS3's estimate_shoulder_angles.m):
// clavicle Y (protraction) +0.120 Hy - 0.242 Hz, clavicle Z (elevation) -0.046 Hy + 0.123 Hz,
// scapula Z (lateral rotation) -0.079 Hy + 0.396 Hz.
inline constexpr RhythmTerms kClavicleProtractionSlopes{0.0, -0.242, 0.120};
inline constexpr RhythmTerms kClavicleElevationSlopes{0.0, 0.123, -0.046};
inline constexpr RhythmTerms kLateralRotationSlopes{0.0, 0.396, -0.079};
inline constexpr RhythmTerms kScapulaProtractionSlopes{0.0, -0.049, 0.140};

// The regression driving the clavicle with the published slopes and the model's own rest as the
// offsets: the clavicle's and scapula's angles at the default posture, less the slopes times the
// humerus's angles there (Hz = 0 on the default model). For `--rhythm`. The model must have a
// scapulothoracic contact whose AC joint's parent hangs from the thorax by a ball joint.
ScapularRhythm default_regression_rhythm(const Model& model);

}  // namespace sinew
