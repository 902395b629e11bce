#pragma once
// Named actions on the document, with undo. An action is either one step (a click, a typed
// value) or live: begin_live() opens it, any number of changes follow (a drag, a slider held
// down), end_live() closes it and the whole drag becomes one undoable step (as OpenSim
// Creator's set-coordinate actions).
#include <string>
#include <vector>

#include "document.hpp"
#include "sinew/batch/motion.hpp"

namespace sinew::studio {

class Editor {
 public:
  explicit Editor(Document doc);

  const Document& document() const { return doc_; }
  // Evaluates the document if it changed (see evaluate_document).
  bool evaluate() { return evaluate_document(doc_); }
  // Marks the document changed without changing it (re-evaluate, rebuild the scene).
  void touch() { changed(); }
  // Whether anything shows the feasible ranges (Document::ranges_wanted); not a change.
  void want_ranges(bool wanted) { doc_.ranges_wanted = wanted; }
  // The feasible ranges on a worker thread (the interactive app) or within evaluate().
  void ranges_on_worker(bool on);
  // The worker's ranges of the last evaluation, if they are done (collect_ranges).
  bool collect_ranges() { return sinew::studio::collect_ranges(doc_); }
  // Waits for the worker, then collects: what a script or a test checks is then final.
  bool wait_for_ranges();

  // Actions. Angles in rad, torques in N·m, forces in N, PCSA in m², stress in Pa.
  void set_coordinate(int coordinate, double value);   // clamped to the coordinate's limits
  void add_to_coordinate(int coordinate, double delta);
  void reset_posture();
  void set_torque(int coordinate, double value);
  void set_hand_load(bool use, const Vec3& force);
  void clear_loads();
  void set_criterion(Criterion c);
  void set_stability(bool on);
  void set_constrained(int coordinate, bool constrained);
  void set_pcsa(int muscle, double pcsa);
  void set_max_stress(double max_stress);              // every muscle
  void set_line_visible(int line, bool visible);
  void set_obstacle_visible(int obstacle, bool visible);
  void set_show_frames(bool show);
  void set_show_thorax(bool show);
  void set_show_obstacles(bool show);
  void set_show_joint_loads(bool show);
  void set_segment_weights(bool on);
  // Poses the model at a motion's frame (its coordinates as the file gives them; the
  // evaluation clamps to the limits and says so). Not an undo step: playing is not editing.
  void set_motion_frame(const Motion& motion, int frame);
  // Replaces posture, loads, settings and muscle parameters at once (loading a scenario).
  void replace(const Document& other);

  // Live actions: changes between begin_live and end_live form one undo step named `name`.
  void begin_live(const std::string& name);
  void end_live();
  bool live() const { return live_; }

  bool undo();
  bool redo();
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  const std::string& last_action() const { return last_action_; }

 private:
  struct Snapshot {
    std::string name;
    Eigen::VectorXd posture;
    Loads loads;
    Settings settings;
    std::vector<double> pcsa, max_stress;
  };
  Snapshot snapshot(const std::string& name) const;
  void restore(const Snapshot& s);
  void step(const std::string& name);  // records the state before a one-step action
  void changed() { ++doc_.version; }
  void shown() { ++doc_.view_version; }  // the same picture of another selection

  Document doc_;
  std::vector<Snapshot> undo_, redo_;
  bool live_ = false;
  std::string last_action_;
};

}  // namespace sinew::studio
