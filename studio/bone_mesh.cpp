#include "bone_mesh.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <iterator>
#include <map>
#include <sstream>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <Eigen/SVD>

namespace sinew::studio {

namespace {

constexpr char kMagic[8] = {'S', 'N', 'W', 'M', 'E', 'S', 'H', '1'};
constexpr float kPositionLevels = 65535.0f;
constexpr float kNormalLevels = 127.0f;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

// The numbers of a DataArray's text, checked against the count the file declares.
std::vector<double> numbers(const tinyxml2::XMLElement* array, const std::string& path, const char* what) {
  if (!array) fail(path, std::string("no ") + what + " DataArray");
  const char* format = array->Attribute("format");
  if (format && std::strcmp(format, "ascii") != 0)
    fail(path, std::string(what) + " (line " + std::to_string(array->GetLineNum()) + "): format \"" + format +
                   "\"; only ascii DataArrays are read");
  std::vector<double> out;
  const char* s = array->GetText();
  while (s && *s) {
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    if (end == s) {
      while (*s == ' ' || *s == '\n' || *s == '\t' || *s == '\r') ++s;
      if (*s) fail(path, std::string(what) + " (line " + std::to_string(array->GetLineNum()) + "): not a number near \"" +
                             std::string(s, std::min<std::size_t>(std::strlen(s), 12)) + "\"");
      break;
    }
    out.push_back(v);
    s = end;
  }
  return out;
}

const tinyxml2::XMLElement* named_array(const tinyxml2::XMLElement* parent, const char* name) {
  for (auto* a = parent ? parent->FirstChildElement("DataArray") : nullptr; a; a = a->NextSiblingElement("DataArray"))
    if (const char* n = a->Attribute("Name"); n && std::strcmp(n, name) == 0) return a;
  return nullptr;
}

// Area-weighted vertex normals from the triangles.
void compute_normals(TriangleMesh& m) {
  m.normals.assign(m.positions.size(), Eigen::Vector3f::Zero());
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const auto &a = m.positions[m.indices[t]], &b = m.positions[m.indices[t + 1]], &c = m.positions[m.indices[t + 2]];
    const Eigen::Vector3f n = (b - a).cross(c - a);
    for (int k = 0; k < 3; ++k) m.normals[m.indices[t + k]] += n;
  }
  for (auto& n : m.normals) n = n.norm() > 0 ? n.normalized() : Eigen::Vector3f::UnitY();
}

template <class T>
void put(std::ofstream& out, const T& v) { out.write(reinterpret_cast<const char*>(&v), sizeof v); }
template <class T>
void get(std::ifstream& in, T& v, const std::string& path) {
  if (!in.read(reinterpret_cast<char*>(&v), sizeof v)) fail(path, "truncated");
}

}  // namespace

Eigen::AlignedBox3f TriangleMesh::bounds() const {
  Eigen::AlignedBox3f b;
  for (const auto& p : positions) b.extend(p);
  return b;
}

TriangleMesh read_vtp(const std::string& path) {
  tinyxml2::XMLDocument xml;
  if (xml.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) fail(path, std::string("cannot read: ") + xml.ErrorStr());
  const auto* root = xml.FirstChildElement("VTKFile");
  if (!root || !root->Attribute("type", "PolyData")) fail(path, "not a VTK PolyData file");
  const auto* piece = root->FirstChildElement("PolyData") ? root->FirstChildElement("PolyData")->FirstChildElement("Piece") : nullptr;
  if (!piece) fail(path, "no PolyData/Piece element");
  const std::int64_t n_points = piece->Int64Attribute("NumberOfPoints", -1);
  const std::int64_t n_polys = piece->Int64Attribute("NumberOfPolys", 0);
  if (n_points < 0) fail(path, "Piece (line " + std::to_string(piece->GetLineNum()) + ") has no NumberOfPoints");

  TriangleMesh m;
  const auto* points = piece->FirstChildElement("Points");
  const std::vector<double> p = numbers(points ? points->FirstChildElement("DataArray") : nullptr, path, "Points");
  if (std::int64_t(p.size()) != 3 * n_points)
    fail(path, "Points: " + std::to_string(p.size()) + " numbers for " + std::to_string(n_points) + " points");
  for (std::size_t i = 0; i < p.size(); i += 3) m.positions.emplace_back(float(p[i]), float(p[i + 1]), float(p[i + 2]));

  const auto* polys = piece->FirstChildElement("Polys");
  const std::vector<double> conn = numbers(named_array(polys, "connectivity"), path, "Polys connectivity");
  const std::vector<double> offsets = numbers(named_array(polys, "offsets"), path, "Polys offsets");
  if (std::int64_t(offsets.size()) != n_polys)
    fail(path, "Polys: " + std::to_string(offsets.size()) + " offsets for " + std::to_string(n_polys) + " polygons");
  std::size_t begin = 0;
  for (double off : offsets) {
    const std::size_t end = std::size_t(off);
    if (end > conn.size() || end < begin + 3) fail(path, "Polys: offset " + std::to_string(end) + " out of order or range");
    for (std::size_t k = begin; k < end; ++k)
      if (conn[k] < 0 || conn[k] >= double(n_points)) fail(path, "Polys: vertex index " + std::to_string(conn[k]) + " out of range");
    for (std::size_t k = begin + 1; k + 1 < end; ++k)  // a fan from the polygon's first vertex
      m.indices.insert(m.indices.end(), {std::uint32_t(conn[begin]), std::uint32_t(conn[k]), std::uint32_t(conn[k + 1])});
    begin = end;
  }

  const auto* normals = named_array(piece->FirstChildElement("PointData"), "Normals");
  if (normals) {
    const std::vector<double> n = numbers(normals, path, "Normals");
    if (n.size() != p.size()) fail(path, "Normals: " + std::to_string(n.size()) + " numbers for " + std::to_string(n_points) + " points");
    for (std::size_t i = 0; i < n.size(); i += 3)
      m.normals.push_back(Eigen::Vector3f(float(n[i]), float(n[i + 1]), float(n[i + 2])).normalized());
  } else {
    compute_normals(m);
  }
  return m;
}

TriangleMesh read_obj(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot open");
  TriangleMesh m;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      Eigen::Vector3f p;
      if (!(ls >> p.x() >> p.y() >> p.z())) fail(path, "line " + std::to_string(number) + ": v needs x y z");
      m.positions.push_back(p);
    } else if (tag == "f") {
      std::vector<std::uint32_t> corners;
      for (std::string c; ls >> c;) {  // "i", "i/t", "i//n" or "i/t/n"; negative: from the end
        const long i = std::strtol(c.c_str(), nullptr, 10);
        const long index = i < 0 ? long(m.positions.size()) + i : i - 1;
        if (i == 0 || index < 0 || index >= long(m.positions.size()))
          fail(path, "line " + std::to_string(number) + ": vertex " + c + " out of range");
        corners.push_back(std::uint32_t(index));
      }
      if (corners.size() < 3) fail(path, "line " + std::to_string(number) + ": a face needs 3 vertices");
      for (std::size_t k = 1; k + 1 < corners.size(); ++k) m.indices.insert(m.indices.end(), {corners[0], corners[k], corners[k + 1]});
    }
  }
  compute_normals(m);
  return m;
}

TriangleMesh read_stl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<Eigen::Vector3f> corners;
  std::uint32_t count = 0;
  if (bytes.size() >= 84) std::memcpy(&count, bytes.data() + 80, 4);
  if (bytes.size() >= 84 && bytes.size() == 84 + std::size_t(count) * 50) {  // binary
    for (std::uint32_t t = 0; t < count; ++t)
      for (int k = 0; k < 3; ++k) {
        float p[3];
        std::memcpy(p, bytes.data() + 84 + std::size_t(t) * 50 + 12 + k * 12, 12);
        corners.emplace_back(p[0], p[1], p[2]);
      }
  } else if (bytes.compare(0, 5, "solid") == 0) {  // ASCII: every "vertex x y z"
    std::istringstream ls(bytes);
    for (std::string word; ls >> word;)
      if (word == "vertex") {
        Eigen::Vector3f p;
        if (!(ls >> p.x() >> p.y() >> p.z())) fail(path, "a vertex needs x y z");
        corners.push_back(p);
      }
    if (corners.size() % 3 != 0) fail(path, std::to_string(corners.size()) + " vertices do not make whole triangles");
  } else {
    fail(path, "neither binary STL (size 84 + 50 per triangle) nor ASCII STL (\"solid\")");
  }
  // STL repeats each corner per triangle: merge equal positions so normals are shared.
  TriangleMesh m;
  std::map<std::array<float, 3>, std::uint32_t> seen;
  for (const auto& p : corners) {
    const auto [it, added] = seen.try_emplace({p.x(), p.y(), p.z()}, std::uint32_t(m.positions.size()));
    if (added) m.positions.push_back(p);
    m.indices.push_back(it->second);
  }
  compute_normals(m);
  return m;
}

TriangleMesh read_geometry_file(const std::string& path) {
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".vtp") return read_vtp(path);
  if (ext == ".obj") return read_obj(path);
  if (ext == ".stl") return read_stl(path);
  fail(path, "not a .vtp, .obj or .stl file");
}

Eigen::Vector3f quantisation_step(const Eigen::AlignedBox3f& b) { return b.sizes() / (2 * kPositionLevels); }

void write_mesh(const std::string& path, const TriangleMesh& m) {
  std::ofstream out(path, std::ios::binary);
  if (!out) fail(path, "cannot write");
  out.write(kMagic, sizeof kMagic);
  put(out, std::uint32_t(m.positions.size()));
  put(out, std::uint32_t(m.indices.size()));
  const Eigen::AlignedBox3f b = m.bounds();
  for (int k = 0; k < 3; ++k) put(out, b.min()[k]);
  for (int k = 0; k < 3; ++k) put(out, b.max()[k]);
  const Eigen::Vector3f size = b.sizes().cwiseMax(1e-9f);
  for (const auto& p : m.positions)
    for (int k = 0; k < 3; ++k) put(out, std::uint16_t(std::lround((p[k] - b.min()[k]) / size[k] * kPositionLevels)));
  for (const auto& n : m.normals)
    for (int k = 0; k < 3; ++k) put(out, std::int8_t(std::lround(std::clamp(n[k], -1.0f, 1.0f) * kNormalLevels)));
  const bool wide = m.positions.size() > 65536;
  for (std::uint32_t i : m.indices) wide ? put(out, i) : put(out, std::uint16_t(i));
  if (!out) fail(path, "write failed");
}

TriangleMesh read_mesh(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open");
  char magic[8];
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0) fail(path, "not a sinew .mesh file");
  std::uint32_t nv = 0, ni = 0;
  get(in, nv, path);
  get(in, ni, path);
  if (ni % 3 != 0) fail(path, "index count " + std::to_string(ni) + " is not a multiple of 3");
  float lo[3], hi[3];
  for (float& v : lo) get(in, v, path);
  for (float& v : hi) get(in, v, path);
  TriangleMesh m;
  m.positions.resize(nv);
  m.normals.resize(nv);
  for (auto& p : m.positions)
    for (int k = 0; k < 3; ++k) {
      std::uint16_t q;
      get(in, q, path);
      p[k] = lo[k] + q / kPositionLevels * (hi[k] - lo[k]);
    }
  for (auto& n : m.normals) {
    for (int k = 0; k < 3; ++k) {
      std::int8_t q;
      get(in, q, path);
      n[k] = q / kNormalLevels;
    }
    n = n.norm() > 0 ? n.normalized() : Eigen::Vector3f::UnitY();
  }
  m.indices.resize(ni);
  for (auto& i : m.indices) {
    if (nv > 65536) {
      get(in, i, path);
    } else {
      std::uint16_t s;
      get(in, s, path);
      i = s;
    }
    if (i >= nv) fail(path, "vertex index " + std::to_string(i) + " out of range");
  }
  return m;
}

void transform_mesh(TriangleMesh& m, const Eigen::Isometry3d& t) {
  const Eigen::Isometry3f tf = t.cast<float>();
  for (auto& p : m.positions) p = tf * p;
  for (auto& n : m.normals) n = tf.linear() * n;
}

Eigen::Isometry3d fit_rigid_transform(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  if (a.size() != b.size() || a.size() < 3) throw std::invalid_argument("fit_rigid_transform: needs 3 or more point pairs");
  Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < a.size(); ++i) ca += a[i], cb += b[i];
  ca /= double(a.size());
  cb /= double(b.size());
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < a.size(); ++i) h += (a[i] - ca) * (b[i] - cb).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) d(2, 2) = -1;  // no reflections
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = svd.matrixV() * d * svd.matrixU().transpose();
  t.translation() = cb - t.linear() * ca;
  return t;
}

Eigen::Matrix3d body_fixed_xyz(const Eigen::Vector3d& r) {
  return (Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ())).toRotationMatrix();
}

}  // namespace sinew::studio
