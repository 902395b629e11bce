#include "editor.hpp"

#include "ranges_worker.hpp"

#include <algorithm>

namespace sinew::studio {

namespace {
// Undo history kept; older steps are dropped.
constexpr std::size_t kMaxUndoSteps = 200;
}  // namespace

Editor::Editor(Document doc) : doc_(std::move(doc)) {}

Editor::Snapshot Editor::snapshot(const std::string& name) const {
  Snapshot s{name, doc_.posture, doc_.loads, doc_.settings, {}, {}};
  for (const auto& m : doc_.model.muscles) {
    s.pcsa.push_back(m.pcsa);
    s.max_stress.push_back(m.max_stress);
  }
  return s;
}

void Editor::restore(const Snapshot& s) {
  doc_.posture = s.posture;
  doc_.loads = s.loads;
  doc_.settings = s.settings;
  for (std::size_t i = 0; i < doc_.model.muscles.size(); ++i) {
    doc_.model.muscles[i].pcsa = s.pcsa[i];
    doc_.model.muscles[i].max_stress = s.max_stress[i];
  }
  ++doc_.muscle_version;
  changed();
}

void Editor::step(const std::string& name) {
  last_action_ = name;
  if (live_) return;  // the live action's snapshot was taken when it began
  undo_.push_back(snapshot(name));
  if (undo_.size() > kMaxUndoSteps) undo_.erase(undo_.begin());
  redo_.clear();
}

void Editor::begin_live(const std::string& name) {
  if (live_) return;
  step(name);
  live_ = true;
}

void Editor::end_live() { live_ = false; }

bool Editor::undo() {
  if (undo_.empty()) return false;
  end_live();
  redo_.push_back(snapshot(undo_.back().name));
  restore(undo_.back());
  last_action_ = "undo " + undo_.back().name;
  undo_.pop_back();
  return true;
}

bool Editor::redo() {
  if (redo_.empty()) return false;
  undo_.push_back(snapshot(redo_.back().name));
  restore(redo_.back());
  last_action_ = "redo " + redo_.back().name;
  redo_.pop_back();
  return true;
}

void Editor::set_coordinate(int i, double value) {
  const auto& c = doc_.model.coordinates.at(i);
  if (c.driver != CoordinateDriver::user) return;  // AC follows the scapulothoracic solve
  const double v = std::clamp(value, c.lower, c.upper);
  if (v == doc_.posture[i]) return;
  step("set " + c.name);
  doc_.posture[i] = v;
  changed();
}

void Editor::add_to_coordinate(int i, double delta) { set_coordinate(i, doc_.posture[i] + delta); }

void Editor::reset_posture() {
  step("reset posture");
  for (std::size_t i = 0; i < doc_.model.coordinates.size(); ++i)
    doc_.posture[i] = doc_.model.coordinates[i].default_value;
  changed();
}

void Editor::set_torque(int i, double value) {
  if (doc_.loads.torque[i] == value) return;
  step("torque " + doc_.model.coordinates.at(i).name);
  doc_.loads.torque[i] = value;
  changed();
}

void Editor::set_hand_load(bool use, const Vec3& force) {
  step("hand load");
  doc_.loads.use_hand_load = use;
  doc_.loads.hand_force = force;
  changed();
}

void Editor::clear_loads() {
  step("clear loads");
  doc_.loads.torque.setZero();
  doc_.loads.use_hand_load = false;
  doc_.loads.hand_force.setZero();
  changed();
}

void Editor::set_criterion(Criterion c) {
  step("criterion");
  doc_.settings.criterion = c;
  changed();
}

void Editor::set_stability(bool on) {
  step(on ? "stability on" : "stability off");
  doc_.settings.stability = on;
  changed();
}

void Editor::set_constrained(int i, bool on) {
  step("constrain " + doc_.model.coordinates.at(i).name);
  doc_.settings.constrained.at(i) = on;
  changed();
}

void Editor::set_pcsa(int m, double pcsa) {
  step("PCSA " + doc_.model.muscles.at(m).name);
  doc_.model.muscles[m].pcsa = std::max(pcsa, 0.0);
  ++doc_.muscle_version;
  changed();
}

void Editor::set_max_stress(double s) {
  step("max stress");
  for (auto& m : doc_.model.muscles) m.max_stress = std::max(s, 0.0);
  doc_.model.default_max_stress = std::max(s, 0.0);
  ++doc_.muscle_version;
  changed();
}

void Editor::set_line_visible(int i, bool v) {
  step("show line");
  doc_.settings.line_visible.at(i) = v;
  shown();
}

void Editor::set_obstacle_visible(int i, bool v) {
  step("show obstacle");
  doc_.settings.obstacle_visible.at(i) = v;
  shown();
}

void Editor::set_show_frames(bool v) {
  step("show frames");
  doc_.settings.show_frames = v;
  shown();
}

void Editor::set_show_thorax(bool v) {
  step("show thorax");
  doc_.settings.show_thorax = v;
  shown();
}

void Editor::set_show_obstacles(bool v) {
  step("show obstacles");
  doc_.settings.show_obstacles = v;
  shown();
}

void Editor::set_show_joint_loads(bool v) {
  step("show joint loads");
  doc_.settings.show_joint_loads = v;
  shown();
}

void Editor::set_segment_weights(bool v) {
  step("segment weights");
  doc_.settings.segment_weights = v;
  changed();
}

void Editor::set_motion_frame(const Motion& motion, int f) {
  const double* q = motion.frame(f);
  bool moved = false;
  for (std::size_t k = 0; k < motion.coordinates.size(); ++k) {
    double& p = doc_.posture[motion.coordinates[k]];
    moved = moved || p != q[k];
    p = q[k];
  }
  if (moved) changed();
}

void Editor::ranges_on_worker(bool on) {
  if (on == static_cast<bool>(doc_.ranges_worker)) return;
  if (on) doc_.ranges_worker = std::make_shared<RangesWorker>();
  else {
    doc_.ranges_worker.reset();
    doc_.solve.ranges_requested = false;  // still pending: evaluate() computes them
  }
}

bool Editor::wait_for_ranges() {
  if (!doc_.ranges_worker) return false;
  doc_.ranges_worker->wait();
  return collect_ranges();
}

void Editor::replace(const Document& other) {
  step("load scenario");
  doc_.posture = other.posture;
  doc_.loads = other.loads;
  doc_.settings = other.settings;
  for (std::size_t i = 0; i < doc_.model.muscles.size(); ++i) {
    doc_.model.muscles[i].pcsa = other.model.muscles[i].pcsa;
    doc_.model.muscles[i].max_stress = other.model.muscles[i].max_stress;
  }
  ++doc_.muscle_version;
  changed();
}

}  // namespace sinew::studio
