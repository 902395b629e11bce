#pragma once
// Names of one kind of model element (bodies, joints, obstacles, muscles, lines) to their
// index, so that a loader resolves every reference in constant time: loading stays linear in
// the size of the model (a list scan per reference made a 20 000-obstacle model take seconds).
#include <string>
#include <unordered_map>
#include <vector>

namespace sinew {

class NameIndex {
 public:
  // Gives `name` the next index; false (and no change) when it is already taken.
  bool add(const std::string& name) {
    if (!index_.emplace(name, static_cast<int>(names_.size())).second) return false;
    names_.push_back(name);
    return true;
  }
  int find(const std::string& name) const {  // -1 if absent
    const auto it = index_.find(name);
    return it == index_.end() ? -1 : it->second;
  }
  const std::vector<std::string>& names() const { return names_; }  // in index order, for suggestions

 private:
  std::unordered_map<std::string, int> index_;
  std::vector<std::string> names_;
};

}  // namespace sinew
