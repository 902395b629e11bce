#include "app.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <initializer_list>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include "background_run.hpp"
#include "chart_rows.hpp"
#include "layout.hpp"
#include "playback.hpp"
#include "renderer.hpp"
#include "scenario.hpp"
#include "scene.hpp"
#include "script.hpp"
#include "sinew/error.hpp"
#include "sinew/io/read_table.hpp"
#include "sinew/math/angles.hpp"
#include "sinew/model/load_model.hpp"
#include "ui_panels.hpp"
#include "ui_timeline.hpp"

namespace sinew::studio {

namespace {

// Frames drawn before a screenshot, so ImGui has laid its windows out.
constexpr int kSettleFrames = 3;
// Weight of the newest frame in the smoothed timings shown on screen, and how often (s) the
// numbers shown are updated.
constexpr double kSmoothing = 0.1;
constexpr double kTimingsShownEvery = 0.5;
// A press and release closer than this (px) is a click, not a drag.
constexpr double kClickSlop = 4;
// Tubes thinner than this many pixels on screen are picked as if this thick.
constexpr double kPickTolerancePixels = 4;


struct App {
  explicit App(Document doc) : editor(std::move(doc)) {}
  Editor editor;
  Camera camera, home;
  double facing = 0.0;  // the model's facing_yaw (scene.hpp), set on the first frame
  Interaction interaction;
  PanelState panels;
  Scene scene;
  BoneMeshSet bones;
  SceneOptions scene_options;
  std::uint64_t scene_version = ~std::uint64_t{0}, scene_view_version = 0;

  std::unique_ptr<Renderer> renderer;
  double press_x = 0, press_y = 0;  // where the left button went down, for a plain click
  bool plain_press = false;
  // No hover until the pointer moves: by a person's hand, or by a script's "mouse move" when
  // headless (where the window system's own pointer, parked mid-screen, does not count).
  bool pointer_moved = false;
  bool headless = false;
  bool show_panels = true;
  int width = 0, height = 0;

  // Motion playback: the frame last posed, the document version it gave (a later version
  // means the user changed something, so what was solved per frame no longer holds), and the
  // background run with the motion it was started on.
  Playback playback;
  TimelineState timeline;
  BackgroundRun run;
  int posed_frame = -1;
  std::uint64_t posed_version = 0;
  bool posed_valid = false;  // posed_version is that of a posed frame
  int motion_serial = 0, run_serial = -1;

  Viewport viewport() const { return scene_viewport(width, height, show_panels, playback.loaded()); }
  // A preset view of the whole model as it stands now.
  void preset(PresetView v) {
    camera.set_preset(v, facing);
    camera = framed(camera, framing_points(scene, &bones), viewport());
  }
  void note(const std::string& message, bool error) {
    panels.motion_message = message;
    panels.motion_error = error;
    panels.show_motion_section = true;
    if (error) std::fprintf(stderr, "sinew-studio: %s\n", message.c_str());
  }
  void load_motion(Motion m) {
    run.cancel();
    const int frames = m.frames();
    const double t0 = m.time.front(), t1 = m.time.back();
    const std::string source = m.source;
    playback.load(std::move(m), int(editor.document().model.lines.size()));
    ++motion_serial;
    posed_frame = -1;
    posed_valid = false;
    panels.motion_loaded = true;
    char text[96];
    std::snprintf(text, sizeof text, ": %d frames, %.3g to %.3g s", frames, t0, t1);
    note(source + text, false);
  }
  // From the panel, a dropped file or a script: a bad file is a message, not the end.
  void open_motion(const std::string& path) {
    try {
      load_motion(read_motion(editor.document().model, path));
    } catch (const std::exception& e) {
      note(std::string("cannot open the motion: ") + e.what(), true);
    }
  }
  void open_result(const std::string& path) {
    try {
      if (!playback.loaded()) throw InputError(path, 0, "--result", "open a motion first: a result is played with its motion");
      playback.set_result(read_result(editor.document().model, playback.motion(), path));
      note("result " + path + " for " + playback.motion().source, false);
    } catch (const std::exception& e) {
      note(std::string("cannot open the result: ") + e.what(), true);
    }
  }
  // A dropped file: a `sinew run` result (it has a status column) for the loaded motion, else a motion.
  void open_dropped(const std::string& path) {
    bool result = false;
    try {
      result = playback.loaded() && read_table(path, "file").column_index("status") >= 0;
    } catch (const std::exception&) {
    }
    result ? open_result(path) : open_motion(path);
  }
  void start_run() {
    if (!playback.loaded()) return note("open a motion first: the run solves its frames", true);
    try {
      // A core left to the window, so that it keeps drawing while the run goes on.
      const int threads = std::max(1, int(std::thread::hardware_concurrency()) - 1);
      RunRequest r = make_run_request(editor.document(), playback.motion(), threads, panels.run_loads_path);
      note("running: " + r.description, false);
      run.start(std::move(r));
      run_serial = motion_serial;
    } catch (const std::exception& e) {
      note(std::string("cannot run: ") + e.what(), true);
    }
  }
  void collect_run() {
    if (!run.finished()) return;
    MotionActivations r = run.take_result();
    if (run_serial != motion_serial) return;  // a run of a motion since replaced
    if (r.empty()) return note(run.error() == "cancelled" ? "run cancelled" : "run failed: " + run.error(), run.error() != "cancelled");
    int solved = 0;
    for (char k : r.known) solved += k != 0;
    char text[160];
    std::snprintf(text, sizeof text, "run: %d frames in %.2f s, %d with activations (%s)", r.frames(), run.seconds(), solved,
                  run.description().c_str());
    playback.set_result(std::move(r));
    timeline.tubes_from_result = true;
    note(text, false);
  }
  // A script's command (script.hpp); false while it must wait for a later frame.
  bool command(const InputEvent& e, std::string& screenshot) {
    if (e.key == "play") playback.play();
    else if (e.key == "pause") playback.pause();
    else if (e.key == "frame") playback.set_frame(int(e.x));
    else if (e.key == "open motion") open_motion(e.text);
    else if (e.key == "open result") open_result(e.text);
    else if (e.key == "run") start_run();
    else if (e.key == "wait run") return !run.running();
    else if (e.key == "screenshot") screenshot = e.text;
    return true;
  }
  void handle(const InputEvent& e) {
    const Viewport vp = viewport();
    // A plain left click (no modifier, no posing key, the mouse still) selects the line under
    // it, or clears the selection over nothing.
    const double mx = interaction.mouse_x(), my = interaction.mouse_y();
    if (e.button == Button::left && e.type == InputEvent::Type::button_down) {
      plain_press = !interaction.held("alt") && !interaction.held("shift") && !interaction.held("ctrl") &&
                    interaction.posing_joint(editor.document().model) < 0;
      press_x = mx, press_y = my;
    } else if (e.button == Button::left && e.type == InputEvent::Type::button_up && plain_press) {
      plain_press = false;
      if (std::hypot(mx - press_x, my - press_y) < kClickSlop) panels.selected_line = panels.hovered_line;
    }
    interaction.handle(e, editor, camera, vp, [&](double x, double y) {
      return renderer->pick(x, y, camera, vp, height);
    });
  }
};

// The panels without drawing them again while they stay the same: Mesa's software renderer
// spends several ms a frame on the panels' text, which does not change while the view is
// orbited or the mouse rests. A frame whose panels' ImGui draw lists equal the last frame's
// copies them from the renderer's offscreen copy (brought up to date first); a frame where one
// changed (a drag) draws them into the window as before. A list belongs to a panel when what it
// draws lies inside the panel's rectangle; the rest (the 3D view's legend, key and tooltips,
// popups reaching over the view) are drawn into the window every frame, after the panels.
class PanelCache {
 public:
  void draw(Renderer& r, ImDrawData* dd, const Viewport* areas, int n, const Eigen::Vector4f& colour, int w, int h) {
    std::vector<ImDrawList*> lists[3], overlay;
    for (int i = 0; i < dd->CmdListsCount; ++i) {
      ImDrawList* l = dd->CmdLists[i];
      // Where it draws: each command's vertices within its clip rectangle (a window's first
      // command is clipped to the whole display; the rows of a scrolled panel reach beyond it).
      float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
      bool plain = true;
      for (const ImDrawCmd& c : l->CmdBuffer) {
        plain = plain && c.UserCallback == nullptr;
        float cx0 = INFINITY, cy0 = INFINITY, cx1 = -INFINITY, cy1 = -INFINITY;
        for (unsigned e = c.IdxOffset; e < c.IdxOffset + c.ElemCount && e < unsigned(l->IdxBuffer.Size); ++e) {
          const ImVec2& p = l->VtxBuffer[int(c.VtxOffset + l->IdxBuffer[int(e)])].pos;
          cx0 = std::min(cx0, p.x), cy0 = std::min(cy0, p.y), cx1 = std::max(cx1, p.x), cy1 = std::max(cy1, p.y);
        }
        if (cx0 > cx1) continue;  // nothing drawn
        x0 = std::min(x0, std::max(cx0, c.ClipRect.x)), y0 = std::min(y0, std::max(cy0, c.ClipRect.y));
        x1 = std::max(x1, std::min(cx1, c.ClipRect.z)), y1 = std::max(y1, std::min(cy1, c.ClipRect.w));
      }
      int area = -1;
      constexpr float kFringe = 2;  // px: anti-aliased borders reach a pixel out
      for (int k = 0; k < n && area < 0 && plain && x0 <= x1; ++k)
        if (x0 >= areas[k].x - kFringe && y0 >= areas[k].y - kFringe && x1 <= areas[k].x + areas[k].width + kFringe &&
            y1 <= areas[k].y + areas[k].height + kFringe)
          area = k;
      (area >= 0 ? lists[area] : overlay).push_back(l);
    }
    const bool resized = w != width_ || h != height_;
    width_ = w, height_ = h;
    // This frame's signatures, and whether any panel differs from the last frame's.
    bool changed = resized || n != last_count_;
    last_count_ = n;
    for (int k = 0; k < n; ++k) {
      std::vector<unsigned char>& sig = scratch_;
      sig.clear();
      for (const ImDrawList* l : lists[k]) {
        append(sig, l->VtxBuffer.Data, l->VtxBuffer.Size * sizeof(ImDrawVert));
        append(sig, l->IdxBuffer.Data, l->IdxBuffer.Size * sizeof(ImDrawIdx));
        for (const ImDrawCmd& c : l->CmdBuffer) {
          append(sig, &c.ClipRect, sizeof c.ClipRect);
          append(sig, &c.TextureId, sizeof c.TextureId);
          append(sig, &c.VtxOffset, sizeof c.VtxOffset);
          append(sig, &c.IdxOffset, sizeof c.IdxOffset);
          append(sig, &c.ElemCount, sizeof c.ElemCount);
        }
      }
      changed = changed || sig != last_[k];
      last_[k].swap(sig);
    }
    if (resized) held_valid_[0] = held_valid_[1] = held_valid_[2] = false;
    if (changed) {
      // While a panel changes every frame (a drag), drawing it into the copy would only add the
      // copying: the panels are drawn into the window, as without the copy.
      r.fill(areas, n, colour, h);
      render(dd, {&lists[0], &lists[1], &lists[2], &overlay});
      ++direct;
      return;
    }
    // Unchanged since the last frame: the copy is brought up to date (once), then copied.
    for (int k = 0; k < n; ++k) {
      if (held_valid_[k] && held_[k] == last_[k]) continue;
      held_[k] = last_[k];
      held_valid_[k] = true;
      r.bind_panels(w, h);
      r.fill(&areas[k], 1, colour, h);
      render(dd, {&lists[k]});
      ++redrawn;
    }
    r.unbind_panels();
    r.copy_panels(areas, n, h);
    render(dd, {&overlay});
    ++copied;
  }
  // Frames with the panels drawn into the window; panels drawn into the copy; frames copied.
  int direct = 0, redrawn = 0, copied = 0;

 private:
  static void append(std::vector<unsigned char>& v, const void* p, std::size_t bytes) {
    const auto* b = static_cast<const unsigned char*>(p);
    v.insert(v.end(), b, b + bytes);
  }
  static void render(ImDrawData* dd, std::initializer_list<const std::vector<ImDrawList*>*> parts) {
    std::vector<ImDrawList*> lists;
    for (const auto* p : parts) lists.insert(lists.end(), p->begin(), p->end());
    if (lists.empty()) return;
    ImDrawData part = *dd;
    part.CmdLists = lists.data();
    part.CmdListsCount = int(lists.size());
    part.TotalVtxCount = part.TotalIdxCount = 0;
    for (const ImDrawList* l : lists) part.TotalVtxCount += l->VtxBuffer.Size, part.TotalIdxCount += l->IdxBuffer.Size;
    ImGui_ImplOpenGL3_RenderDrawData(&part);
  }
  std::vector<unsigned char> last_[3], held_[3], scratch_;  // last frame's signatures; what the copy holds
  bool held_valid_[3] = {false, false, false};
  int width_ = 0, height_ = 0, last_count_ = 0;
};

App* app_of(GLFWwindow* w) { return static_cast<App*>(glfwGetWindowUserPointer(w)); }

// The line under the mouse: the nearest tube the pixel's ray meets, unless a surface drawn
// in front of it (a bone) is nearer, from the depth buffer of the frame just drawn.
int hovered_line(App& app) {
  const Viewport vp = app.viewport();
  const double x = app.interaction.mouse_x(), y = app.interaction.mouse_y();
  if (x < vp.x || y < vp.y || x >= vp.x + vp.width || y >= vp.y + vp.height) return -1;
  const Eigen::Vector3d near = app.camera.unproject(x + 0.5, y + 0.5, 0, vp), far = app.camera.unproject(x + 0.5, y + 0.5, 1, vp);
  const Eigen::Vector3d dir = (far - near).normalized();
  const double m_per_px = 2 * app.camera.distance * std::tan(app.camera.fov_y / 2) / std::max(vp.height, 1);
  const TubeHit hit = pick_tube(app.scene.tubes.segments, near, dir, kPickTolerancePixels / 2 * m_per_px);
  if (hit.line < 0) return -1;
  if (const auto surface = app.renderer->pick(x, y, app.camera, vp, app.height)) {
    const double tolerance = kPickTolerancePixels * m_per_px;
    if ((*surface - near).dot(dir) < hit.distance - tolerance) return -1;  // behind a bone
  }
  return hit.line;
}

const char* key_name(int key) {
  switch (key) {
    case GLFW_KEY_Q: return "q";
    case GLFW_KEY_W: return "w";
    case GLFW_KEY_E: return "e";
    case GLFW_KEY_R: return "r";
    case GLFW_KEY_LEFT_ALT: case GLFW_KEY_RIGHT_ALT: return "alt";
    case GLFW_KEY_LEFT_SHIFT: case GLFW_KEY_RIGHT_SHIFT: return "shift";
    case GLFW_KEY_LEFT_CONTROL: case GLFW_KEY_RIGHT_CONTROL: return "ctrl";
  }
  return nullptr;
}

void on_key(GLFWwindow* w, int key, int, int action, int mods) {
  App& app = *app_of(w);
  if (action == GLFW_REPEAT) return;
  const bool down = action == GLFW_PRESS;
  // Modifiers always pass, so releasing one over a text field is not missed.
  const char* name = key_name(key);
  const bool modifier = name && name[1] != '\0';
  if (!modifier && ImGui::GetIO().WantCaptureKeyboard) return;
  if (down && (mods & GLFW_MOD_CONTROL)) {
    if (key == GLFW_KEY_Z) (mods & GLFW_MOD_SHIFT) ? app.editor.redo() : app.editor.undo();
    if (key == GLFW_KEY_Y) app.editor.redo();
    return;
  }
  if (down && key >= GLFW_KEY_1 && key <= GLFW_KEY_4) app.preset(PresetView(key - GLFW_KEY_1));
  if (down && key == GLFW_KEY_HOME) app.camera = app.home;
  if (down && key == GLFW_KEY_SPACE) app.playback.toggle();
  if (down && (key == GLFW_KEY_LEFT || key == GLFW_KEY_RIGHT))
    app.playback.pause(), app.playback.set_frame(app.playback.frame() + (key == GLFW_KEY_LEFT ? -1 : 1));
  if (name) app.handle({down ? InputEvent::Type::key_down : InputEvent::Type::key_up, name, Button::left, 0, 0});
}

void on_button(GLFWwindow* w, int button, int action, int) {
  App& app = *app_of(w);
  if (button > 2) return;
  const Button b = button == GLFW_MOUSE_BUTTON_LEFT ? Button::left
                   : button == GLFW_MOUSE_BUTTON_RIGHT ? Button::right : Button::middle;
  if (action == GLFW_PRESS && ImGui::GetIO().WantCaptureMouse) return;

  app.handle({action == GLFW_PRESS ? InputEvent::Type::button_down : InputEvent::Type::button_up, "", b,
              app.interaction.mouse_x(), app.interaction.mouse_y()});
}

void on_move(GLFWwindow* w, double x, double y) {
  if (!app_of(w)->headless) app_of(w)->pointer_moved = true;
  app_of(w)->handle({InputEvent::Type::move, "", Button::left, x, y});
}

void on_drop(GLFWwindow* w, int count, const char** paths) {
  for (int k = 0; k < count; ++k) app_of(w)->open_dropped(paths[k]);
}

void on_scroll(GLFWwindow* w, double, double dy) {
  if (ImGui::GetIO().WantCaptureMouse) return;
  app_of(w)->handle({InputEvent::Type::wheel, "", Button::left, 0, dy});
}

// A measured frame's change, as a person's drag makes one: GH.z (else the first coordinate a
// person poses) or the load (the hand load's vertical force, else the first constrained axis's
// torque) stepped back and forth; or nothing changed but the version (touch); or only the
// camera (view, in the main loop).
// A measured frame's change of view: an orbit of this many pixels of drag (0.5 degree).
constexpr double kMeasureOrbitPixels = 0.5 * kRadPerDeg / kRotatePerPixel;
void measure_change(Editor& editor, const std::string& change, int frame) {
  constexpr double kPostureStep = 0.2 * kRadPerDeg;
  constexpr double kTorqueStep = 0.1;     // N·m
  constexpr double kHandLoadStep = 0.5;   // N
  const double sign = frame % 2 == 0 ? 1.0 : -1.0;
  const Document& doc = editor.document();
  const Model& m = doc.model;
  if (!editor.live()) editor.begin_live("measure");  // one undo step for the whole measurement
  if (change == "posture") {
    int c = m.coordinate_index("GH.z");
    for (int i = 0; i < int(m.coordinates.size()) && c < 0; ++i)
      if (m.coordinates[i].driver == CoordinateDriver::user) c = i;
    if (c < 0) return editor.touch();
    const Coordinate& co = m.coordinates[c];
    // Towards the middle of the range, so that the limit never stops the drag.
    const double toward = doc.posture[c] + kPostureStep < co.upper ? 1.0 : -1.0;
    editor.add_to_coordinate(c, frame % 2 == 0 ? toward * kPostureStep : -toward * kPostureStep);
  } else if (change == "load") {
    if (doc.loads.use_hand_load) return editor.set_hand_load(true, doc.loads.hand_force + Vec3(0, sign * kHandLoadStep, 0));
    for (int c = 0; c < int(m.coordinates.size()); ++c)
      if (doc.settings.constrained[c]) return editor.set_torque(c, doc.loads.torque[c] + sign * kTorqueStep);
    editor.touch();
  } else {
    editor.touch();
  }
}

GLFWwindow* open_window(const AppOptions& o, int samples) {
  glfwWindowHint(GLFW_SAMPLES, samples);
  GLFWwindow* window = glfwCreateWindow(o.width, o.height, "sinew studio", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    throw std::runtime_error("cannot open an OpenGL 3.3 core window");
  }
  glfwMakeContextCurrent(window);
  return window;
}

Document initial_document(const AppOptions& o, Camera* camera) {
  Document doc = make_document(load_model_or_default(o.model_file));
  if (!o.scenario_file.empty()) load_scenario(o.scenario_file, doc, camera);
  for (const auto& s : o.set_coordinates) apply_coordinate_setting(s, doc);
  for (const auto& s : o.set_torques) apply_torque_setting(s, doc);
  return doc;
}

}  // namespace

bool is_software_renderer(const char* gl_renderer) {
  if (!gl_renderer) return false;
  const std::string r = gl_renderer;
  return r.find("llvmpipe") != std::string::npos || r.find("softpipe") != std::string::npos;
}

int run_app(const AppOptions& o) {
  Camera scenario_camera;
  scenario_camera.distance = -1;  // unset unless the scenario has a view
  App app(initial_document(o, &scenario_camera));
  app.show_panels = o.panels;
  // From the command line a bad motion or result ends the app with the message.
  if (!o.motion_file.empty()) app.load_motion(read_motion(app.editor.document().model, o.motion_file));
  if (!o.result_file.empty()) {
    if (!app.playback.loaded()) throw InputError("", 0, "--result", "needs --motion: a result is played with its motion");
    app.playback.set_result(read_result(app.editor.document().model, app.playback.motion(), o.result_file));
    app.note("result " + o.result_file + " for " + o.motion_file, false);
  }
  app.playback.set_frame(o.start_frame);
  if (o.run_loads_file.size() >= sizeof app.panels.run_loads_path)
    throw InputError(o.run_loads_file, 0, "--run-loads", "the path is longer than the panel's field holds");
  std::snprintf(app.panels.run_loads_path, sizeof app.panels.run_loads_path, "%s", o.run_loads_file.c_str());
  if (o.play) {
    app.playback.loop = o.measure_frames > 0;
    app.playback.play();
  }
  const std::vector<InputEvent> script = o.script_file.empty() ? std::vector<InputEvent>{} : load_script(o.script_file);
  const bool headless = !o.screenshot_file.empty() || o.measure_frames > 0 || !o.script_file.empty();
  app.headless = headless;

  if (!glfwInit()) throw std::runtime_error("cannot initialise GLFW (is there a display? try xvfb-run)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_RESIZABLE, headless ? GLFW_FALSE : GLFW_TRUE);
  int samples = o.samples == kAutoSamples ? kHardwareSamples : o.samples;
  GLFWwindow* window = open_window(o, samples);
  const char* gl_renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (o.samples == kAutoSamples && is_software_renderer(gl_renderer)) {
    glfwDestroyWindow(window);  // the sample count is fixed with the window
    window = open_window(o, samples = 0);
  }
  glfwSwapInterval(o.measure_frames > 0 ? 0 : 1);  // measuring: don't wait for the display
  glfwSetWindowUserPointer(window, &app);
  // Ours first: ImGui's backend chains to callbacks installed before it.
  glfwSetKeyCallback(window, on_key);
  glfwSetMouseButtonCallback(window, on_button);
  glfwSetCursorPosCallback(window, on_move);
  glfwSetScrollCallback(window, on_scroll);
  glfwSetDropCallback(window, on_drop);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; nothing to remember
  ImGui::StyleColorsDark();
  // The panels' backgrounds are cleared by the renderer (Renderer::fill) instead of drawn by
  // ImGui: its blended, textured quads over 60 % of the window cost Mesa's software renderer
  // 4-5 ms a frame, a scissored clear a fraction of one. Windows that set their own background
  // alpha (the selected line's panel) keep drawing theirs in the same colour.
  ImVec4& window_bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  const Eigen::Vector4f panel_colour(window_bg.x, window_bg.y, window_bg.z, 1.0f);
  window_bg.w = 0.0f;
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  app.renderer = std::make_unique<Renderer>();
  if (o.chart == "max_torque") app.panels.chart = ChartKind::max_torques;
  else if (o.chart == "activations") app.panels.chart = ChartKind::activations;
  // The asked joint and coordinate; a model without them (no "GH") gets its shoulder's, chosen
  // by the moment arms once the first frame has evaluated them.
  app.panels.chart_joint = app.editor.document().model.joint_index(o.chart_joint);
  bool choose_chart_joint = app.panels.chart_joint < 0;
  app.panels.chart_joint = std::max(app.panels.chart_joint, 0);
  bool choose_colour_coordinate = false;
  {
    const Model& m = app.editor.document().model;
    app.bones = load_bone_meshes(m, SINEW_STUDIO_ASSETS);
    app.renderer->set_bone_meshes(app.bones);
    app.panels.colouring = o.colouring == "moment_arm" ? LineColouring::moment_arm
                           : o.colouring == "max_torque" ? LineColouring::max_torque : LineColouring::activation;
    app.panels.colour_coordinate = m.coordinate_index(o.colour_coordinate);
    choose_colour_coordinate = app.panels.colour_coordinate < 0;
    app.panels.colour_coordinate = std::max(app.panels.colour_coordinate, 0);
    if (!o.select_line.empty()) {
      app.panels.selected_line = m.line_index(o.select_line);
      if (app.panels.selected_line < 0) throw std::runtime_error("--select: no action line '" + o.select_line + "'");
    }
  }

  std::size_t next_event = 0;
  int frame = 0;
  auto last = std::chrono::steady_clock::now();
  const auto start = last;
  std::vector<double> engine_times;
  // Measuring: where each frame's time goes (s): scene build, 3D drawing (to glFinish), the
  // panels (ImGui, to glFinish), and the swap.
  std::vector<double> scene_times, draw_times, panel_times, swap_times;
  const auto seconds_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  const bool measuring = o.measure_frames > 0;
  // Scripts and screenshots step the motion one frame per drawn frame, so that each frame is
  // seen; a person (and --measure-frames) plays it against the clock.
  const bool step_frames = !o.script_file.empty() || !o.screenshot_file.empty();
  // A person's drag (and --measure-frames) waits for the solve only: the feasible-range LPs run
  // on a worker and their bands follow a frame or two later. Scripts and screenshots compute
  // them within the evaluation, so that each frame drawn is final.
  app.editor.ranges_on_worker(!step_frames);
  std::vector<double> ranges_times;  // the worker's, per set of ranges collected (s)
  std::string script_screenshot;  // a script's `screenshot FILE`, written after this frame is drawn
  // Multisampled windows (hardware) draw the panels directly: a blit into them is not allowed.
  PanelCache panel_cache;
  auto timings_shown_at = start;
  int exit_code = 0;
  while (!glfwWindowShouldClose(window)) {
    glfwPollEvents();
    glfwGetFramebufferSize(window, &app.width, &app.height);
    app.collect_run();
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    if (frame > 0) step_frames ? app.playback.step() : app.playback.advance(dt);
    while (next_event < script.size() && frame >= kSettleFrames) {
      const InputEvent& e = script[next_event];
      if (e.type == InputEvent::Type::command) {
        if (!app.command(e, script_screenshot)) break;
      } else {
        if (e.type == InputEvent::Type::move) app.pointer_moved = true;
        app.handle(e);
      }
      ++next_event;
      if (takes_frame(e)) break;
    }
    if (app.panels.open_motion) app.open_motion(app.panels.motion_path), app.panels.open_motion = false;
    if (app.panels.open_result) app.open_result(app.panels.result_path), app.panels.open_result = false;
    if (app.panels.close_motion) {
      app.run.cancel();
      app.playback.unload();
      ++app.motion_serial;
      app.panels.motion_loaded = app.panels.close_motion = false;
      app.panels.motion_message.clear();
    }
    if (app.timeline.run_requested) app.start_run(), app.timeline.run_requested = false;
    // Measuring: every frame is a changed frame, as while dragging (evaluate + new scene);
    // while playing, the frames of the motion change it.
    if (o.measure_frames > 0 && !app.playback.playing()) {
      if (o.measure_change == "view") app.camera.rotate(kMeasureOrbitPixels, 0);  // the document as it is
      else measure_change(app.editor, o.measure_change, frame);
    }
    // The feasible ranges are computed while a panel shows them.
    app.editor.want_ranges(app.show_panels && app.panels.ranges_shown);
    if (app.playback.loaded() && app.playback.frame() != app.posed_frame) {
      app.editor.set_motion_frame(app.playback.motion(), app.playback.frame());
      app.posed_frame = app.playback.frame();
      app.posed_version = app.editor.document().version;
      app.posed_valid = true;
    }
    if (app.editor.evaluate()) engine_times.push_back(app.editor.document().engine_seconds);
    if (app.editor.collect_ranges()) ranges_times.push_back(app.editor.document().ranges_seconds);
    const Document& doc = app.editor.document();
    if (choose_chart_joint && doc.data.moment_arms.size() > 0) {
      app.panels.chart_joint = default_chart_joint(doc.model, doc.data);
      choose_chart_joint = false;
    }
    if (choose_colour_coordinate && doc.data.moment_arms.size() > 0) {
      app.panels.colour_coordinate = std::max(default_chart_coordinate(doc.model, doc.data, app.panels.chart_joint), 0);
      choose_colour_coordinate = false;
    }
    // The posture is the motion's frame until the user changes something: until then the
    // solve is that frame's, and the view may show the result's activations there instead.
    const bool posed = app.playback.loaded() && app.posed_valid && doc.version == app.posed_version;
    ShownActivations shown;
    if (app.playback.loaded()) {
      if (posed) app.playback.record_solved(app.posed_frame, doc.solve.activation, doc.solve.status == SolveStatus::optimal);
      else if (app.posed_valid) app.playback.forget_solved(), app.posed_valid = false;
      const MotionActivations& r = app.playback.result();
      if (posed && !r.empty() && app.timeline.tubes_from_result) {
        shown.from_result = true;
        if (r.known[app.posed_frame]) shown.values = r.activation.col(app.posed_frame).data();
      }
    }
    app.panels.shown = shown;
    const SceneOptions options{&app.bones, app.panels.colouring, app.panels.colour_coordinate, app.panels.selected_line, shown};
    if (app.scene_version != doc.version || app.scene_view_version != doc.view_version || !(options == app.scene_options)) {
      app.scene_options = options;
      const auto t0 = std::chrono::steady_clock::now();
      app.scene = build_scene(doc, options);
      if (measuring) scene_times.push_back(seconds_since(t0));
      app.scene_version = doc.version;
      app.scene_view_version = doc.view_version;
    }
    if (frame == 0) {
      app.facing = facing_yaw(doc);
      app.home = home_camera(framing_points(app.scene, &app.bones), app.viewport(), app.facing);
      app.camera = scenario_camera.distance > 0 ? scenario_camera : app.home;
    }
    if (app.panels.reset_view) app.camera = app.home, app.panels.reset_view = false;
    if (app.panels.preset >= 0) app.preset(PresetView(app.panels.preset)), app.panels.preset = -1;

    if (dt > 0) app.panels.fps = frame < 2 ? 1 / dt : (1 - kSmoothing) * app.panels.fps + kSmoothing / dt;
    app.panels.engine_seconds_smoothed =
        frame == 0 ? doc.engine_seconds : (1 - kSmoothing) * app.panels.engine_seconds_smoothed + kSmoothing * doc.engine_seconds;
    // The numbers shown change a few times a second: readable, and the panel is not drawn
    // again every frame for them alone.
    if (frame == 0 || std::chrono::duration<double>(now - timings_shown_at).count() >= kTimingsShownEvery) {
      app.panels.fps_shown = app.panels.fps;
      app.panels.engine_seconds_shown = app.panels.engine_seconds_smoothed;
      timings_shown_at = now;
    }

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (app.show_panels) {
      draw_controls(app.editor, app.panels, app.height);
      draw_charts(app.editor, app.panels, app.width, app.height);
      draw_timeline(app.playback, app.run, doc, app.timeline, app.panels, app.width, app.height);
      draw_view_legend(doc, app.scene, app.panels, app.viewport());
      draw_selection(doc, app.panels, app.viewport());
    }
    draw_orientation(app.camera, app.viewport(), app.facing);
    if (!ImGui::GetIO().WantCaptureMouse) draw_hover(doc, app.scene, app.panels);
    ImGui::Render();
    auto t_draw = std::chrono::steady_clock::now();
    static const Scene kEmptyScene;
    app.renderer->draw(o.empty_scene ? kEmptyScene : app.scene, app.camera, app.viewport(), app.width, app.height);
    if (measuring) glFinish(), draw_times.push_back(seconds_since(t_draw)), t_draw = std::chrono::steady_clock::now();
    // Hover for the next frame's tooltip, from this frame's depth (skipped while dragging).
    if (app.pointer_moved && !ImGui::GetIO().WantCaptureMouse && !ImGui::IsAnyMouseDown()) app.panels.hovered_line = hovered_line(app);
    Viewport panels[3];
    const int panel_count = app.show_panels ? panel_areas(app.width, app.height, app.playback.loaded(), panels) : 0;
    if (panel_count > 0 && samples == 0) {
      panel_cache.draw(*app.renderer, ImGui::GetDrawData(), panels, panel_count, panel_colour, app.width, app.height);
    } else {
      app.renderer->fill(panels, panel_count, panel_colour, app.height);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }
    if (measuring) glFinish(), panel_times.push_back(seconds_since(t_draw));
    ++frame;
    if (!script_screenshot.empty()) {
      if (!write_png(script_screenshot, app.width, app.height, app.renderer->read_rgb(app.width, app.height))) {
        std::fprintf(stderr, "sinew-studio: error: cannot write %s\n", script_screenshot.c_str());
        exit_code = 1;
      }
      script_screenshot.clear();
    }

    const bool script_done = next_event >= script.size();
    if (!o.screenshot_file.empty() && script_done && frame >= kSettleFrames + 1) {
      if (!write_png(o.screenshot_file, app.width, app.height, app.renderer->read_rgb(app.width, app.height))) {
        std::fprintf(stderr, "sinew-studio: error: cannot write %s\n", o.screenshot_file.c_str());
        exit_code = 1;
      }
      break;
    }
    if (o.measure_frames > 0 && frame >= o.measure_frames) break;
    if (!o.script_file.empty() && o.screenshot_file.empty() && o.measure_frames == 0 && script_done &&
        frame >= kSettleFrames + 1)
      break;
    const auto t_swap = std::chrono::steady_clock::now();
    glfwSwapBuffers(window);
    if (measuring) swap_times.push_back(seconds_since(t_swap));
  }
  if (o.measure_frames > 0) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::sort(engine_times.begin(), engine_times.end());
    std::printf("%d frames at %dx%d, %d samples, %zu solids, %zu bone meshes, %zu tube triangles, %d draw calls (3D), "
                "in %.2f s: %.1f fps; engine median %.1f us per evaluation\n",
                frame, app.width, app.height, samples, app.scene.solids.size(), app.scene.bones.size(),
                app.scene.tubes.indices.size() / 3, app.renderer->draw_calls(), seconds, frame / seconds,
                engine_times.empty() ? 0.0 : engine_times[engine_times.size() / 2] * 1e6);
    const auto median_ms = [](std::vector<double> v) {
      if (v.empty()) return 0.0;
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      return v[v.size() / 2] * 1e3;
    };
    std::sort(ranges_times.begin(), ranges_times.end());
    if (!ranges_times.empty())
      std::printf("feasible ranges on the worker: %zu sets, median %.1f us each\n", ranges_times.size(),
                  ranges_times[ranges_times.size() / 2] * 1e6);
    std::printf("uploads of changed tubes and floor: %d in %d frames, %.1f MB; panels drawn %d times, copied %d "
                "times (%d panels drawn into the copy)\n",
                app.renderer->uploads(), frame, app.renderer->uploaded_bytes() / 1e6, panel_cache.direct, panel_cache.copied,
                panel_cache.redrawn);
    std::printf("median ms per frame: scene build %.2f, 3D draw %.2f, panels %.2f, swap %.2f\n", median_ms(scene_times),
                median_ms(draw_times), median_ms(panel_times), median_ms(swap_times));
    if (app.run.frames() > 0)
      std::printf("background run: %ld of %ld frames done%s\n", app.run.frames_done(), app.run.frames(),
                  app.run.running() ? ", still running" : "");
  }
  if (!o.save_scenario_file.empty()) save_scenario(o.save_scenario_file, app.editor.document(), &app.camera);

  app.renderer.reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return exit_code;
}

}  // namespace sinew::studio
