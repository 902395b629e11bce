#include "sinew/model/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

#include "sinew/io/parse_number.hpp"
#include "sinew/io/text_file.hpp"
#include "sinew/model/near_names.hpp"

namespace sinew {

namespace {
// A frame's rotation must be orthonormal to this tolerance (docs/model_file.md).
constexpr double kOrthonormalTolerance = 1e-6;

std::string child_field(const std::string& field, const std::string& key) {
  return field.empty() ? key : field + "." + key;
}
}  // namespace

namespace {
// Where a second YAML document starts in `text`: the offset just after the first document's
// end marker ('...' , or a '---' after the first document's content), or npos. Document
// markers are lines that begin with '---' or '...' followed by a space, a tab or the line's
// end (YAML 1.2 §9.1; they cannot occur inside any content). yaml-cpp's LoadAll, which would
// find the documents itself, loops forever on some malformed input (found by fuzz_problem).
size_t second_document(std::string_view text, int& line) {
  bool content = false;
  line = 1;
  for (size_t at = 0; at < text.size(); ++line) {
    const size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view l = text.substr(at, end - at);
    const bool marker = (l.starts_with("---") || l.starts_with("...")) &&
                        (l.size() == 3 || l[3] == ' ' || l[3] == '\t' || l[3] == '\r');
    if (marker && (l[0] == '.' || content)) return l[0] == '.' ? end : at;
    const size_t first = l.find_first_not_of(" \t\r");
    if (!marker && first != std::string_view::npos && l[first] != '#' && !(first == 0 && l[0] == '%')) content = true;
    at = end + 1;
  }
  return std::string_view::npos;
}
}  // namespace

YAML::Node YamlReader::parse(const std::string& text, const std::string& what) const {
  const std::string_view body = without_byte_order_mark(text);
  YAML::Node root;
  try {
    root = body.size() == text.size() ? YAML::Load(text) : YAML::Load(std::string(body));
  } catch (const YAML::Exception& e) {
    throw InputError(file_, e.mark.line + 1, "", "not valid " + what + ": " + e.msg);
  }
  int line = 0;  // of the second document's marker; the rest is parsed from that line on
  const size_t second = second_document(body, line);
  if (second == std::string_view::npos) {
    refuse_duplicate_keys(root);
    return root;
  }
  YAML::Node rest;
  try {
    rest = YAML::Load(std::string(body.substr(second)));
  } catch (const YAML::Exception& e) {
    throw InputError(file_, line + e.mark.line, "", "not valid " + what + ": " + e.msg);
  }
  if (!rest.IsNull())
    throw InputError(file_, line, "", "a second document (after '---' or '...'): the file must hold one, "
                                      "whose fields would otherwise be ignored");
  refuse_duplicate_keys(root);
  return root;
}

void YamlReader::refuse_duplicate_keys(const YAML::Node& root) const {
  // Depth-first over every map and list (yaml-cpp bounds the depth at parse time). Aliases
  // share their anchor's node, so each collection is visited once, keyed by its position.
  std::set<int> visited;
  struct Item {
    YAML::Node node;
    std::string field;
  };
  std::vector<Item> stack{{root, ""}};
  while (!stack.empty()) {
    const Item item = std::move(stack.back());
    stack.pop_back();
    const YAML::Node& node = item.node;
    if (!node.IsMap() && !node.IsSequence()) continue;
    if (!visited.insert(node.Mark().pos).second) continue;
    if (node.IsSequence()) {
      for (size_t i = 0; i < node.size(); ++i) stack.push_back({node[i], item.field + "[" + std::to_string(i) + "]"});
      continue;
    }
    std::unordered_map<std::string, int> first_line;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) continue;
      const std::string& key = kv.first.Scalar();
      const auto [at, fresh] = first_line.emplace(key, kv.first.Mark().line + 1);
      if (!fresh)
        fail(kv.first, child_field(item.field, key),
             "key given twice (first on line " + std::to_string(at->second) + "): only one may be kept, so say it once");
      stack.push_back({kv.second, child_field(item.field, key)});
    }
  }
}

void YamlReader::fail(const YAML::Node& at, const std::string& field, const std::string& message) const {
  const int line = at.IsDefined() ? at.Mark().line + 1 : 0;
  throw InputError(file_, line, field, message);
}

YAML::Node YamlReader::require(const YAML::Node& node, const std::string& key, const std::string& field) const {
  expect_map(node, field);
  YAML::Node child = node[key];
  if (!child.IsDefined() || child.IsNull()) fail(node, child_field(field, key), "missing");
  return child;
}

void YamlReader::allow_only(const YAML::Node& node, std::initializer_list<const char*> keys,
                            const std::string& field) const {
  expect_map(node, field);
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    bool known = false;
    for (const char* v : keys) known = known || key == v;
    if (!known) fail(kv.first, child_field(field, key), "unknown field" + suggest(key, {keys.begin(), keys.end()}));
  }
}

void YamlReader::expect_map(const YAML::Node& node, const std::string& field) const {
  if (!node.IsMap()) fail(node, field, "expected a map of fields");
}

void YamlReader::expect_sequence(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence()) fail(node, field, "expected a list");
}

std::string YamlReader::text(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) fail(node, field, "expected a name or word");
  return node.as<std::string>();
}

double YamlReader::number(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) fail(node, field, "expected a number");
  std::string why;
  const std::optional<double> v = parse_finite_number(node.Scalar(), &why);
  if (!v) fail(node, field, why);
  return *v;
}

double YamlReader::positive(const YAML::Node& node, const std::string& field) const {
  const double v = number(node, field);
  if (!(v > 0.0)) fail(node, field, "must be positive, got " + node.as<std::string>());
  return v;
}

double YamlReader::number(const YAML::Node& node, const std::string& field, double scale,
                          const limits::Bounds& bounds) const {
  const double v = number(node, field) * scale;
  const std::string problem = limits::check(v, bounds);
  if (!problem.empty()) fail(node, field, problem + " (docs/model_file.md, Limits)");
  return v;
}

Vec3 YamlReader::vec3(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence() || node.size() != 3) fail(node, field, "expected a list of 3 numbers [x, y, z]");
  return {number(node[0], field + "[0]"), number(node[1], field + "[1]"), number(node[2], field + "[2]")};
}

Vec3 YamlReader::vec3(const YAML::Node& node, const std::string& field, double scale,
                      const limits::Bounds& bounds) const {
  if (!node.IsSequence() || node.size() != 3) fail(node, field, "expected a list of 3 numbers [x, y, z]");
  Vec3 v;
  for (int k = 0; k < 3; ++k) v[k] = number(node[k], field + "[" + std::to_string(k) + "]", scale, bounds);
  return v;
}

Mat3 YamlReader::rotation(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence() || node.size() != 3) fail(node, field, "expected 3 rows of 3 numbers");
  Mat3 r;
  for (int i = 0; i < 3; ++i) r.row(i) = vec3(node[i], field + "[" + std::to_string(i) + "]").transpose();
  const double error = (r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (!(error <= kOrthonormalTolerance))  // also refuses entries whose products overflow (NaN)
    fail(node, field, "not orthonormal (|RᵀR − I| = " + std::to_string(error) + ", tolerance 1e-6)");
  if (r.determinant() < 0.0) fail(node, field, "left-handed (determinant −1): axes must be right-handed");
  return r;
}

std::vector<std::string> YamlReader::names(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence() || node.size() == 0) fail(node, field, "a non-empty list of names expected");
  std::vector<std::string> out;
  std::unordered_map<std::string, size_t> seen;
  for (size_t i = 0; i < node.size(); ++i) {
    const std::string name = text(node[i], field + "[" + std::to_string(i) + "]");
    const auto [at, fresh] = seen.emplace(name, i);
    if (!fresh)
      fail(node[i], field + "[" + std::to_string(i) + "]",
           "'" + name + "' appears twice (also " + field + "[" + std::to_string(at->second) + "]): names must be distinct");
    out.push_back(name);
  }
  return out;
}

}  // namespace sinew
