#include "sinew/wrapping/wrap_lines.hpp"

#include <algorithm>
#include <new>
#include <type_traits>

namespace sinew {

const char* to_string(LineStatus status) {
  switch (status) {
    case LineStatus::ok: return "ok";
    case LineStatus::degenerate: return "degenerate";
    case LineStatus::side_rules_relaxed: return "side_rules_relaxed";
    case LineStatus::beyond_ends: return "beyond_ends";
    case LineStatus::endpoint_inside: return "endpoint_inside";
    case LineStatus::not_converged: return "not_converged";
  }
  return "unknown";
}

std::vector<LineState> make_line_states(const Model& model) {
  std::vector<LineState> states(model.lines.size());
  for (std::size_t l = 0; l < model.lines.size(); ++l) {
    int n_obstacles = 0, n_vias = 0;
    for (const PathElement& e : model.lines[l].path) (e.kind == PathElement::Kind::obstacle ? n_obstacles : n_vias)++;
    states[l].obstacles.resize(n_obstacles);
    states[l].jacobians.resize(n_obstacles);
    states[l].jacobian_span.assign(n_obstacles, 0);
    states[l].contacts.reserve(2 + n_vias + 2 * n_obstacles);
  }
  return states;
}

void place_obstacles(const Model& model, Data& data) {
  for (std::size_t i = 0; i < model.obstacles.size(); ++i) {
    const Obstacle& ob = model.obstacles[i];
    data.world_T_obstacle[i] = data.world_T_body[ob.body] * ob.body_T_obstacle;
  }
}

namespace {

LineStatus severity(WrapStatus s) {
  switch (s) {
    case WrapStatus::degenerate: return LineStatus::degenerate;
    case WrapStatus::beyond_ends: return LineStatus::beyond_ends;
    case WrapStatus::endpoint_inside: return LineStatus::endpoint_inside;
    case WrapStatus::not_converged: return LineStatus::not_converged;
    default: return LineStatus::ok;
  }
}

Vec3 unit_towards(const Vec3& from, const Vec3& to) {
  const Vec3 d = to - from;
  const double n = d.norm();
  return n > 0.0 ? Vec3(d / n) : Vec3::Zero();  // coincident points pull nowhere
}

// Where a path point is at this posture, and for a moving point its own rate of motion.
LineContact path_contact(ContactKind kind, const Model& model, const Data& data, const PathPoint& p) {
  const Transform& world_T_body = data.world_T_body[p.body];
  if (p.moving_coordinate < 0) return {kind, world_T_body * p.position, Vec3::Zero(), p.body, -1};
  Vec3 local = p.position, rate = Vec3::Zero();
  for (int k = 0; k < 3; ++k)
    if (p.moving_function[k] >= 0) local[k] = evaluate(model.functions[p.moving_function[k]], data.q[p.moving_coordinate], &rate[k]);
  LineContact c{kind, world_T_body * (p.body_T_frame * local), Vec3::Zero(), p.body, -1};
  c.moving_coordinate = p.moving_coordinate;
  c.moving_velocity = world_T_body.rotation * (p.body_T_frame.rotation * rate);
  return c;
}

// Solves the obstacles in [first, last) between two fixed points and appends their contacts.
void solve_stretch(const Model& model, LineState& st, int first, int last, const Vec3& a, const Vec3& b) {
  if (first == last) return;
  // PlacedObstacle and WrapResult live side by side in ObstacleWrap; gather views without heap.
  // Copy-constructed into raw storage: default-constructing kMaxSubpathObstacles of each
  // (their members zeroed, ~4 kB) cost more than the copies, once per stretch.
  alignas(PlacedObstacle) unsigned char placed_bytes[sizeof(PlacedObstacle) * kMaxSubpathObstacles];
  alignas(WrapResult) unsigned char result_bytes[sizeof(WrapResult) * kMaxSubpathObstacles];
  PlacedObstacle* placed = reinterpret_cast<PlacedObstacle*>(placed_bytes);
  WrapResult* results = reinterpret_cast<WrapResult*>(result_bytes);
  const int n = last - first;
  for (int k = 0; k < n; ++k) {
    new (placed + k) PlacedObstacle(st.obstacles[first + k].placed);
    new (results + k) WrapResult(st.obstacles[first + k].result);
  }
  static_assert(std::is_trivially_destructible_v<PlacedObstacle> && std::is_trivially_destructible_v<WrapResult>);
  if (n >= 2 && st.jacobian_span[first] != n) {  // a different stretch from last time: start afresh
    st.jacobians[first] = SubpathJacobian{};
    st.jacobian_span[first] = n;
  }
  const SubpathSolve solve = n >= 2 ? solve_subpath(a, b, std::span(placed, n), std::span(results, n), st.jacobians[first])
                                    : solve_subpath(a, b, std::span(placed, n), std::span(results, n));
  st.sweeps = std::max(st.sweeps, solve.sweeps);
  if (solve.status == PathStatus::not_converged) st.status = LineStatus::not_converged;
  if (solve.status == PathStatus::side_rules_relaxed) st.status = std::max(st.status, LineStatus::side_rules_relaxed);
  for (int k = 0; k < n; ++k) {
    ObstacleWrap& ow = st.obstacles[first + k];
    ow.result = results[k];
    st.status = std::max(st.status, severity(ow.result.status));
    if (!ow.result.wrapped()) continue;
    const int body = model.obstacles[ow.obstacle].body;
    st.contacts.push_back({ContactKind::entry, ow.placed.world_T_obstacle * ow.result.entry, Vec3::Zero(), body, ow.obstacle});
    st.contacts.push_back({ContactKind::exit, ow.placed.world_T_obstacle * ow.result.exit, Vec3::Zero(), body, ow.obstacle});
    st.length += ow.result.surface_length;
  }
}

}  // namespace

Vec3 path_point_world(const Model& model, const Data& data, const PathPoint& p) {
  return path_contact(ContactKind::via, model, data, p).point;
}

bool on_path(const PathPoint& p, const Data& data) {
  if (p.active_coordinate < 0) return true;
  const double q = data.q[p.active_coordinate];
  return q >= p.active_lower && q <= p.active_upper;
}

void wrap_lines(const Model& model, Data& data) {
  for (std::size_t l = 0; l < model.lines.size(); ++l) {
    const ActionLine& line = model.lines[l];
    LineState& st = data.lines[l];
    st.status = LineStatus::ok;
    st.sweeps = 0;
    st.length = 0.0;
    st.contacts.clear();  // keeps the reserved capacity
    st.contacts.push_back(path_contact(ContactKind::origin, model, data, line.origin));
    int slot = 0, first = 0;
    Vec3 from = st.contacts.front().point;
    for (const PathElement& e : line.path) {
      if (e.kind == PathElement::Kind::obstacle) {
        ObstacleWrap& ow = st.obstacles[slot++];
        const Obstacle& ob = model.obstacles[e.obstacle];
        ow.obstacle = e.obstacle;
        ow.placed = {ob.shape, ob.radius, ob.length, ob.side, data.world_T_obstacle[e.obstacle], ob.radii, ob.ring_radius};
        continue;
      }
      if (!on_path(e.via, data)) continue;  // a conditional point off the path does not split it
      const LineContact via = path_contact(ContactKind::via, model, data, e.via);  // splits the path
      solve_stretch(model, st, first, slot, from, via.point);
      st.contacts.push_back(via);
      from = via.point;
      first = slot;
    }
    const LineContact insertion = path_contact(ContactKind::insertion, model, data, line.insertion);
    solve_stretch(model, st, first, slot, from, insertion.point);
    st.contacts.push_back(insertion);

    // Free segments join consecutive contacts except entry→exit of one obstacle (its surface
    // length is already counted). A unit tension pulls each contact along its free segments.
    const int nc = static_cast<int>(st.contacts.size());
    for (int c = 0; c < nc; ++c) {
      LineContact& k = st.contacts[c];
      const bool free_before = c > 0 && k.kind != ContactKind::exit;
      const bool free_after = c + 1 < nc && k.kind != ContactKind::entry;
      k.force = Vec3::Zero();
      if (free_before) k.force += unit_towards(k.point, st.contacts[c - 1].point);
      if (free_after) {
        k.force += unit_towards(k.point, st.contacts[c + 1].point);
        st.length += (st.contacts[c + 1].point - k.point).norm();
      }
    }
  }
}

void sample_line(const Model& model, const Data& data, int line, int points_per_obstacle, std::vector<Vec3>& out) {
  (void)model;
  const LineState& st = data.lines[line];
  out.clear();
  for (const LineContact& c : st.contacts) {
    if (c.kind == ContactKind::exit) continue;  // the last sampled surface point
    if (c.kind != ContactKind::entry) {
      out.push_back(c.point);
      continue;
    }
    for (const ObstacleWrap& ow : st.obstacles) {
      if (ow.obstacle != c.obstacle || !ow.result.wrapped()) continue;
      if ((ow.placed.world_T_obstacle * ow.result.entry - c.point).squaredNorm() > 0.0) continue;
      const std::size_t begin = out.size();
      sample_wrap(ow.placed, ow.result, points_per_obstacle, out);
      for (std::size_t p = begin; p < out.size(); ++p) out[p] = ow.placed.world_T_obstacle * out[p];
      break;
    }
  }
}

}  // namespace sinew
