// Bone meshes and muscle tubes: the .mesh format keeps what the .vtp source holds (counts,
// bounds within the quantisation step, unit normals); the shipped bones are rigid images of
// their sources; a straight path gives a cylinder of the asked radius and length; a ray
// through a tube picks it, one beside it does not.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "bone_mesh.hpp"
#include "scene.hpp"
#include "tubes.hpp"
#include "sinew/model/load_model.hpp"

namespace sinew::studio {
namespace {

namespace fs = std::filesystem;

const fs::path kDas4Geometry = fs::path(SINEW_SHARED_DIR) / "reference/das4/Geometry";
const char* kBones[][2] = {{"thorax", "ground_ribs.vtp"}, {"clavicle", "rclavicle.vtp"}, {"scapula", "rscapula.vtp"},
                           {"humerus", "rhumerus.vtp"},   {"ulna", "rulna.vtp"},          {"radius", "rradius.vtp"}};

// The source's points and declared counts, read with a regex, independently of read_vtp.
struct VtpText {
  int points = 0, polys = 0;
  std::vector<Eigen::Vector3d> positions;
};
VtpText read_vtp_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  VtpText v;
  std::smatch m;
  if (std::regex_search(s, m, std::regex("NumberOfPoints=\"(\\d+)\"[^>]*NumberOfPolys=\"(\\d+)\"")))
    v.points = std::stoi(m[1]), v.polys = std::stoi(m[2]);
  const auto at = s.find("<Points>");
  const auto open = s.find('>', s.find("<DataArray", at)) + 1, close = s.find("</DataArray>", open);
  std::istringstream nums(s.substr(open, close - open));
  Eigen::Vector3d x;
  while (nums >> x.x() >> x.y() >> x.z()) v.positions.push_back(x);
  return v;
}

TEST(BoneMesh, FormatRoundTripKeepsTheVtpCountsBoundsAndNormals) {
  if (!fs::exists(kDas4Geometry)) GTEST_SKIP() << kDas4Geometry << " is absent";
  const fs::path out = fs::temp_directory_path() / ("sinew_mesh_test_" + std::to_string(::getpid()) + ".mesh");
  for (auto [body, file] : kBones) {
    const VtpText text = read_vtp_text(kDas4Geometry / file);
    ASSERT_GT(text.points, 0) << file;
    ASSERT_EQ(int(text.positions.size()), text.points) << file;
    const TriangleMesh vtp = read_vtp((kDas4Geometry / file).string());
    EXPECT_EQ(int(vtp.positions.size()), text.points) << file;
    EXPECT_EQ(int(vtp.triangle_count()), text.polys) << file << ": every polygon of these files is a triangle";
    write_mesh(out.string(), vtp);
    const TriangleMesh back = read_mesh(out.string());
    ASSERT_EQ(back.positions.size(), vtp.positions.size()) << file;
    EXPECT_EQ(back.indices, vtp.indices) << file;
    Eigen::AlignedBox3d source_bounds;
    for (const auto& p : text.positions) source_bounds.extend(p);
    const Eigen::Vector3d step = quantisation_step(back.bounds()).cast<double>();
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(back.bounds().min()[k], source_bounds.min()[k], 1e-6) << file;
      EXPECT_NEAR(back.bounds().max()[k], source_bounds.max()[k], 1e-6) << file;
    }
    for (std::size_t i = 0; i < back.positions.size(); ++i) {
      const Eigen::Vector3d d = (back.positions[i].cast<double>() - text.positions[i]).cwiseAbs();
      ASSERT_TRUE((d.array() <= step.array() + 1e-7).all()) << file << " vertex " << i << ": off by " << d.transpose();
      ASSERT_NEAR(back.normals[i].norm(), 1.0, 1e-6);
      // int8 normals: within about 1/127 per component, so within 1 degree or so
      ASSERT_GT(back.normals[i].dot(vtp.normals[i]), std::cos(1.5 * M_PI / 180)) << file << " vertex " << i;
    }
  }
  fs::remove(out);
}

TEST(BoneMesh, ShippedBonesAreRigidImagesOfTheirSources) {
  if (!fs::exists(kDas4Geometry)) GTEST_SKIP() << kDas4Geometry << " is absent";
  for (auto [body, file] : kBones) {
    const TriangleMesh shipped = read_mesh(std::string(SINEW_STUDIO_ASSETS) + "/bones/" + body + ".mesh");
    const TriangleMesh source = read_vtp((kDas4Geometry / file).string());
    ASSERT_EQ(shipped.positions.size(), source.positions.size()) << body;
    // The same triangles (the converter may turn a triangle over: its vertices, in any order).
    ASSERT_EQ(shipped.indices.size(), source.indices.size()) << body;
    for (std::size_t t = 0; t < source.indices.size(); t += 3) {
      std::array<std::uint32_t, 3> a{source.indices[t], source.indices[t + 1], source.indices[t + 2]};
      std::array<std::uint32_t, 3> b{shipped.indices[t], shipped.indices[t + 1], shipped.indices[t + 2]};
      std::sort(a.begin(), a.end()), std::sort(b.begin(), b.end());
      ASSERT_EQ(a, b) << body << " triangle " << t / 3;
    }
    // Edge lengths survive a rigid map (the clavicle is also stretched along its length: its
    // edges may only grow, by at most its stretch of 1.33).
    const bool stretched = std::string(body) == "clavicle";
    for (std::size_t t = 0; t < source.indices.size(); t += 3) {
      const auto a = source.indices[t], b = source.indices[t + 1];
      const double ls = (source.positions[a] - source.positions[b]).norm(), lm = (shipped.positions[a] - shipped.positions[b]).norm();
      if (stretched) {
        ASSERT_GT(lm, ls - 2e-5) << body;
        ASSERT_LT(lm, 1.33 * ls + 2e-5) << body;
      } else {
        ASSERT_NEAR(lm, ls, 2e-5) << body << " triangle " << t / 3;  // quantisation of both ends
      }
    }
  }
}

TEST(BoneMesh, BadFilesAreReportedWithTheirName) {
  const fs::path p = fs::temp_directory_path() / ("sinew_bad_" + std::to_string(::getpid()) + ".vtp");
  std::ofstream(p) << "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"2\" NumberOfPolys=\"0\">"
                      "<Points><DataArray format=\"ascii\">0 0 0 1 1</DataArray></Points></Piece></PolyData></VTKFile>";
  try {
    read_vtp(p.string());
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Points"), std::string::npos) << e.what();
  }
  std::ofstream(p) << "not a mesh";
  EXPECT_THROW(read_mesh(p.string()), std::runtime_error);
  fs::remove(p);
}

TEST(Tubes, AStraightPathIsACylinderOfTheRadiusAndLength) {
  const Vec3 a(0.1, -0.2, 0.05), b(0.13, -0.45, 0.09);
  const double r = 0.004;
  TubeBatch batch;
  append_tube(batch, {a, a + 0.3 * (b - a), b}, r, Eigen::Vector4f(1, 0, 0, 1), 7);
  ASSERT_EQ(batch.vertex_count(), std::size_t(3 * kTubeSides));
  EXPECT_EQ(batch.indices.size(), std::size_t(2 * kTubeSides * 6));
  const Vec3 u = (b - a).normalized();
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < batch.vertex_count(); ++i) {
    const float* v = &batch.vertices[i * kTubeVertexFloats];
    const Vec3 p(v[0], v[1], v[2]), n(v[3], v[4], v[5]);
    const Vec3 radial = (p - a) - u * u.dot(p - a);
    EXPECT_NEAR(radial.norm(), r, 1e-7);                  // on the cylinder
    EXPECT_NEAR(n.norm(), 1.0, 1e-6);                     // unit normals
    EXPECT_NEAR(n.dot(radial.normalized()), 1.0, 1e-6);   // pointing outwards
    lo = std::min(lo, u.dot(p - a)), hi = std::max(hi, u.dot(p - a));
    EXPECT_EQ(v[6], 1.0f);
  }
  EXPECT_NEAR(lo, 0, 1e-7);
  EXPECT_NEAR(hi, (b - a).norm(), 1e-7);
  // Triangles face outwards: their normal agrees with the radial direction at their centre.
  for (std::size_t t = 0; t < batch.indices.size(); t += 3) {
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) {
      const float* v = &batch.vertices[batch.indices[t + k] * kTubeVertexFloats];
      p[k] = Vec3(v[0], v[1], v[2]);
    }
    const Vec3 c = (p[0] + p[1] + p[2]) / 3, radial = (c - a) - u * u.dot(c - a);
    EXPECT_GT((p[1] - p[0]).cross(p[2] - p[0]).dot(radial), 0) << "triangle " << t / 3;
  }
  ASSERT_EQ(batch.segments.size(), 2u);
  EXPECT_EQ(batch.segments[0].line, 7);
}

TEST(Tubes, RadiusGrowsAsTheSquareRootOfPcsaWithinItsCaps) {
  const double r1 = tube_radius(1e-4), r4 = tube_radius(4e-4);  // 1 and 4 cm²
  EXPECT_NEAR(r4 / r1, 2.0, 1e-12);
  EXPECT_NEAR(r1, kTubeAreaScale * std::sqrt(1e-4 / M_PI), 1e-12);
  EXPECT_EQ(tube_radius(1.0), kMaxTubeRadius);
  EXPECT_EQ(tube_radius(0.0), kMinTubeRadius);
}

TEST(Tubes, ARayThroughATubePicksItAndOneBesideItDoesNot) {
  TubeBatch batch;
  const double r = 0.005;
  append_tube(batch, {Vec3(0, 0, 0), Vec3(0, -0.2, 0)}, r, Eigen::Vector4f::Ones(), 3);
  append_tube(batch, {Vec3(0.05, 0, 0.1), Vec3(0.05, -0.2, 0.1)}, r, Eigen::Vector4f::Ones(), 5);
  // From the front (-z) at mid-height, straight at line 3: hits its near surface.
  const Vec3 eye(0, -0.1, -1);
  TubeHit hit = pick_tube(batch.segments, eye, Vec3::UnitZ());
  EXPECT_EQ(hit.line, 3);
  EXPECT_NEAR(hit.distance, 1 - r, 1e-9);
  // Beside it by 2r: nothing; with a 3r tolerance for thin tubes, line 3.
  EXPECT_EQ(pick_tube(batch.segments, eye + Vec3(2 * r, 0, 0), Vec3::UnitZ()).line, -1);
  EXPECT_EQ(pick_tube(batch.segments, eye + Vec3(2 * r, 0, 0), Vec3::UnitZ(), 3 * r).line, 3);
  // Aimed at line 5 behind and to the side: 5. A ray through both axes: the nearer one, from
  // either side.
  EXPECT_EQ(pick_tube(batch.segments, Vec3(0.05, -0.1, -1), Vec3::UnitZ()).line, 5);
  EXPECT_EQ(pick_tube(batch.segments, Vec3(-0.05, -0.1, -0.1), Vec3(0.05, 0, 0.1)).line, 3);
  EXPECT_EQ(pick_tube(batch.segments, Vec3(0.1, -0.1, 0.2), Vec3(-0.05, 0, -0.1)).line, 5);
  // Past the ends (above the top point) is a miss; the ray starts in front, not behind.
  EXPECT_EQ(pick_tube(batch.segments, Vec3(0, 0.02, -1), Vec3::UnitZ()).line, -1);
  EXPECT_EQ(pick_tube(batch.segments, Vec3(0, -0.1, 1), Vec3::UnitZ()).line, -1);
}

}  // namespace
}  // namespace sinew::studio

namespace sinew::studio {
namespace {

// An .osim model gets the .vtp meshes its bodies name, from its Geometry/ folder, placed by
// their geometry frames: DAS4's thorax gets its ribs turned 1.57 rad about y (so the ribcage
// is wider, along x, than deep, along z) and the skull and spine files, absent here, skipped.
TEST(BoneMesh, AnOsimModelGetsItsOwnGeometryFiles) {
  const fs::path osim = fs::path(SINEW_SHARED_DIR) / "reference/das4/das4_v4.osim";
  if (!fs::exists(osim)) GTEST_SKIP() << osim << " is absent";
  const Model model = load_model(osim.string());
  const BoneMeshSet set = load_bone_meshes(model, SINEW_STUDIO_ASSETS);
  for (auto [body, file] : {std::pair{"clavicle_r", "rclavicle.vtp"}, {"scapula_r", "rscapula.vtp"}, {"humerus_r", "rhumerus.vtp"},
                            {"ulna_r", "rulna.vtp"}, {"radius_r", "rradius.vtp"}, {"thorax", "ground_ribs.vtp"}}) {
    const int b = model.body_index(body);
    ASSERT_TRUE(set.has(b)) << body;
    EXPECT_EQ(set.meshes[set.body_mesh[b]].positions.size(), read_vtp((kDas4Geometry / file).string()).positions.size()) << body;
  }
  const Eigen::Vector3f ribs = set.meshes[set.body_mesh[model.body_index("thorax")]].bounds().sizes();
  EXPECT_GT(ribs.x(), 1.3f * ribs.z()) << ribs.transpose();
  // A yaml model other than the default gets none: its frames are its own.
  Model renamed = load_default_model();
  renamed.name = "another arm";
  EXPECT_TRUE(load_bone_meshes(renamed, SINEW_STUDIO_ASSETS).meshes.empty());
}

}  // namespace
}  // namespace sinew::studio

namespace sinew::studio {
namespace {

// The colour of every vertex of the tube batch (RGBA).
std::vector<Eigen::Vector4f> tube_colours(const Scene& s) {
  std::vector<Eigen::Vector4f> c;
  for (std::size_t i = 0; i < s.tubes.vertex_count(); ++i) c.emplace_back(Eigen::Map<const Eigen::Vector4f>(&s.tubes.vertices[i * kTubeVertexFloats + 6]));
  return c;
}

// With one line shown, the scale of a signed colouring is that line's own value, so its tube
// is the colour of ±1; activations colour by the solution; a selected line is highlighted and
// thicker; a line's pieces carry its index for picking.
TEST(SceneTubes, ColourShowsTheChosenQuantityOfEachLine) {
  Document doc = make_document(load_default_model());
  const Model& m = doc.model;
  const int line = m.line_index("deltoid_lateral"), gh_z = m.coordinate_index("GH.z");
  doc.posture[gh_z] = 0.5;
  doc.loads.torque[gh_z] = 10;
  ++doc.version;
  evaluate_document(doc);
  ASSERT_EQ(doc.solve.status, SolveStatus::optimal);
  doc.settings.line_visible.assign(m.lines.size(), false);
  doc.settings.line_visible[line] = true;

  for (LineColouring c : {LineColouring::moment_arm, LineColouring::max_torque}) {
    const Scene s = build_scene(doc, {nullptr, c, gh_z, -1});
    const double v = (c == LineColouring::moment_arm ? doc.data.moment_arms : doc.data.max_torques)(gh_z, line);
    ASSERT_TRUE(s.values_known);
    EXPECT_NEAR(s.value_scale, std::abs(v), 1e-12);
    EXPECT_EQ(s.line_values[line], v);
    const auto colours = tube_colours(s);
    ASSERT_FALSE(colours.empty());
    for (const auto& col : colours) EXPECT_EQ(col, signed_colour(v > 0 ? 1 : -1));
  }
  const Scene a = build_scene(doc, {nullptr, LineColouring::activation, 0, -1});
  for (const auto& col : tube_colours(a)) EXPECT_EQ(col, activation_colour(doc.solve.activation[line]));
  for (const auto& seg : a.tubes.segments) EXPECT_EQ(seg.line, line);

  const Scene sel = build_scene(doc, {nullptr, LineColouring::activation, 0, line});
  for (const auto& col : tube_colours(sel)) EXPECT_EQ(col, kSelectedLineColour);
  ASSERT_FALSE(sel.tubes.segments.empty());
  EXPECT_GT(sel.tubes.segments[0].radius, a.tubes.segments[0].radius);
  // No solution: grey, not the colour of zero.
  doc.solve.status = SolveStatus::infeasible;
  for (const auto& col : tube_colours(build_scene(doc, {nullptr, LineColouring::activation, 0, -1}))) EXPECT_EQ(col, kUnsolvedLineColour);
}

}  // namespace
}  // namespace sinew::studio

namespace sinew::studio {
namespace {

// A unit cube as OBJ (quads, "i//n" corners) and a tetrahedron as binary and ASCII STL.
TEST(BoneMesh, ObjAndStlFilesAreRead) {
  const fs::path dir = fs::temp_directory_path() / ("sinew_geometry_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "cube.obj") << "# cube\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                     "f 1//1 4//1 3//1 2//1\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  const TriangleMesh cube = read_geometry_file((dir / "cube.obj").string());
  EXPECT_EQ(cube.positions.size(), 8u);
  EXPECT_EQ(cube.triangle_count(), 12u);
  EXPECT_TRUE(cube.bounds().isApprox(Eigen::AlignedBox3f(Eigen::Vector3f::Zero(), Eigen::Vector3f::Ones())));
  for (const auto& n : cube.normals) EXPECT_NEAR(n.norm(), 1.0, 1e-6);
  // The corner at the origin: its normal points out of the cube, along -(1,1,1).
  EXPECT_GT(cube.normals[0].dot(-Eigen::Vector3f::Ones().normalized()), 0.9f);

  const float tet[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  {
    std::ofstream bin(dir / "tet.stl", std::ios::binary);
    bin << std::string(80, ' ');
    const std::uint32_t n = 4;
    bin.write(reinterpret_cast<const char*>(&n), 4);
    for (auto& f : faces) {
      const float normal[3] = {0, 0, 0};
      bin.write(reinterpret_cast<const char*>(normal), 12);
      for (int k : f) bin.write(reinterpret_cast<const char*>(tet[k]), 12);
      bin.write("\0\0", 2);
    }
  }
  std::ofstream ascii(dir / "tet_ascii.STL");
  ascii << "solid tet\n";
  for (auto& f : faces) {
    ascii << " facet normal 0 0 0\n  outer loop\n";
    for (int k : f) ascii << "   vertex " << tet[k][0] << " " << tet[k][1] << " " << tet[k][2] << "\n";
    ascii << "  endloop\n endfacet\n";
  }
  ascii << "endsolid tet\n";
  ascii.close();
  for (const char* f : {"tet.stl", "tet_ascii.STL"}) {
    const TriangleMesh t = read_geometry_file((dir / f).string());
    EXPECT_EQ(t.positions.size(), 4u) << f;  // shared corners merged
    EXPECT_EQ(t.triangle_count(), 4u) << f;
    EXPECT_TRUE(t.bounds().isApprox(Eigen::AlignedBox3f(Eigen::Vector3f::Zero(), Eigen::Vector3f::Ones()))) << f;
  }
  EXPECT_THROW(read_geometry_file((dir / "cube.ply").string()), std::runtime_error);
  std::ofstream(dir / "bad.obj") << "v 0 0 0\nf 1 2 3\n";
  EXPECT_THROW(read_obj((dir / "bad.obj").string()), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sinew::studio
