#include "ui_panels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "chart_rows.hpp"
#include "layout.hpp"
#include "ui_charts.hpp"

namespace sinew::studio {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;
constexpr double kTorqueStep = 0.1;         // N·m, slider resolution (SPEC §5)
constexpr float kTorqueSliderRange = 30.f;  // N·m either way when no feasible range is known
constexpr float kHandLoadRange = 200.f;     // N per component
const ImVec4 kWarning(1.0f, 0.45f, 0.35f, 1.0f);

// The posing keys (interaction.cpp) name the default model's joints.
bool posing_keys_apply(const Model& m) {
  for (const char* joint : {"SC", "GH", "UH", "UR"})
    if (m.joint_index(joint) < 0) return false;
  return true;
}

const char* scapula_status(ScapulothoracicStatus s) {
  switch (s) {
    case ScapulothoracicStatus::disabled: return "no contact";
    case ScapulothoracicStatus::converged: return "on the thorax";
    case ScapulothoracicStatus::not_converged: return "not converged";
    case ScapulothoracicStatus::no_solution: return "no contact solution";
  }
  return "?";
}

// A widget drag is one live action: begun when the widget activates, ended when it lets go.
template <typename Apply>
void live(Editor& editor, const std::string& name, bool changed, Apply apply) {
  if (ImGui::IsItemActivated()) editor.begin_live(name);
  if (changed) apply();
  if (ImGui::IsItemDeactivatedAfterEdit() || ImGui::IsItemDeactivated()) editor.end_live();
}

// The toggle of the joint-load arrows and what they show: the GH force on the glenoid, its
// angle to the glenoid normal and whether it is inside DAS3's cone; the thorax's push at TS, AI.
void joint_loads_view(Editor& editor) {
  const Document& doc = editor.document();
  const auto& sol = doc.solve;
  bool show = doc.settings.show_joint_loads;
  if (ImGui::Checkbox("Joint loads", &show)) editor.set_show_joint_loads(show);
  ImGui::SameLine();
  if (!sol.reacted) {
    ImGui::TextDisabled("(no optimal solve)");
    return;
  }
  if (sol.glenoid.evaluated && !sol.glenoid.loaded) {
    ImGui::TextDisabled("GH 0 N: no force to judge");
  } else if (sol.glenoid.evaluated) {
    const ImVec4 colour = sol.glenoid.inside ? ImVec4(0.3f, 0.95f, 0.45f, 1) : kWarning;
    ImGui::TextColored(colour, "GH %.0f N %.1f deg %s", sol.glenoid.force.norm(), sol.glenoid.angle / kDeg,
                       sol.glenoid.inside ? "inside" : sol.glenoid.compressive ? "OUTSIDE" : "pulling");
  } else {
    ImGui::TextDisabled("no glenoid");
  }
  if (sol.has_contact)
    ImGui::Text("thorax on scapula: TS %.0f N, AI %.0f N", sol.contact.forces[0].norm(), sol.contact.forces[1].norm());
  if (sol.has_contact && sol.contact.conoid.insertion_body >= 0)
    ImGui::Text("conoid ligament: %.0f N", sol.contact.conoid.tension);
}

void view_section(Editor& editor, PanelState& st) {
  if (ImGui::Button("Undo") ) editor.undo();
  ImGui::SameLine();
  if (ImGui::Button("Redo")) editor.redo();
  ImGui::SameLine();
  if (ImGui::Button("Reset posture")) editor.reset_posture();
  ImGui::TextUnformatted("View:");
  const char* names[] = {"Front", "Side", "Top", "Back"};
  for (int i = 0; i < 4; ++i) {
    ImGui::SameLine();
    if (ImGui::SmallButton(names[i])) st.preset = i;
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("Reset")) st.reset_view = true;
  const Model& m = editor.document().model;
  ImGui::SetNextItemWidth(110);
  if (ImGui::BeginCombo("colour", line_colouring_name(st.colouring))) {
    for (int k = 0; k < kLineColouringCount; ++k)
      if (ImGui::Selectable(line_colouring_name(LineColouring(k)), int(st.colouring) == k)) st.colouring = LineColouring(k);
    ImGui::EndCombo();
  }
  if (st.colouring != LineColouring::activation && !m.coordinates.empty()) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90);
    st.colour_coordinate = std::clamp(st.colour_coordinate, 0, int(m.coordinates.size()) - 1);
    if (ImGui::BeginCombo("about", m.coordinates[st.colour_coordinate].name.c_str())) {
      for (int c = 0; c < int(m.coordinates.size()); ++c)
        if (m.coordinates[c].driver == CoordinateDriver::user && ImGui::Selectable(m.coordinates[c].name.c_str(), c == st.colour_coordinate))
          st.colour_coordinate = c;
      ImGui::EndCombo();
    }
  }
  joint_loads_view(editor);
}

void posture_section(Editor& editor) {
  const Document& doc = editor.document();
  const Model& m = doc.model;
  if (posing_keys_apply(m)) ImGui::TextDisabled("hold q/w/e/r + drag: SC/GH/UH/UR");
  for (int i = 0; i < int(m.coordinates.size()); ++i) {
    const Coordinate& c = m.coordinates[i];
    ImGui::PushID(i);
    // Angles in degrees, lengths in metres (an OpenSim model's translations), as on the command line.
    const bool angle = c.motion == CoordinateMotion::rotational;
    const double unit = 1.0 / display_scale(c);
    if (c.driver != CoordinateDriver::user) {
      ImGui::Text(angle ? "%-5s %7.1f %s  (%s)" : "%-5s %7.4f %s  (%s)", c.name.c_str(), doc.data.q[i] / unit,
                  display_unit(c), c.driver == CoordinateDriver::scapulothoracic ? "scapula solve" : to_string(c.driver));
      ImGui::PopID();
      continue;
    }
    const char* format = angle ? "%.1f" : "%.4f";
    float v = float(doc.posture[i] / unit);
    ImGui::SetNextItemWidth(150);
    bool changed = ImGui::SliderFloat("##s", &v, float(c.lower / unit), float(c.upper / unit), format);
    live(editor, "set " + c.name, changed, [&] { editor.set_coordinate(i, v * unit); });
    ImGui::SameLine();
    ImGui::SetNextItemWidth(62);
    float typed = float(doc.posture[i] / unit);
    if (ImGui::InputFloat("##n", &typed, 0, 0, format, ImGuiInputTextFlags_EnterReturnsTrue))
      editor.set_coordinate(i, typed * unit);  // clamped to the limits by the action
    ImGui::SameLine();
    ImGui::TextUnformatted(c.name.c_str());
    if (doc.data.limit_report[i] != LimitReport::within) {
      ImGui::SameLine();
      ImGui::TextColored(kWarning, "limit");
    }
    ImGui::PopID();
  }
}

void torque_slider(Editor& editor, int i) {
  const Document& doc = editor.document();
  const auto& c = doc.model.coordinates[i];
  const auto& sol = doc.solve;
  float lo = -kTorqueSliderRange, hi = kTorqueSliderRange;
  const bool range = sol.has_feasible_range && sol.range_known[i];
  if (range) {  // the slider spans a little more than what the muscles can do
    const float span = float(std::max(sol.feasible_high[i] - sol.feasible_low[i], 1.0));
    lo = float(sol.feasible_low[i]) - 0.1f * span;
    hi = float(sol.feasible_high[i]) + 0.1f * span;
  }
  lo = std::min(lo, float(doc.loads.torque[i]) - 1.f);  // the request itself always fits
  hi = std::max(hi, float(doc.loads.torque[i]) + 1.f);
  float v = float(doc.loads.torque[i]);
  ImGui::SetNextItemWidth(170);
  const bool changed = ImGui::SliderFloat(("##t" + c.name).c_str(), &v, lo, hi, "%.1f N·m");
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  if (range) {  // the feasible range as a band behind the value
    const auto x = [&](double t) { return a.x + float((t - lo) / (hi - lo)) * (b.x - a.x); };
    ImGui::GetWindowDrawList()->AddRectFilled({x(sol.feasible_low[i]), b.y - 4}, {x(sol.feasible_high[i]), b.y},
                                              IM_COL32(80, 220, 120, 200));
  }
  live(editor, "torque " + c.name, changed,
       [&] { editor.set_torque(i, std::round(v / kTorqueStep) * kTorqueStep); });
  ImGui::SameLine();
  const bool failing = std::find(sol.failing_axes.begin(), sol.failing_axes.end(), i) != sol.failing_axes.end();
  if (failing) ImGui::TextColored(kWarning, "%s !", c.name.c_str());
  else ImGui::TextUnformatted(c.name.c_str());
  if (range) {
    ImGui::SameLine();
    ImGui::TextDisabled("[%.1f, %.1f]", sol.feasible_low[i], sol.feasible_high[i]);
  }
}

void loads_section(Editor& editor) {
  const Document& doc = editor.document();
  const Model& m = doc.model;
  int mode = doc.loads.use_hand_load ? 1 : 0;
  if (ImGui::RadioButton("joint torques", &mode, 0) && doc.loads.use_hand_load)
    editor.set_hand_load(false, doc.loads.hand_force);
  ImGui::SameLine();
  if (ImGui::RadioButton("hand load", &mode, 1) && !doc.loads.use_hand_load)
    editor.set_hand_load(true, doc.loads.hand_force);
  ImGui::SameLine();
  if (ImGui::SmallButton("zero")) editor.clear_loads();
  if (doc.loads.use_hand_load) {
    float f[3] = {float(doc.loads.hand_force.x()), float(doc.loads.hand_force.y()), float(doc.loads.hand_force.z())};
    ImGui::SetNextItemWidth(240);
    const bool changed = ImGui::SliderFloat3("N (world)", f, -kHandLoadRange, kHandLoadRange, "%.0f");
    live(editor, "hand load", changed, [&] { editor.set_hand_load(true, Vec3(f[0], f[1], f[2])); });
  } else {
    for (int i = 0; i < int(m.coordinates.size()); ++i)
      if (doc.settings.constrained[i]) torque_slider(editor, i);
  }
  const auto& sol = doc.solve;
  if (sol.status == SolveStatus::infeasible) {
    ImGui::PushStyleColor(ImGuiCol_Text, kWarning);
    ImGui::TextWrapped("INFEASIBLE: the muscles cannot produce these torques at this posture.");
    for (int a : sol.failing_axes) {
      const double asked = sol.required_torque[a];
      if (sol.range_known[a])
        ImGui::Text("  %s asks %.1f N·m; reachable %.1f to %.1f", m.coordinates[a].name.c_str(), asked,
                    sol.feasible_low[a], sol.feasible_high[a]);
      else
        ImGui::Text("  %s asks %.1f N·m; out of reach", m.coordinates[a].name.c_str(), asked);
    }
    ImGui::PopStyleColor();
  } else {
    ImGui::TextDisabled("solve: %s%s", solve_status_name(sol.status), sol.girdle ? ", girdle in equilibrium" : "");
    // Without the cone rows the GH force may leave the glenoid: say so, for the red arrow.
    if (m.glenoid.enabled && !sol.stable && sol.status != SolveStatus::no_lines)
      ImGui::TextColored(kWarning, "glenohumeral stability off (Settings)");
  }
  if (!sol.note.empty()) ImGui::TextColored(kWarning, "%s", sol.note.c_str());
}

void settings_section(Editor& editor) {
  const Document& doc = editor.document();
  const Model& m = doc.model;
  ImGui::SetNextItemWidth(230);
  if (ImGui::BeginCombo("criterion", criterion_name(doc.settings.criterion))) {
    for (int k = 0; k < kCriterionCount; ++k)
      if (ImGui::Selectable(criterion_name(Criterion(k)), int(doc.settings.criterion) == k))
        editor.set_criterion(Criterion(k));
    ImGui::EndCombo();
  }
  // As `sinew pose`: the weights join a hand load, not requested torques.
  bool weights = doc.settings.segment_weights;
  ImGui::BeginDisabled(!doc.loads.use_hand_load);
  if (ImGui::Checkbox("segment weights (with the hand load)", &weights)) editor.set_segment_weights(weights);
  ImGui::EndDisabled();
  if (doc.model.glenoid.enabled) {
    bool stable = doc.settings.stability;
    if (ImGui::Checkbox("glenohumeral stability", &stable)) editor.set_stability(stable);
  }
  if (!m.muscles.empty()) {
    float s = float(m.muscles.front().max_stress / 1e3);
    ImGui::SetNextItemWidth(200);
    const bool changed = ImGui::SliderFloat("sigma_max kPa", &s, 100.f, 1500.f, "%.0f");
    live(editor, "max stress", changed, [&] { editor.set_max_stress(s * 1e3); });
  }
  bool frames = doc.settings.show_frames, thorax = doc.settings.show_thorax, obstacles = doc.settings.show_obstacles;
  if (ImGui::Checkbox("joint frames", &frames)) editor.set_show_frames(frames);
  ImGui::SameLine();
  if (ImGui::Checkbox("thorax", &thorax)) editor.set_show_thorax(thorax);
  ImGui::SameLine();
  if (ImGui::Checkbox("obstacles", &obstacles)) editor.set_show_obstacles(obstacles);
  if (ImGui::TreeNode("constrained axes")) {
    for (int i = 0; i < int(m.coordinates.size()); ++i) {
      if (m.coordinates[i].driver != CoordinateDriver::user) continue;
      bool on = doc.settings.constrained[i];
      if (ImGui::Checkbox(m.coordinates[i].name.c_str(), &on)) editor.set_constrained(i, on);
      if (i % 4 != 3) ImGui::SameLine();
    }
    ImGui::NewLine();
    ImGui::TreePop();
  }
  if (!m.muscles.empty() && ImGui::TreeNode("PCSA per muscle (cm2)")) {
    for (int i = 0; i < int(m.muscles.size()); ++i) {
      float p = float(m.muscles[i].pcsa * 1e4);
      ImGui::SetNextItemWidth(120);
      const bool changed = ImGui::DragFloat(m.muscles[i].name.c_str(), &p, 0.05f, 0.f, 100.f, "%.2f");
      live(editor, "PCSA " + m.muscles[i].name, changed, [&] { editor.set_pcsa(i, p * 1e-4); });
    }
    ImGui::TreePop();
  }
  if (!m.lines.empty() && ImGui::TreeNode("show lines")) {
    for (int i = 0; i < int(m.lines.size()); ++i) {
      bool on = doc.settings.line_visible[i];
      if (ImGui::Checkbox(m.lines[i].name.c_str(), &on)) editor.set_line_visible(i, on);
    }
    ImGui::TreePop();
  }
  if (!m.obstacles.empty() && ImGui::TreeNode("show obstacles")) {
    for (int i = 0; i < int(m.obstacles.size()); ++i) {
      bool on = doc.settings.obstacle_visible[i];
      if (ImGui::Checkbox(m.obstacles[i].name.c_str(), &on)) editor.set_obstacle_visible(i, on);
    }
    ImGui::TreePop();
  }
}

// Opening a motion (.mot, .sto, .csv) and a `sinew run` result for it; a file dropped on the
// window does the same.
void motion_section(PanelState& st) {
  ImGui::SetNextItemWidth(210);
  const bool entered = ImGui::InputTextWithHint("##motion", "motion .mot/.sto/.csv", st.motion_path, sizeof st.motion_path,
                                                ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button("Open##motion") || entered) st.open_motion = true;
  if (st.motion_loaded) {
    ImGui::SameLine();
    if (ImGui::SmallButton("Close")) st.close_motion = true;
    ImGui::SetNextItemWidth(210);
    const bool r = ImGui::InputTextWithHint("##result", "sinew run result .sto/.csv", st.result_path, sizeof st.result_path,
                                            ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if (ImGui::Button("Open##result") || r) st.open_result = true;
    ImGui::SetNextItemWidth(210);
    ImGui::InputTextWithHint("##runloads", "Run's loads: torques or hand-load table", st.run_loads_path,
                             sizeof st.run_loads_path);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Run takes its loads from this table, as sinew run --torques (columns per axis) or\n"
                        "--hand-load (columns force.x, force.y, force.z) would; empty: the loads as set here");
  }
  if (!st.motion_message.empty()) {
    if (st.motion_error) ImGui::PushStyleColor(ImGuiCol_Text, kWarning);
    ImGui::TextWrapped("%s", st.motion_message.c_str());
    if (st.motion_error) ImGui::PopStyleColor();
  } else if (!st.motion_loaded) {
    ImGui::TextDisabled("or drop a file on the window");
  }
}

}  // namespace

void draw_controls(Editor& editor, PanelState& st, int window_height) {
  ImGui::SetNextWindowPos({0, 0});
  ImGui::SetNextWindowSize({float(kControlsWidth), float(window_height)});
  ImGui::Begin("sinew studio", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  const Document& doc = editor.document();
  // The engine runs on a change only (document.hpp): its time per evaluation, not per frame.
  ImGui::Text("engine %.1f us/evaluation   %.0f fps", st.engine_seconds_shown * 1e6, st.fps_shown);
  if (doc.ranges_worker && doc.ranges_seconds > 0)
    ImGui::TextDisabled("feasible ranges %.0f us, on a worker", doc.ranges_seconds * 1e6);
  if (doc.model.scapulothoracic.enabled) ImGui::Text("scapula: %s", scapula_status(doc.data.scapulothoracic.status));
  view_section(editor, st);
  // Closed at first, so that the posture and loads keep their place; opened by a message.
  if (st.show_motion_section) ImGui::SetNextItemOpen(true), st.show_motion_section = false;
  if (ImGui::CollapsingHeader("Motion")) motion_section(st);
  if (ImGui::CollapsingHeader("Posture", ImGuiTreeNodeFlags_DefaultOpen)) posture_section(editor);
  // The feasible ranges are shown by the torque sliders only (and, infeasible, by the message,
  // for which the engine computes them anyway): the next evaluations compute them while shown.
  st.ranges_shown = false;
  if (ImGui::CollapsingHeader("Loads", ImGuiTreeNodeFlags_DefaultOpen)) {
    loads_section(editor);
    st.ranges_shown = !doc.loads.use_hand_load;
  }
  if (ImGui::CollapsingHeader("Settings")) settings_section(editor);
  ImGui::End();
}

void draw_charts(const Editor& editor, PanelState& st, int window_width, int window_height) {
  const Document& doc = editor.document();
  const Model& m = doc.model;
  ImGui::SetNextWindowPos({float(window_width - kChartsWidth), 0});
  ImGui::SetNextWindowSize({float(kChartsWidth), float(window_height)});
  ImGui::Begin("charts", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  if (ImGui::BeginTabBar("charts")) {
    const char* names[] = {"Moment arms", "Max torque", "Activations"};
    for (int k = 0; k < 3; ++k) {
      const ImGuiTabItemFlags flags = st.select_chart && int(st.chart) == k ? ImGuiTabItemFlags_SetSelected : 0;
      if (ImGui::BeginTabItem(names[k], nullptr, flags)) {
        if (!st.select_chart) st.chart = ChartKind(k);
        if (k < 2) {  // per joint
          // The joints a person poses, wrapped to the window's width; those no line crosses
          // (a ground-to-thorax joint) are left out, as their charts would be empty.
          bool first = true;
          const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
          for (int j = 0; j < int(m.joints.size()); ++j) {
            const Joint& jt = m.joints[j];
            if (jt.coordinate_count == 0 || m.coordinates[jt.first_coordinate].driver != CoordinateDriver::user) continue;
            if (doc.data.moment_arms.size() > 0 && !joint_crossed(m, doc.data, j) && st.chart_joint != j) continue;
            const ImGuiStyle& style = ImGui::GetStyle();
            const float width = ImGui::GetFrameHeight() + style.ItemInnerSpacing.x + ImGui::CalcTextSize(jt.name.c_str()).x;
            if (!first) {
              ImGui::SameLine();
              if (ImGui::GetCursorScreenPos().x + width > right) ImGui::NewLine();
            }
            first = false;
            if (ImGui::RadioButton(jt.name.c_str(), st.chart_joint == j)) st.chart_joint = j;
          }
          ImGui::TextDisabled(k == 0 ? "moment arm, cm (x red, y green, z blue)" : "max torque, N·m (x red, y green, z blue)");
        } else {
          ImGui::TextDisabled("activation per line, 0..1");
        }
        ImGui::BeginChild("chart");
        if (const int clicked = draw_chart(doc, ChartKind(k), st.chart_joint, st.selected_line, st.shown); clicked >= 0)
          st.selected_line = clicked == st.selected_line ? -1 : clicked;
        ImGui::EndChild();
        ImGui::EndTabItem();
      }
    }
    ImGui::EndTabBar();
  }
  st.select_chart = false;
  ImGui::End();
}

void draw_view_legend(const Document& doc, const Scene& scene, const PanelState& st, const Viewport& view) {
  constexpr float kWidth = 170, kHeight = 8, kMargin = 14;  // px
  if (std::none_of(doc.settings.line_visible.begin(), doc.settings.line_visible.end(), [](bool v) { return v; })) return;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const float x = float(view.x) + kMargin, y = float(view.y + view.height) - kMargin - kHeight - ImGui::GetFontSize() - 3;
  const float title_y = y - ImGui::GetFontSize() - 3;
  const ImU32 text = IM_COL32(225, 225, 225, 255);
  if (!scene.values_known) {
    dl->AddText({x, title_y + ImGui::GetFontSize()}, IM_COL32(255, 140, 115, 255),
                st.colouring == LineColouring::activation ? "grey tubes: no activations (no solution)" : "grey tubes: no values");
    return;
  }
  if (st.colouring == LineColouring::activation) {
    dl->AddText({x, title_y}, text, "tube colour: activation");
    draw_activation_legend(dl, {x, y}, kWidth, kHeight);
    return;
  }
  // Signed values: -scale blue, 0 grey, +scale red.
  const bool arm = st.colouring == LineColouring::moment_arm;
  const double factor = arm ? 100.0 : 1.0;
  const char* unit = arm ? "cm" : "N·m";
  char title[96];
  std::snprintf(title, sizeof title, "tube colour: %s about %s", line_colouring_name(st.colouring),
                doc.model.coordinates[std::clamp(st.colour_coordinate, 0, int(doc.model.coordinates.size()) - 1)].name.c_str());
  dl->AddText({x, title_y}, text, title);
  constexpr int kSteps = 32;
  const auto u32 = [](const Eigen::Vector4f& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.x(), c.y(), c.z(), 1)); };
  for (int k = 0; k < kSteps; ++k) {
    const float a = x + kWidth * k / kSteps, b = x + kWidth * (k + 1) / kSteps;
    const Eigen::Vector4f ca = signed_colour(2.0 * k / kSteps - 1), cb = signed_colour(2.0 * (k + 1) / kSteps - 1);
    dl->AddRectFilledMultiColor({a, y}, {b, y + kHeight}, u32(ca), u32(cb), u32(cb), u32(ca));
  }
  for (int k = -1; k <= 1; ++k) {
    char t[32];
    if (k == 0) std::snprintf(t, sizeof t, "0 %s", unit);
    else std::snprintf(t, sizeof t, "%.3g", k * scene.value_scale * factor);
    const float w = ImGui::CalcTextSize(t).x, tx = x + kWidth * (k + 1) / 2;
    dl->AddText({std::clamp(tx - w / 2, x - 2, x + kWidth - w + 2), y + kHeight + 3}, text, t);
  }
}

void draw_hover(const Document& doc, const Scene& scene, const PanelState& st) {
  const int i = st.hovered_line;
  if (i < 0 || i >= int(doc.model.lines.size())) return;
  ImGui::BeginTooltip();
  ImGui::TextUnformatted(doc.model.lines[i].name.c_str());
  if (scene.values_known && i < scene.line_values.size()) {
    if (st.colouring == LineColouring::activation) ImGui::Text("activation %.3f", scene.line_values[i]);
    else if (st.colouring == LineColouring::moment_arm) ImGui::Text("moment arm %.2f cm", scene.line_values[i] * 100);
    else ImGui::Text("max torque %.2f N·m", scene.line_values[i]);
  }
  ImGui::TextDisabled("click: select");
  ImGui::EndTooltip();
}

void draw_selection(const Document& doc, PanelState& st, const Viewport& view) {
  const Model& m = doc.model;
  const int i = st.selected_line;
  if (i < 0 || i >= int(m.lines.size())) return;
  ImGui::SetNextWindowPos({float(view.x) + 10, float(view.y) + 10});
  ImGui::SetNextWindowBgAlpha(0.85f);
  bool open = true;
  ImGui::Begin("selected line", &open, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_AlwaysAutoResize |
                                           ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
  const ActionLine& line = m.lines[i];
  ImGui::TextColored(ImVec4(kSelectedLineColour.x(), kSelectedLineColour.y(), kSelectedLineColour.z(), 1), "%s", line.name.c_str());
  const double fmax = m.max_force(i);
  if (line.muscle >= 0) ImGui::Text("muscle %s, PCSA %.2f cm2 x %.2f", m.muscles[line.muscle].name.c_str(), m.muscles[line.muscle].pcsa * 1e4, line.pcsa_fraction);
  if (i < int(doc.data.lines.size())) ImGui::Text("length %.1f cm", doc.data.lines[i].length * 100);
  // What the view colours the line by: the run's result at this frame when the timeline
  // shows it (ShownActivations), else the studio's own solve.
  if (st.shown.from_result) {
    if (st.shown.values)
      ImGui::Text("activation %.3f, force %.0f N of %.0f N (the run's result)", st.shown.values[i], st.shown.values[i] * fmax, fmax);
    else
      ImGui::Text("force: the run has no solution at this frame (F_max %.0f N)", fmax);
  } else {
    const bool solved = doc.solve.status == SolveStatus::optimal && i < doc.solve.activation.size();
    if (solved) ImGui::Text("activation %.3f, force %.0f N of %.0f N", doc.solve.activation[i], doc.solve.activation[i] * fmax, fmax);
    else ImGui::Text("force: no solution (F_max %.0f N)", fmax);
  }
  if (ImGui::BeginTable("arms", 3, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("axis");
    ImGui::TableSetupColumn("moment arm, cm");
    ImGui::TableSetupColumn("max torque, N·m");
    ImGui::TableHeadersRow();
    for (int c = 0; c < int(m.coordinates.size()); ++c) {
      if (m.coordinates[c].driver != CoordinateDriver::user || c >= doc.data.moment_arms.rows()) continue;
      const double arm = doc.data.moment_arms(c, i);
      if (std::abs(arm) < 1e-6) continue;  // a joint the line does not cross
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(m.coordinates[c].name.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%+7.2f", arm * 100);
      ImGui::TableNextColumn();
      ImGui::Text("%+8.2f", doc.data.max_torques(c, i));
    }
    ImGui::EndTable();
  }
  ImGui::End();
  if (!open) st.selected_line = -1;
}

void draw_orientation(const Camera& camera, const Viewport& view, double facing) {
  constexpr float kLength = 30, kMargin = 80;  // px
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const ImVec2 c(float(view.x + view.width) - kMargin, float(view.y + view.height) - kMargin);
  const Eigen::Matrix4d v = camera.view();
  // The model's anatomical directions seen from the camera: sinew's frame (x lateral, y up, z
  // posterior) turned by the model's facing yaw.
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(facing, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const struct { Eigen::Vector3d axis; const char* label; ImU32 colour; } axes[] = {
      {turn * Eigen::Vector3d::UnitX(), "lateral", IM_COL32(235, 70, 70, 255)},
      {Eigen::Vector3d::UnitY(), "up", IM_COL32(70, 205, 90, 255)},
      {turn * -Eigen::Vector3d::UnitZ(), "anterior", IM_COL32(80, 130, 255, 255)}};
  for (const auto& a : axes) {
    const Eigen::Vector3d s = v.block<3, 3>(0, 0) * a.axis;
    const ImVec2 tip(c.x + float(s.x()) * kLength, c.y - float(s.y()) * kLength);
    dl->AddLine(c, tip, a.colour, 2.0f);
    // The label beyond the tip, on the side the axis points to, so that labels do not overlap.
    const float w = ImGui::CalcTextSize(a.label).x, h = ImGui::GetFontSize();
    const float lx = s.x() >= 0 ? tip.x + 3 : tip.x - w - 3;
    const float ly = tip.y - h / 2 - float(s.y()) * h * 0.6f;
    dl->AddText({lx, ly}, a.colour, a.label);
  }
}

}  // namespace sinew::studio
