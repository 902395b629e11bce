#pragma once
// Small helpers over yaml-cpp that turn every problem into an InputError naming the file,
// the line (YAML::Node::Mark) and the dotted field path, e.g. "joints.GH.reference.origin".
// Every YAML input (model, problem, scenario) is parsed by parse() and read through these, so
// all of them refuse the same things: a second document, a key given twice, an unknown field,
// a number that is not finite or beyond its bounds (input_limits.hpp).
#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "sinew/error.hpp"
#include "sinew/input_limits.hpp"
#include "sinew/math/spatial.hpp"

namespace sinew {

// The largest YAML file sinew reads, bytes (8 MiB: some 80 000 obstacles or 25 000 lines).
// yaml-cpp keeps some 78 bytes of node tree per byte of text (measured: 149 MB peak for a
// 1.9 MB model of 20 000 obstacles), so this bounds a load at some 650 MB; the default model
// is 36 kB.
inline constexpr std::size_t kLargestYamlFile = 8u << 20;

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  // Parses `text` (a UTF-8 byte-order mark is dropped) into one document; refuses invalid YAML,
  // more than one document (yaml-cpp would read the first and drop the rest) and a map holding
  // a key twice (yaml-cpp would keep the first and drop the other). `what` names the format in
  // messages ("YAML", "YAML/JSON").
  YAML::Node parse(const std::string& text, const std::string& what = "YAML") const;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& field, const std::string& message) const;

  // The child `key` of map `node`; fails naming `field.key` when absent.
  YAML::Node require(const YAML::Node& node, const std::string& key, const std::string& field) const;
  // Every key of `node` must be one of `keys` (catches misspelt fields).
  void allow_only(const YAML::Node& node, std::initializer_list<const char*> keys, const std::string& field) const;
  void expect_map(const YAML::Node& node, const std::string& field) const;
  void expect_sequence(const YAML::Node& node, const std::string& field) const;

  std::string text(const YAML::Node& node, const std::string& field) const;
  double number(const YAML::Node& node, const std::string& field) const;          // finite
  double positive(const YAML::Node& node, const std::string& field) const;        // > 0
  Vec3 vec3(const YAML::Node& node, const std::string& field) const;              // 3 finite numbers
  Mat3 rotation(const YAML::Node& node, const std::string& field) const;          // orthonormal, det +1
  // The number times `scale` (the file's unit in SI), which must lie within `bounds` (SI).
  double number(const YAML::Node& node, const std::string& field, double scale, const limits::Bounds& bounds) const;
  Vec3 vec3(const YAML::Node& node, const std::string& field, double scale, const limits::Bounds& bounds) const;
  // A non-empty list of distinct names.
  std::vector<std::string> names(const YAML::Node& node, const std::string& field) const;

 private:
  void refuse_duplicate_keys(const YAML::Node& root) const;
  std::string file_;
};

}  // namespace sinew
