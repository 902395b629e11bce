#include "renderer.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sinew::studio {

namespace {

constexpr int kSegments = 18;   // around a sphere or cylinder (joints, the hand: smooth enough lit)
constexpr int kRings = 10;      // pole to pole on a sphere
// Shapes thinner than this (m) are a few pixels wide at any usual zoom: coarse meshes do,
// and keep the software rasteriser's vertex work down (lines and frames are most solids).
constexpr float kThinRadius = 0.0045f;
constexpr int kThinSegments = 8;
constexpr int kThinRings = 4;
constexpr float kPi = 3.14159265f;

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 vertex_colour;
uniform mat4 mvp;
uniform mat4 model;
uniform mat3 normal_matrix;
uniform bool use_vertex_colour;
uniform vec4 colour;
out vec3 world_position;
out vec3 world_normal;
out vec4 base_colour;
void main() {
  world_position = (model * vec4(position, 1.0)).xyz;
  world_normal = normal_matrix * normal;
  base_colour = use_vertex_colour ? vertex_colour : colour;
  gl_Position = mvp * vec4(position, 1.0);
})";

// Two lights that move with the camera (a key light from the upper left, a dimmer fill from
// the lower right) over a sky-and-ground ambient term, with a little specular from the key;
// faces seen from behind are lit as their front, so open tube ends and shells read.
const char* kFragmentShader = R"(#version 330 core
in vec3 world_position;
in vec3 world_normal;
in vec4 base_colour;
uniform vec3 eye;
uniform vec3 key_direction;   // towards the light, unit
uniform vec3 fill_direction;
uniform bool unlit;
out vec4 fragment;
void main() {
  if (unlit) { fragment = base_colour; return; }
  vec3 n = normalize(world_normal);
  vec3 v = normalize(eye - world_position);
  if (dot(n, v) < 0.0) n = -n;
  float key = max(dot(n, key_direction), 0.0);
  float fill = max(dot(n, fill_direction), 0.0);
  float sky = 0.5 + 0.5 * n.y;
  vec3 h = normalize(key_direction + v);
  float spec = pow(max(dot(n, h), 0.0), 32.0);
  vec3 c = base_colour.rgb * (0.18 + 0.12 * sky + 0.65 * key + 0.25 * fill) + vec3(0.18 * spec);
  fragment = vec4(c, base_colour.a);
})";

unsigned compile(GLenum type, const char* source) {
  const unsigned s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  int ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader: ") + log);
  }
  return s;
}

void push(std::vector<float>& v, float px, float py, float pz, float nx, float ny, float nz) {
  v.insert(v.end(), {px, py, pz, nx, ny, nz});
}

}  // namespace

Renderer::Renderer() {
  const unsigned vs = compile(GL_VERTEX_SHADER, kVertexShader), fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  u_mvp_ = glGetUniformLocation(program_, "mvp");
  u_model_ = glGetUniformLocation(program_, "model");
  u_normal_ = glGetUniformLocation(program_, "normal_matrix");
  u_colour_ = glGetUniformLocation(program_, "colour");
  u_eye_ = glGetUniformLocation(program_, "eye");
  u_key_ = glGetUniformLocation(program_, "key_direction");
  u_fill_ = glGetUniformLocation(program_, "fill_direction");
  u_vertex_colour_ = glGetUniformLocation(program_, "use_vertex_colour");
  u_unlit_ = glGetUniformLocation(program_, "unlit");

  sphere_ = make_sphere(kSegments, kRings);
  cylinder_ = make_cylinder(kSegments);
  thin_sphere_ = make_sphere(kThinSegments, kThinRings);
  thin_cylinder_ = make_cylinder(kThinSegments);

  // The tubes and the joint loads: position, normal, colour per vertex; the floor grid's lines:
  // position, normal. Their contents are uploaded when the scene changes.
  tubes_ = make_stream(kTubeVertexFloats);
  loads_ = make_stream(kTubeVertexFloats);
  solids_ = make_stream(kTubeVertexFloats);
  floor_ = make_stream(6);
}

Renderer::Stream Renderer::make_stream(int floats_per_vertex) {
  Stream s;
  glGenVertexArrays(1, &s.mesh.vao);
  glBindVertexArray(s.mesh.vao);
  glGenBuffers(1, &s.mesh.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, s.mesh.vbo);
  glGenBuffers(1, &s.mesh.ebo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.mesh.ebo);
  const GLsizei stride = floats_per_vertex * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
  if (floats_per_vertex >= 10) {
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
  }
  glBindVertexArray(0);
  return s;
}

// A fresh store each time (the driver may still be drawing from the old one: no wait).
void Renderer::upload(Stream& s, const std::vector<float>& vertices, const std::vector<std::uint32_t>& indices) {
  glBindVertexArray(s.mesh.vao);
  glBindBuffer(GL_ARRAY_BUFFER, s.mesh.vbo);
  if (!vertices.empty())
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(), GL_STREAM_DRAW);
  if (!indices.empty())
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(std::uint32_t)), indices.data(), GL_STREAM_DRAW);
  s.mesh.index_count = int(indices.size());
  uploaded_bytes_ += double(vertices.size() * sizeof(float) + indices.size() * sizeof(std::uint32_t));
  glBindVertexArray(0);
}

void Renderer::set_bone_meshes(const BoneMeshSet& bones) {
  for (Mesh& m : bones_) free_mesh(m);
  bones_.clear();
  for (const TriangleMesh& t : bones.meshes) {
    std::vector<float> v;
    v.reserve(t.positions.size() * 6);
    for (std::size_t i = 0; i < t.positions.size(); ++i)
      push(v, t.positions[i].x(), t.positions[i].y(), t.positions[i].z(), t.normals[i].x(), t.normals[i].y(), t.normals[i].z());
    bones_.push_back(make_mesh(v, std::vector<unsigned>(t.indices.begin(), t.indices.end())));
  }
}

void Renderer::free_mesh(Mesh& m) {
  glDeleteBuffers(1, &m.vbo);
  glDeleteBuffers(1, &m.ebo);
  glDeleteVertexArrays(1, &m.vao);
  m = Mesh{};
}

Renderer::Mesh Renderer::make_sphere(int segments, int rings) {
  std::vector<float> v;
  std::vector<unsigned> idx;
  for (int r = 0; r <= rings; ++r) {
    const float th = kPi * r / rings;
    for (int k = 0; k <= segments; ++k) {
      const float ph = 2 * kPi * k / segments;
      const float x = std::sin(th) * std::cos(ph), y = std::sin(th) * std::sin(ph), z = std::cos(th);
      push(v, x, y, z, x, y, z);
    }
  }
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < segments; ++k) {
      const unsigned a = r * (segments + 1) + k, b = a + segments + 1;
      idx.insert(idx.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  Mesh m = make_mesh(v, idx);
  m.vertices = std::move(v), m.indices = std::move(idx);
  return m;
}

Renderer::Mesh Renderer::make_cylinder(int segments) {
  std::vector<float> v;
  std::vector<unsigned> idx;
  for (int k = 0; k <= segments; ++k) {  // the side
    const float ph = 2 * kPi * k / segments, x = std::cos(ph), y = std::sin(ph);
    push(v, x, y, 0, x, y, 0);
    push(v, x, y, 1, x, y, 0);
  }
  for (unsigned k = 0; k < unsigned(segments); ++k) {
    const unsigned a = 2 * k;
    idx.insert(idx.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
  }
  for (int cap = 0; cap < 2; ++cap) {  // flat ends
    const float z = float(cap), nz = cap ? 1.f : -1.f;
    const unsigned centre = unsigned(v.size() / 6);
    push(v, 0, 0, z, 0, 0, nz);
    for (int k = 0; k <= segments; ++k) {
      const float ph = 2 * kPi * k / segments;
      push(v, std::cos(ph), std::sin(ph), z, 0, 0, nz);
    }
    for (unsigned k = 0; k < unsigned(segments); ++k)
      cap ? idx.insert(idx.end(), {centre, centre + 1 + k, centre + 2 + k})
          : idx.insert(idx.end(), {centre, centre + 2 + k, centre + 1 + k});
  }
  Mesh m = make_mesh(v, idx);
  m.vertices = std::move(v), m.indices = std::move(idx);
  return m;
}
Renderer::~Renderer() {
  for (Mesh* m : {&sphere_, &cylinder_, &thin_sphere_, &thin_cylinder_, &tubes_.mesh, &loads_.mesh, &floor_.mesh, &solids_.mesh}) free_mesh(*m);
  for (Mesh& m : bones_) free_mesh(m);
  if (panels_fbo_) glDeleteFramebuffers(1, &panels_fbo_), glDeleteTextures(1, &panels_texture_);
  glDeleteProgram(program_);
}

Renderer::Mesh Renderer::make_mesh(const std::vector<float>& vertices, const std::vector<unsigned>& indices) {
  Mesh m;
  glGenVertexArrays(1, &m.vao);
  glBindVertexArray(m.vao);
  glGenBuffers(1, &m.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &m.ebo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(unsigned)), indices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  m.index_count = int(indices.size());
  return m;
}

const Renderer::Mesh& Renderer::unit_mesh(const Solid& s) const {
  const bool thin = s.world_T_shape.block<3, 1>(0, 0).norm() < kThinRadius;  // the x scale is the radius
  return s.shape == Shape::sphere ? (thin ? thin_sphere_ : sphere_) : (thin ? thin_cylinder_ : cylinder_);
}

// One draw call for every opaque solid (joints, frame axes, the generated bones and hand)
// instead of one each: the software rasteriser pays for each call's state and uniforms more
// than for these few thousand vertices, transformed here once per scene.
void Renderer::batch_solids(const Scene& scene) {
  solid_vertices_.clear();
  solid_indices_.clear();
  for (const Solid& s : scene.solids) {
    if (s.colour.w() < 1) continue;
    const Mesh& m = unit_mesh(s);
    const Eigen::Matrix3f a = s.world_T_shape.block<3, 3>(0, 0), normal = a.inverse().transpose();
    const Eigen::Vector3f t = s.world_T_shape.block<3, 1>(0, 3);
    const std::uint32_t first = std::uint32_t(solid_vertices_.size() / kTubeVertexFloats);
    for (std::size_t k = 0; k + 5 < m.vertices.size(); k += 6) {
      const Eigen::Vector3f p = a * Eigen::Vector3f(m.vertices[k], m.vertices[k + 1], m.vertices[k + 2]) + t;
      const Eigen::Vector3f n = (normal * Eigen::Vector3f(m.vertices[k + 3], m.vertices[k + 4], m.vertices[k + 5])).normalized();
      solid_vertices_.insert(solid_vertices_.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), s.colour.x(), s.colour.y(), s.colour.z(), 1.0f});
    }
    for (unsigned i : m.indices) solid_indices_.push_back(first + i);
  }
  upload(solids_, solid_vertices_, solid_indices_);
}

void Renderer::set_model(const Eigen::Matrix4f& world_T_shape, const Eigen::Matrix4f& vp) {
  const Eigen::Matrix4f mvp = vp * world_T_shape;
  const Eigen::Matrix3f normal = world_T_shape.block<3, 3>(0, 0).inverse().transpose();
  glUniformMatrix4fv(u_mvp_, 1, GL_FALSE, mvp.data());
  glUniformMatrix4fv(u_model_, 1, GL_FALSE, world_T_shape.data());
  glUniformMatrix3fv(u_normal_, 1, GL_FALSE, normal.data());
}

void Renderer::draw_solid(const Solid& s, const Eigen::Matrix4f& vp) {
  set_model(s.world_T_shape, vp);
  glUniform4fv(u_colour_, 1, s.colour.data());
  const Mesh& m = unit_mesh(s);
  glBindVertexArray(m.vao);
  glDrawElements(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr);
  ++draw_calls_;
}

void Renderer::draw_tubes(const Stream& s) {
  if (s.mesh.index_count == 0) return;
  glBindVertexArray(s.mesh.vao);
  glUniform1i(u_vertex_colour_, 1);
  glDrawElements(GL_TRIANGLES, s.mesh.index_count, GL_UNSIGNED_INT, nullptr);
  glUniform1i(u_vertex_colour_, 0);
  ++draw_calls_;
}

// A 10 cm grid on a floor a little below the model, so up and the size of things read.
void Renderer::upload_floor(const Scene& scene) {
  constexpr float kSpacing = 0.1f, kHalfWidth = 1.0f, kDrop = 0.05f;  // m
  std::vector<float> v;
  if (!scene.bounds.isEmpty()) {
    const Eigen::Vector3f c = scene.bounds.center().cast<float>();
    const float y = float(scene.bounds.min().y()) - kDrop;
    const float x0 = std::round(c.x() / kSpacing) * kSpacing, z0 = std::round(c.z() / kSpacing) * kSpacing;
    const int n = int(std::lround(kHalfWidth / kSpacing));
    for (int k = -n; k <= n; ++k) {
      const float o = k * kSpacing;
      push(v, x0 + o, y, z0 - kHalfWidth, 0, 1, 0);
      push(v, x0 + o, y, z0 + kHalfWidth, 0, 1, 0);
      push(v, x0 - kHalfWidth, y, z0 + o, 0, 1, 0);
      push(v, x0 + kHalfWidth, y, z0 + o, 0, 1, 0);
    }
  }
  upload(floor_, v, {});
  floor_.mesh.index_count = int(v.size() / 6);  // drawn as lines, without indices
}

void Renderer::draw_floor() {
  if (floor_.mesh.index_count == 0) return;
  glBindVertexArray(floor_.mesh.vao);
  const Eigen::Vector4f grid(0.34f, 0.36f, 0.42f, 1.0f);
  glUniform4fv(u_colour_, 1, grid.data());
  glUniform1i(u_unlit_, 1);
  glDrawArrays(GL_LINES, 0, floor_.mesh.index_count);
  glUniform1i(u_unlit_, 0);
  ++draw_calls_;
}

void Renderer::draw(const Scene& scene, const Camera& camera, const Viewport& vp, int fb_w, int fb_h) {
  draw_calls_ = 0;
  if (scene.serial != uploaded_serial_) {
    upload(tubes_, scene.tubes.vertices, scene.tubes.indices);
    upload(loads_, scene.loads.vertices, scene.loads.indices);
    upload_floor(scene);
    batch_solids(scene);
    uploaded_serial_ = scene.serial;
    ++uploads_;
  }
  // The whole window is cleared, not the view alone: llvmpipe clears a whole surface by marking
  // its tiles, a scissored part by drawing over it (measured: the empty scene's 3D time rose
  // from 1.1-3.2 to 2.9-5.5 ms with the view alone cleared).
  glViewport(0, 0, fb_w, fb_h);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(kBackgroundColour.x(), kBackgroundColour.y(), kBackgroundColour.z(), 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glViewport(vp.x, fb_h - vp.y - vp.height, vp.width, vp.height);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glEnable(GL_CULL_FACE);
  glUseProgram(program_);
  const Eigen::Matrix4f vpm = camera.view_projection(vp).cast<float>();
  const Eigen::Vector3f eye = camera.eye().cast<float>();
  glUniform3fv(u_eye_, 1, eye.data());
  const Eigen::Matrix4d view = camera.view();
  const Eigen::Vector3d right = view.block<1, 3>(0, 0).transpose(), up = view.block<1, 3>(1, 0).transpose(),
                        back = view.block<1, 3>(2, 0).transpose();
  const Eigen::Vector3f key = (-0.5 * right + 0.6 * up + 0.8 * back).normalized().cast<float>();
  const Eigen::Vector3f fill = (0.7 * right - 0.3 * up + 0.6 * back).normalized().cast<float>();
  glUniform3fv(u_key_, 1, key.data());
  glUniform3fv(u_fill_, 1, fill.data());
  glUniform1i(u_vertex_colour_, 0);
  glUniform1i(u_unlit_, 0);

  set_model(Eigen::Matrix4f::Identity(), vpm);
  draw_floor();
  // Bone meshes are closed and wound counter-clockwise from outside (the converter sees to it).
  for (const MeshInstance& b : scene.bones) {
    if (b.mesh < 0 || b.mesh >= int(bones_.size())) continue;
    set_model(b.world_T_mesh, vpm);
    glUniform4fv(u_colour_, 1, b.colour.data());
    glBindVertexArray(bones_[b.mesh].vao);
    glDrawElements(GL_TRIANGLES, bones_[b.mesh].index_count, GL_UNSIGNED_INT, nullptr);
    ++draw_calls_;
  }
  std::vector<const Solid*> translucent;
  for (const Solid& s : scene.solids)
    if (s.colour.w() < 1) translucent.push_back(&s);
  set_model(Eigen::Matrix4f::Identity(), vpm);
  draw_tubes(solids_);
  draw_tubes(tubes_);
  if (!scene.wire_solids.empty()) {
    glDisable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glUniform1i(u_unlit_, 1);
    for (const Solid& s : scene.wire_solids) draw_solid(s, vpm);
    glUniform1i(u_unlit_, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_CULL_FACE);
  }
  // Back to front, without writing depth, so shells behind shells still show.
  std::sort(translucent.begin(), translucent.end(), [&](const Solid* a, const Solid* b) {
    return (a->world_T_shape.block<3, 1>(0, 3) - eye).squaredNorm() > (b->world_T_shape.block<3, 1>(0, 3) - eye).squaredNorm();
  });
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  for (const Solid* s : translucent) draw_solid(*s, vpm);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  // The joint loads over everything: the glenoid's arrow and cone sit inside the humeral head,
  // the thorax's pushes start inside the thorax.
  if (loads_.mesh.index_count > 0) {
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);  // without depth, only the faces towards the eye
    set_model(Eigen::Matrix4f::Identity(), vpm);
    draw_tubes(loads_);
    glEnable(GL_DEPTH_TEST);
  }
  glDisable(GL_CULL_FACE);
  glBindVertexArray(0);
  glViewport(0, 0, fb_w, fb_h);
}

void Renderer::bind_panels(int w, int h) {
  if (!panels_fbo_ || w != panels_width_ || h != panels_height_) {
    if (panels_fbo_) glDeleteFramebuffers(1, &panels_fbo_), glDeleteTextures(1, &panels_texture_);
    glGenTextures(1, &panels_texture_);
    glBindTexture(GL_TEXTURE_2D, panels_texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_BGRA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenFramebuffers(1, &panels_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, panels_fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, panels_texture_, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) throw std::runtime_error("the panels' framebuffer is incomplete");
    panels_width_ = w, panels_height_ = h;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, panels_fbo_);
  glViewport(0, 0, w, h);
}

void Renderer::unbind_panels() { glBindFramebuffer(GL_FRAMEBUFFER, 0); }

void Renderer::copy_panels(const Viewport* rects, int count, int fb_h) {
  if (!panels_fbo_) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, panels_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  for (int k = 0; k < count; ++k) {
    const int x0 = rects[k].x, y0 = fb_h - rects[k].y - rects[k].height;
    glBlitFramebuffer(x0, y0, x0 + rects[k].width, y0 + rects[k].height, x0, y0, x0 + rects[k].width, y0 + rects[k].height,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Renderer::fill(const Viewport* rects, int count, const Eigen::Vector4f& colour, int fb_h) {
  glEnable(GL_SCISSOR_TEST);
  glClearColor(colour.x(), colour.y(), colour.z(), 1);
  for (int k = 0; k < count; ++k) {
    glScissor(rects[k].x, fb_h - rects[k].y - rects[k].height, rects[k].width, rects[k].height);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
}

std::optional<Eigen::Vector3d> Renderer::pick(double x, double y, const Camera& camera, const Viewport& vp,
                                              int fb_h) const {
  if (x < vp.x || y < vp.y || x >= vp.x + vp.width || y >= vp.y + vp.height) return std::nullopt;
  float depth = 1;
  glReadPixels(int(x), fb_h - 1 - int(y), 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  if (depth >= 1.0f) return std::nullopt;  // the far plane: background
  return camera.unproject(x + 0.5, y + 0.5, depth, vp);
}

std::vector<unsigned char> Renderer::read_rgb(int w, int h) const {
  std::vector<unsigned char> bottom_up(std::size_t(w) * h * 3), rows(bottom_up.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  for (int r = 0; r < h; ++r)
    std::copy_n(&bottom_up[std::size_t(h - 1 - r) * w * 3], w * 3, &rows[std::size_t(r) * w * 3]);
  return rows;
}

bool write_png(const std::string& path, int w, int h, const std::vector<unsigned char>& rgb) {
  return stbi_write_png(path.c_str(), w, h, 3, rgb.data(), w * 3) != 0;
}

}  // namespace sinew::studio
