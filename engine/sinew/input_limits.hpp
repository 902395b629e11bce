#pragma once
// The magnitudes sinew accepts in its inputs (model and problem files, tables, the command
// line), SI units. Every input number is finite; these bounds add that every quantity derived
// from them at load (F_max = PCSA·σ_max, weights m·g, world transforms, moments r × F, the
// solvers' products and squares) stays finite and far from where double arithmetic loses all
// precision. A value beyond its bound is almost always a unit mistake (mm read as m, N/cm² as
// Pa) and is refused with the field named, never carried on as inf or NaN.
// docs/model_file.md ("Limits") lists them for users.
#include <cmath>
#include <string>

namespace sinew::limits {

// Closed interval [lowest, highest] in SI units; `unit` names them in messages.
struct Bounds {
  double lowest;
  double highest;
  const char* unit;
};

// "" when `value` lies in `bounds`, else what is wrong ("must be between 0.0001 and 10 m,
// got 1e+300 m"). `value` is in SI units.
std::string check(double value, const Bounds& bounds);

// ---- Model files ------------------------------------------------------------------------
// Any coordinate of a point, a centre or a frame origin, m: a human arm spans under 1 m.
inline constexpr double kLargestLength = 10.0;
// Radii and lengths of obstacles and of the thorax ellipsoid, m. Below 10 µm the wrapping
// solver's finite-difference step (1e-7 m, wrapping/wrap_path.cpp) would be more than a
// hundredth of the radius.
inline constexpr double kSmallestSize = 1e-5;
inline constexpr Bounds kPosition{-kLargestLength, kLargestLength, "m"};
inline constexpr Bounds kSize{kSmallestSize, kLargestLength, "m"};
// Mass of one body, kg (a whole human body is under 200 kg).
inline constexpr Bounds kMass{0.0, 1000.0, "kg"};
// Each component of gravity, m/s² (9.81 on Earth).
inline constexpr Bounds kGravity{-100.0, 100.0, "m/s²"};
// PCSA of one muscle, m² (10 000 cm²; the largest human muscles have some 0.02 m²).
inline constexpr Bounds kPcsa{1e-10, 1.0, "m²"};
// Maximum muscle stress σ_max, Pa: the default is 600 kPa (seed eq. 3.16); 10 MPa is more than
// ten times any value in use.
inline constexpr Bounds kMaxStress{1.0, 1e7, "Pa"};
// F_max = pcsa_fraction · PCSA · σ_max of one line, N (derived; checked after the two above).
inline constexpr Bounds kMuscleForce{0.0, 1e6, "N"};
// Coordinate ranges and defaults, and the rhythm's offset, rad: a full turn either way.
inline constexpr double kTurn = 2.0 * 3.14159265358979323846;
inline constexpr Bounds kAngle{-kTurn, kTurn, "rad"};
// Optimal fibre and tendon slack lengths of a muscle, m (0: not given).
inline constexpr Bounds kMuscleLength{0.0, kLargestLength, "m"};
// Pennation angle at optimal fibre length, rad: from 0 to just under 90°.
inline constexpr Bounds kPennation{0.0, 1.57, "rad"};
// Every number of a function (knots, coefficients, values, scale), in SI: beyond 1e6 a joint
// axis or a path point would leave any arm, and the spline's products stay far from overflow.
inline constexpr Bounds kFunctionValue{-1e6, 1e6, ""};
// The ends of a coordinate's range (and of a conditional path point's), rad or m. OpenSim models
// mark a coordinate without limits by a range such as ±99999.9 (DAS4) or a little beyond ±2π
// (MoBL-ARMS' r_x): accepted, so that an imported model converts. Defaults stay within kAngle
// (rotational) or kPosition (translational).
inline constexpr Bounds kCoordinateRange{-1e6, 1e6, "rad or m"};
// Scapular rhythm ratio, rad of AC.z per rad of GH elevation (published rhythms are near 0.5).
inline constexpr Bounds kRhythmRatio{-10.0, 10.0, "rad/rad"};

// ---- Loads and static-optimisation problems -----------------------------------------------
// Requested joint torques and moments at the hand, N·m (human joints give some 100 N·m).
inline constexpr Bounds kTorque{-1e6, 1e6, "N·m"};
// Hand forces, N.
inline constexpr Bounds kForce{-1e7, 1e7, "N"};
// Torque per unit activation of one muscle about one axis, N·m. A model gives at most the
// largest F_max times kLargestLength (1e7); a problem file may hold more, and the solvers
// equilibrate its rows and columns, tested to 1e15 (tests/optimisation/cli_test.cpp), where
// squares (1e30) are still far from overflow.
inline constexpr Bounds kTorquePerActivation{-1e15, 1e15, "N·m"};
// Cost weights: their ratio (up to 1e12) is what matters; beyond it the solver's scaling fails.
inline constexpr Bounds kWeight{1e-6, 1e6, ""};
// Exponent p of Σ a^p and n of the stress cost: beyond 100, a^p of small activations
// (0.001^100 = 1e-300) underflows to zero and the criterion tends to min/max (--cost min_max).
inline constexpr Bounds kExponent{1.0, 100.0, ""};

}  // namespace sinew::limits
