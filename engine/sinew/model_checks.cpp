#include "sinew/model_checks.hpp"

#include <cmath>
#include <cstdio>

#include "sinew/wrapping/wrap_lines.hpp"

namespace sinew {

namespace {
struct FixedPoint {
  std::string field;  // lines.<name>.origin, .path[k].via, .insertion
  Vec3 world;
};

// True when world point `p` lies inside `obstacle` as placed in `data` (strictly: on the
// surface is outside, as the wrapping kernels take it).
bool inside(const Obstacle& obstacle, const Transform& world_T_obstacle, const Vec3& p, double& depth) {
  const Vec3 local = world_T_obstacle.inverse() * p;
  switch (obstacle.shape) {
    case ObstacleShape::sphere: depth = obstacle.radius - local.norm(); return depth > kCoincidentPoints;
    case ObstacleShape::cylinder:
      depth = obstacle.radius - local.head<2>().norm();
      return depth > kCoincidentPoints && std::abs(local.z()) < 0.5 * obstacle.length;
    case ObstacleShape::ellipsoid:
      // (1 - scaled radius) times the smallest semi-axis: no more than the true depth.
      depth = (1.0 - local.cwiseQuotient(obstacle.radii).norm()) * obstacle.radii.minCoeff();
      return depth > kCoincidentPoints;
    case ObstacleShape::torus: {
      const double from_ring = local.head<2>().norm() - obstacle.ring_radius;
      depth = obstacle.radius - std::sqrt(from_ring * from_ring + local.z() * local.z());
      return depth > kCoincidentPoints;
    }
  }
  return false;
}

std::string millimetres(double metres) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3g mm", 1e3 * metres);
  return s;
}
}  // namespace

std::vector<ModelFinding> check_model_geometry(const Model& model, const Data& data) {
  std::vector<ModelFinding> findings;
  for (const ActionLine& line : model.lines) {
    const std::string prefix = "lines." + line.name;
    // The points as the path has them at this posture: moving points where their functions put
    // them, conditional points only where they are on the path.
    std::vector<FixedPoint> fixed{{prefix + ".origin", path_point_world(model, data, line.origin)}};
    for (size_t k = 0; k < line.path.size(); ++k)
      if (line.path[k].kind == PathElement::Kind::via && on_path(line.path[k].via, data))
        fixed.push_back({prefix + ".path[" + std::to_string(k) + "].via", path_point_world(model, data, line.path[k].via)});
    fixed.push_back({prefix + ".insertion", path_point_world(model, data, line.insertion)});

    for (size_t k = 1; k < fixed.size(); ++k) {
      const double gap = (fixed[k].world - fixed[k - 1].world).norm();
      if (gap < kCoincidentPoints)
        findings.push_back({FindingSeverity::error, fixed[k].field,
                            "coincides with " + fixed[k - 1].field.substr(prefix.size() + 1) + " at the default posture (" +
                                millimetres(gap) + " apart): the line has no direction there, so no moment arm"});
    }
    for (const PathElement& e : line.path) {
      if (e.kind != PathElement::Kind::obstacle) continue;
      const Obstacle& obstacle = model.obstacles[e.obstacle];
      for (const FixedPoint& p : fixed) {
        double depth = 0.0;
        if (inside(obstacle, data.world_T_obstacle[e.obstacle], p.world, depth))
          findings.push_back({FindingSeverity::warning, p.field,
                              "lies inside obstacle '" + obstacle.name + "' of its path at the default posture (" +
                                  millimetres(depth) + " under its surface): the line cannot wrap it there"});
      }
    }
  }
  return findings;
}

}  // namespace sinew
