// Which bone meshes a model gets (scene.hpp: load_bone_meshes).
#include <tinyxml2.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "scene.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/model/data.hpp"

namespace sinew::studio {

namespace {

namespace fs = std::filesystem;

// The name sinew's default model gives itself (models/default_arm.yaml).
constexpr const char* kDefaultModelName = "sinew default right arm";

Eigen::Vector3d triple(const tinyxml2::XMLElement* e, const Eigen::Vector3d& otherwise) {
  if (!e || !e->GetText()) return otherwise;
  std::istringstream in(e->GetText());
  Eigen::Vector3d v;
  return (in >> v.x() >> v.y() >> v.z()) ? v : otherwise;
}

void append(TriangleMesh& into, const TriangleMesh& part) {
  const auto offset = std::uint32_t(into.positions.size());
  into.positions.insert(into.positions.end(), part.positions.begin(), part.positions.end());
  into.normals.insert(into.normals.end(), part.normals.begin(), part.normals.end());
  for (std::uint32_t i : part.indices) into.indices.push_back(i + offset);
}

// The Mesh geometry of one OpenSim body, in the body frame: meshes attached to the body
// itself, and (OpenSim 4) meshes attached to PhysicalOffsetFrames of the body, placed by their
// translation and body-fixed XYZ orientation. Files are looked for next to the model and in
// its Geometry/ folder; those not found or not readable are skipped with a note.
TriangleMesh osim_body_geometry(const tinyxml2::XMLElement* body, const fs::path& dir) {
  TriangleMesh out;
  const auto add_meshes = [&](const tinyxml2::XMLElement* owner, const Eigen::Isometry3d& body_T_frame) {
    const auto* attached = owner->FirstChildElement("attached_geometry");
    for (auto* mesh = attached ? attached->FirstChildElement("Mesh") : nullptr; mesh; mesh = mesh->NextSiblingElement("Mesh")) {
      const auto* file = mesh->FirstChildElement("mesh_file");
      if (!file || !file->GetText()) continue;
      fs::path found;
      for (const fs::path& p : {dir / file->GetText(), dir / "Geometry" / file->GetText()})
        if (fs::exists(p)) { found = p; break; }
      if (found.empty()) continue;
      try {
        TriangleMesh part = read_geometry_file(found.string());
        const Eigen::Vector3d scale = triple(mesh->FirstChildElement("scale_factors"), Eigen::Vector3d::Ones());
        for (auto& p : part.positions) p = p.cwiseProduct(scale.cast<float>());
        transform_mesh(part, body_T_frame);
        append(out, part);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "sinew-studio: note: bone mesh skipped: %s\n", e.what());
      }
    }
  };
  add_meshes(body, Eigen::Isometry3d::Identity());
  const auto* components = body->FirstChildElement("components");
  for (auto* f = components ? components->FirstChildElement("PhysicalOffsetFrame") : nullptr; f;
       f = f->NextSiblingElement("PhysicalOffsetFrame")) {
    const auto* parent = f->FirstChildElement("socket_parent");
    if (parent && parent->GetText() && std::strcmp(parent->GetText(), "..") != 0) continue;  // not on this body
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = body_fixed_xyz(triple(f->FirstChildElement("orientation"), Eigen::Vector3d::Zero()));
    t.translation() = triple(f->FirstChildElement("translation"), Eigen::Vector3d::Zero());
    add_meshes(f, t);
  }
  return out;
}

}  // namespace

BoneMeshSet load_bone_meshes(const Model& model, const std::string& assets_dir) {
  BoneMeshSet set;
  set.body_mesh.assign(model.bodies.size(), -1);
  const fs::path source = model.source_file;
  if (source.extension() == ".osim") {
    tinyxml2::XMLDocument xml;
    if (xml.LoadFile(source.c_str()) == tinyxml2::XML_SUCCESS) {
      const auto* m = xml.FirstChildElement("OpenSimDocument") ? xml.FirstChildElement("OpenSimDocument")->FirstChildElement("Model") : nullptr;
      const auto* bodyset = m ? m->FirstChildElement("BodySet") : nullptr;
      const auto* objects = bodyset ? bodyset->FirstChildElement("objects") : nullptr;
      for (auto* b = objects ? objects->FirstChildElement("Body") : nullptr; b; b = b->NextSiblingElement("Body")) {
        const int index = model.body_index(b->Attribute("name") ? b->Attribute("name") : "");
        if (index < 0) continue;
        TriangleMesh mesh = osim_body_geometry(b, source.parent_path());
        if (mesh.positions.empty()) continue;
        set.body_mesh[index] = int(set.meshes.size());
        set.meshes.push_back(std::move(mesh));
      }
    }
  } else if (model.name == kDefaultModelName) {
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
      const fs::path p = fs::path(assets_dir) / "bones" / (model.bodies[b].name + ".mesh");
      if (!fs::exists(p)) continue;
      set.body_mesh[b] = int(set.meshes.size());
      set.meshes.push_back(read_mesh(p.string()));
    }
  }
  // The hand's palm, from the neutral posture (every coordinate at its default): the palm
  // faces the body's midline (-x, medial) and the thumb points forwards (-z).
  const int hand = model.body_index("hand");
  if (hand >= 0) {
    Data d = make_data(model);
    evaluate(model, d);
    const Mat3 hand_R_world = d.world_T_body[hand].rotation.transpose();
    set.palm_normal = hand_R_world * -Vec3::UnitX();
    set.thumb_side = hand_R_world * -Vec3::UnitZ();
  }
  return set;
}

}  // namespace sinew::studio
