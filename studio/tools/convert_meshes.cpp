// sinew-mesh-convert: turns the DAS4 bone meshes (.vtp) into the studio's compact .mesh files,
// placed in the body frames of sinew's default model by a rigid fit of anatomical landmarks
// (studio/assets/bones/placement.yaml says which). Prints the fit and its residuals in mm.
//
//   sinew-mesh-convert PLACEMENT.yaml --vtp-dir DIR --out-dir DIR
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <yaml-cpp/yaml.h>

#include "bone_mesh.hpp"

namespace {

using sinew::studio::TriangleMesh;
constexpr double kAxisLandmarkLength = 0.05;  // m: where along an axis its second point goes

Eigen::Vector3d vec(const YAML::Node& n, const std::string& where) {
  if (!n || !n.IsSequence() || n.size() != 3)
    throw std::runtime_error(where + " (line " + std::to_string(n.Mark().line + 1) + "): expected [x, y, z]");
  return {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()};
}

struct Landmark {
  std::string name;
  Eigen::Vector3d das4, sinew;
};

// The mesh's end along a direction: the mean of the vertices within 2 mm of the farthest one.
Eigen::Vector3d extreme(const TriangleMesh& mesh, const Eigen::Vector3d& direction) {
  constexpr double kBand = 0.002;  // m
  const Eigen::Vector3d d = direction.normalized();
  double far = -INFINITY;
  for (const auto& p : mesh.positions) far = std::max(far, d.dot(p.cast<double>()));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& p : mesh.positions)
    if (d.dot(p.cast<double>()) > far - kBand) sum += p.cast<double>(), ++n;
  return sum / n;
}

// `mesh` is in the DAS4 body frame (its geometry frame applied).
std::vector<Landmark> landmarks(const YAML::Node& list, const TriangleMesh& mesh, const std::string& where) {
  std::vector<Landmark> out;
  for (const auto& l : list) {
    const std::string name = l["name"].as<std::string>();
    if (l["axis"]) {
      const auto a = l["axis"];
      for (const char* side : {"das4", "sinew"})
        if (!a[side] || a[side].size() != 2) throw std::runtime_error(where + ": " + name + ": axis." + side + " needs [point, direction]");
      const double length = a["length"] ? a["length"].as<double>() : kAxisLandmarkLength;
      const Eigen::Vector3d pd = vec(a["das4"][0], where), dd = vec(a["das4"][1], where).normalized();
      const Eigen::Vector3d ps = vec(a["sinew"][0], where), ds = vec(a["sinew"][1], where).normalized();
      char label[160];
      std::snprintf(label, sizeof label, "%s (%+.0f cm)", name.c_str(), length * 100);
      out.push_back({label, pd + length * dd, ps + length * ds});
    } else if (l["das4_extreme"]) {
      out.push_back({name + " (mesh end)", extreme(mesh, vec(l["das4_extreme"], where + ": " + name)), vec(l["sinew"], where + ": " + name + ".sinew")});
    } else {
      out.push_back({name, vec(l["das4"], where + ": " + name + ".das4"), vec(l["sinew"], where + ": " + name + ".sinew")});
    }
  }
  return out;
}

// Two landmarks: the least turn taking a0→a1 onto b0→b1, a stretch along that line by the
// ratio of their lengths, and the shift putting a0 on b0.
Eigen::Affine3d stretch_between(const Landmark& p, const Landmark& q) {
  const Eigen::Vector3d da = q.das4 - p.das4, db = q.sinew - p.sinew;
  const Eigen::Matrix3d turn = Eigen::Quaterniond::FromTwoVectors(da, db).toRotationMatrix();
  const Eigen::Vector3d u = db.normalized();
  const Eigen::Matrix3d stretch = Eigen::Matrix3d::Identity() + (db.norm() / da.norm() - 1) * u * u.transpose();
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.linear() = stretch * turn;
  t.translation() = p.sinew - t.linear() * p.das4;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  std::string placement_file, vtp_dir, out_dir;
  CLI::App cli{"sinew-mesh-convert: DAS4 bone meshes (.vtp) to placed sinew .mesh files"};
  cli.add_option("placement", placement_file, "Placement file (studio/assets/bones/placement.yaml)")->required();
  cli.add_option("--vtp-dir", vtp_dir, "Folder of the DAS4 .vtp files")->required();
  cli.add_option("--out-dir", out_dir, "Folder the .mesh files are written to")->required();
  CLI11_PARSE(cli, argc, argv);
  try {
    const YAML::Node root = YAML::LoadFile(placement_file);
    for (const auto& bone : root["bones"]) {
      const std::string body = bone["body"].as<std::string>(), where = placement_file + ": " + body;
      TriangleMesh mesh = sinew::studio::read_vtp((std::filesystem::path(vtp_dir) / bone["vtp"].as<std::string>()).string());
      const std::size_t vtp_vertices = mesh.positions.size();
      Eigen::Isometry3d body_T_mesh = Eigen::Isometry3d::Identity();
      body_T_mesh.linear() = sinew::studio::body_fixed_xyz(vec(bone["geometry_frame"]["orientation"], where));
      body_T_mesh.translation() = vec(bone["geometry_frame"]["translation"], where);
      sinew::studio::transform_mesh(mesh, body_T_mesh);  // now in the DAS4 body frame

      const std::vector<Landmark> marks = landmarks(bone["landmarks"], mesh, where);
      std::vector<Eigen::Vector3d> a, b;
      for (const auto& m : marks) a.push_back(m.das4), b.push_back(m.sinew);
      Eigen::Affine3d sinew_T_das4 = Eigen::Affine3d::Identity();
      const bool stretch = bone["stretch"] && bone["stretch"].as<bool>();
      if (stretch) {
        if (marks.size() != 2) throw std::runtime_error(where + ": stretch needs exactly two landmarks");
        sinew_T_das4 = stretch_between(marks[0], marks[1]);
      } else if (marks.size() >= 3) {
        sinew_T_das4 = sinew::studio::fit_rigid_transform(a, b);
      } else {  // too few points to fix a rotation: the frames' axes agree by construction
        Eigen::Vector3d shift = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < a.size(); ++i) shift += b[i] - a[i];
        sinew_T_das4.translation() = shift / double(std::max<std::size_t>(a.size(), 1));
      }
      const Eigen::Matrix3d rotation = stretch ? Eigen::Matrix3d(Eigen::Quaterniond::FromTwoVectors(a[1] - a[0], b[1] - b[0]))
                                               : Eigen::Matrix3d(sinew_T_das4.linear());
      const Eigen::AngleAxisd turn(rotation);
      std::printf("%-9s %s, %zu vertices, %zu triangles: DAS4 -> sinew: %.2f deg about [%.3f %.3f %.3f], shift [%.1f %.1f %.1f] mm",
                  body.c_str(), bone["vtp"].as<std::string>().c_str(), vtp_vertices, mesh.triangle_count(),
                  turn.angle() * 180 / M_PI, turn.axis().x(), turn.axis().y(), turn.axis().z(),
                  1e3 * sinew_T_das4.translation().x(), 1e3 * sinew_T_das4.translation().y(), 1e3 * sinew_T_das4.translation().z());
      if (stretch) std::printf(", stretched x%.3f along %s to %s", (b[1] - b[0]).norm() / (a[1] - a[0]).norm(), marks[0].name.c_str(), marks[1].name.c_str());
      std::printf("\n");
      for (const auto& m : marks)
        std::printf("          %-40s before %5.1f mm, after %5.1f mm\n", m.name.c_str(), 1e3 * (m.das4 - m.sinew).norm(),
                    1e3 * (sinew_T_das4 * m.das4 - m.sinew).norm());
      // Positions through the affine map; normals through its inverse transpose.
      const Eigen::Matrix3f normal_map = sinew_T_das4.linear().inverse().transpose().cast<float>();
      for (auto& p : mesh.positions) p = (sinew_T_das4 * p.cast<double>()).cast<float>();
      for (auto& n : mesh.normals) n = (normal_map * n).normalized();
      // Triangles wound against their vertices' normals (a few in the ribcage and scapula) are
      // turned over, so that every face is counter-clockwise from outside and the app can cull
      // back faces (half the pixels of a closed bone).
      int flipped = 0;
      for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const auto &p0 = mesh.positions[mesh.indices[t]], &p1 = mesh.positions[mesh.indices[t + 1]], &p2 = mesh.positions[mesh.indices[t + 2]];
        const Eigen::Vector3f n = mesh.normals[mesh.indices[t]] + mesh.normals[mesh.indices[t + 1]] + mesh.normals[mesh.indices[t + 2]];
        if ((p1 - p0).cross(p2 - p0).dot(n) < 0) std::swap(mesh.indices[t + 1], mesh.indices[t + 2]), ++flipped;
      }
      if (flipped) std::printf("          %d triangles turned to face outwards\n", flipped);
      const std::string out = (std::filesystem::path(out_dir) / (body + ".mesh")).string();
      sinew::studio::write_mesh(out, mesh);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sinew-mesh-convert: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
