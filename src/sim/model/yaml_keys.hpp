#pragma once
// Mapping keys that yaml-cpp accepts but no reader of the project can use: a key that is not a
// name (`? [a, b]: 1`, whose conversion to a string throws) and a key given twice in one mapping
// (yaml-cpp keeps both pairs and a lookup finds the first, so the second is silently ignored).
// The scenario, sweep and vehicle readers check a document with find_key_problem() as soon as it
// is loaded, before they read any key.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

namespace aerowrench::sim {

struct YamlKeyProblem {
  std::string key_path;  // dotted, "a.b[2].c"; the mapping's path for a key that is not a name
  int line = 0;          // 1-based location of the offending key (0: unknown)
  int column = 0;
  std::string message;  // e.g. "duplicate key: first given at line 3, again at line 7"
};

// The first problem in document order, or nothing.
std::optional<YamlKeyProblem> find_key_problem(const YAML::Node& root);

}  // namespace aerowrench::sim
