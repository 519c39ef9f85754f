#include "sim/model/yaml_keys.hpp"

#include <map>
#include <set>
#include <utility>

namespace aerowrench::sim {
namespace {

// Where a node starts, 1-based; (0, 0) for a node without a mark.
std::pair<int, int> position(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {0, 0};
  return {mark.line + 1, mark.column + 1};
}

const char* kind_of(const YAML::Node& node) {
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "null";
}

std::string joined(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// "first given at line 3, again at line 7"; with the columns when both are on one line.
std::string both_places(std::pair<int, int> first, std::pair<int, int> again) {
  if (first.first != again.first) {
    return "first given at line " + std::to_string(first.first) + ", again at line " +
           std::to_string(again.first);
  }
  return "first given at line " + std::to_string(first.first) + " column " +
         std::to_string(first.second) + ", again at column " + std::to_string(again.second);
}

class KeyWalker {
 public:
  std::optional<YamlKeyProblem> problem;

  void visit(const YAML::Node& node, const std::string& path) {
    if (problem || !(node.IsMap() || node.IsSequence())) return;
    // An alias shares its anchor's node (and mark): each container is walked once, so that
    // nested aliases cannot make the walk exponential.
    const std::pair<int, int> at = position(node);
    if (at.first > 0 && !visited_.insert(at).second) return;
    if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size() && !problem; ++i) {
        visit(node[i], path + "[" + std::to_string(i) + "]");
      }
      return;
    }
    visit_mapping(node, path);
  }

 private:
  void visit_mapping(const YAML::Node& node, const std::string& path) {
    std::map<std::string, std::pair<int, int>> first_at;
    for (const auto& entry : node) {
      const auto [line, column] = position(entry.first);
      if (!entry.first.IsScalar()) {
        problem = YamlKeyProblem{path, line, column,
                                 std::string("a mapping key is ") + kind_of(entry.first) +
                                     ": expected a name (a plain scalar key)"};
        return;
      }
      const std::string key = entry.first.Scalar();
      const auto [it, inserted] = first_at.emplace(key, std::pair{line, column});
      if (!inserted) {
        problem = YamlKeyProblem{
            joined(path, key), line, column,
            "duplicate key: " + both_places(it->second, {line, column}) + ": give each key once"};
        return;
      }
      visit(entry.second, joined(path, key));
      if (problem) return;
    }
  }

  std::set<std::pair<int, int>> visited_;
};

}  // namespace

std::optional<YamlKeyProblem> find_key_problem(const YAML::Node& root) {
  KeyWalker walker;
  walker.visit(root, "");
  return walker.problem;
}

}  // namespace aerowrench::sim
