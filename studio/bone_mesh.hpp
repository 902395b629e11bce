#pragma once
// Triangle meshes of bones: read from VTK PolyData (.vtp, the format of OpenSim's geometry
// files), stored in the studio's compact binary format (.mesh), placed by a rigid transform
// fitted to landmarks. No OpenGL here: the converter tool and the tests use it too.
//
// The .mesh format (little-endian):
//   char[8]   "SNWMESH1"
//   uint32    vertex count V, uint32 index count I (3 per triangle)
//   float[3]  bounds min, float[3] bounds max (m, in the frame the mesh is drawn in)
//   uint16[3] x V   positions, quantised: p = min + q / 65535 * (max - min)
//   int8[3]   x V   unit normals, quantised: n = q / 127 (renormalised on load)
//   uint16 x I if V <= 65536, else uint32 x I   triangle vertex indices
// A position is off by at most (max - min) / 131070 per axis: 4 µm on a 50 cm ribcage.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sinew::studio {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;  // m
  std::vector<Eigen::Vector3f> normals;    // unit, one per position
  std::vector<std::uint32_t> indices;      // 3 per triangle, counter-clockwise seen from outside

  Eigen::AlignedBox3f bounds() const;
  std::size_t triangle_count() const { return indices.size() / 3; }
};

// Reads an ASCII VTK PolyData file: Points, optional point Normals (computed from the
// triangles when absent), Polys (polygons are split into fans). Throws std::runtime_error
// naming the file and what is wrong.
TriangleMesh read_vtp(const std::string& path);

// Wavefront OBJ (v and f records; faces as fans; normals computed) and STL (binary or ASCII;
// normals computed, shared corners merged) — the other formats OpenSim models name.
TriangleMesh read_obj(const std::string& path);
TriangleMesh read_stl(const std::string& path);
// By the file's extension: .vtp, .obj or .stl; throws for others.
TriangleMesh read_geometry_file(const std::string& path);

void write_mesh(const std::string& path, const TriangleMesh& mesh);
TriangleMesh read_mesh(const std::string& path);
// The largest position error quantisation can make on `bounds`, m, per axis.
Eigen::Vector3f quantisation_step(const Eigen::AlignedBox3f& bounds);

void transform_mesh(TriangleMesh& mesh, const Eigen::Isometry3d& new_T_old);

// The rigid transform b_T_a that best maps points a[i] onto b[i] in the least-squares sense
// (Arun, Huang, Blostein 1987, IEEE PAMI 9:698; with the reflection fix of Umeyama 1991,
// IEEE PAMI 13:376). Needs at least three points not on one line.
Eigen::Isometry3d fit_rigid_transform(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b);

// OpenSim's orientation of a frame: body-fixed X-Y-Z Euler angles (rad).
Eigen::Matrix3d body_fixed_xyz(const Eigen::Vector3d& angles);

}  // namespace sinew::studio
