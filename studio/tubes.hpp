#pragma once
// Muscle lines as shaded tubes: every line's wrapped path swept by a circle, all lines in one
// vertex/index batch so the renderer draws them with one call. Also the ray test that picks
// the tube under the mouse. No OpenGL here.
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "sinew/math/spatial.hpp"

namespace sinew::studio {

inline constexpr int kTubeSides = 8;  // around a tube: round enough at a few mm across
inline constexpr int kTubeVertexFloats = 10;  // position, normal, RGBA

// One straight piece of a tube, for picking.
struct TubeSegment {
  Eigen::Vector3f a, b;
  float radius = 0;
  int line = -1;
};

struct TubeBatch {
  std::vector<float> vertices;           // kTubeVertexFloats per vertex
  std::vector<std::uint32_t> indices;    // 3 per triangle, counter-clockwise from outside
  std::vector<TubeSegment> segments;
  void clear() { vertices.clear(), indices.clear(), segments.clear(); }
  std::size_t vertex_count() const { return vertices.size() / kTubeVertexFloats; }
};

// Appends a tube of `radius` (m) through `path` (points closer than 1 µm to the previous one
// are skipped; fewer than two distinct points draw nothing). Rings are carried along the
// path by parallel transport, so the tube does not twist; ring normals are unit and
// radial; the ends are open (they sit on the bones).
void append_tube(TubeBatch& batch, const std::vector<Vec3>& path, double radius, const Eigen::Vector4f& colour, int line);

struct TubeHit {
  int line = -1;                                           // -1: none
  double distance = std::numeric_limits<double>::infinity();  // along the ray, m
};

// The first tube a ray (origin, unit direction) meets, each piece taken as a capsule of its
// radius, or of `min_radius` when that is larger (a tolerance of a few pixels for thin tubes).
TubeHit pick_tube(const std::vector<TubeSegment>& segments, const Vec3& origin, const Vec3& direction,
                  double min_radius = 0);

// A tube radius for an action line of cross-section `pcsa` (m²): the radius of a circle of
// that area, times kTubeAreaScale, kept within [kMinTubeRadius, kMaxTubeRadius]; so thickness
// grows as √PCSA and the strongest muscles do not hide the rest.
inline constexpr double kTubeAreaScale = 0.35;
inline constexpr double kMinTubeRadius = 0.0012;  // m
inline constexpr double kMaxTubeRadius = 0.006;   // m
double tube_radius(double pcsa);

}  // namespace sinew::studio
