#pragma once
// Draws a Scene with OpenGL 3.3 core: a floor grid, the bone meshes (uploaded once), shaded unit
// spheres and cylinders, the muscle tubes (one batch, one draw call), obstacles as wireframes,
// translucent shapes last, back to front. Also reads pixels and depth back (screenshots,
// picking).
#include <optional>
#include <string>
#include <vector>

#include "camera.hpp"
#include "scene.hpp"

namespace sinew::studio {

class Renderer {
 public:
  Renderer();   // needs a current OpenGL 3.3 context
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Clears the whole framebuffer and draws the scene into `vp` (window pixels, top-left
  // origin; the framebuffer is assumed to have the window's size).
  void draw(const Scene& scene, const Camera& camera, const Viewport& vp, int fb_width, int fb_height);
  // Uploads the bone meshes a scene's MeshInstances refer to (replacing any before).
  void set_bone_meshes(const BoneMeshSet& bones);
  // Draw calls issued by the last draw(), for the frame-rate report.
  // Fills window rectangles (top-left origin) with an opaque colour by a scissored clear.
  void fill(const Viewport* rects, int count, const Eigen::Vector4f& colour, int fb_height);
  int draw_calls() const { return draw_calls_; }
  // An offscreen copy of the window's panels, kept between frames, so that a panel whose
  // contents did not change is copied into the window instead of drawn again (the app decides
  // which changed). bind_panels() makes it the target (sized to the window; a resize clears
  // it), unbind_panels() the window again; copy_panels() copies rectangles of it to the window.
  // Needs a single-sampled window (a blit into a multisampled one is not allowed).
  void bind_panels(int fb_width, int fb_height);
  void unbind_panels();
  void copy_panels(const Viewport* rects, int count, int fb_height);
  // Scenes uploaded (their tubes, joint loads and floor) and the bytes sent, since construction.
  int uploads() const { return uploads_; }
  double uploaded_bytes() const { return uploaded_bytes_; }
  // The world point under a window pixel, from the depth buffer; nullopt over the background.
  std::optional<Eigen::Vector3d> pick(double x, double y, const Camera& camera, const Viewport& vp,
                                      int fb_height) const;
  // The framebuffer as top-to-bottom RGB rows.
  std::vector<unsigned char> read_rgb(int width, int height) const;

 private:
  struct Mesh {
    unsigned vao = 0, vbo = 0, ebo = 0;
    int index_count = 0;
    // The unit shapes keep their vertices (position, normal) and indices, to be batched.
    std::vector<float> vertices;
    std::vector<unsigned> indices;
  };
  Mesh make_mesh(const std::vector<float>& vertices, const std::vector<unsigned>& indices);
  void free_mesh(Mesh& m);
  void set_model(const Eigen::Matrix4f& world_T_shape, const Eigen::Matrix4f& view_projection);
  // A batch of tubes in its own buffers, uploaded when the scene is a new one.
  struct Stream {
    Mesh mesh;
  };
  Stream make_stream(int floats_per_vertex);
  void upload(Stream& s, const std::vector<float>& vertices, const std::vector<std::uint32_t>& indices);
  void draw_tubes(const Stream& s);
  void upload_floor(const Scene& scene);
  void draw_floor();
  Mesh make_sphere(int segments, int rings);
  Mesh make_cylinder(int segments);
  void draw_solid(const Solid& s, const Eigen::Matrix4f& view_projection);
  const Mesh& unit_mesh(const Solid& s) const;
  // The opaque solids of a scene as one batch in world coordinates, vertex-coloured.
  void batch_solids(const Scene& scene);

  unsigned program_ = 0;
  int u_mvp_ = -1, u_model_ = -1, u_normal_ = -1, u_colour_ = -1, u_eye_ = -1, u_key_ = -1, u_fill_ = -1;
  int u_vertex_colour_ = -1, u_unlit_ = -1;
  std::vector<Mesh> bones_;
  Stream tubes_, loads_, floor_, solids_;  // rewritten when the scene changes
  std::vector<float> solid_vertices_;   // batch_solids' workspace
  std::vector<std::uint32_t> solid_indices_;
  std::uint64_t uploaded_serial_ = 0;   // the Scene::serial they hold
  unsigned panels_fbo_ = 0, panels_texture_ = 0;
  int panels_width_ = 0, panels_height_ = 0;
  int uploads_ = 0;
  double uploaded_bytes_ = 0;
  int draw_calls_ = 0;
  Mesh sphere_, cylinder_;              // bones, heads, obstacles
  Mesh thin_sphere_, thin_cylinder_;    // action lines and frame axes: a few pixels across
};

// Writes top-to-bottom RGB rows as a PNG; false on failure.
bool write_png(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb);

}  // namespace sinew::studio
