#pragma once
// Strict, located reading of YAML mappings for scenarios and sweeps.
//
// A YamlReader wraps one mapping. read() takes an optional key (the default stays when the key is
// absent), require() a mandatory one. Wrong types, out-of-range values and unknown keys throw
// ScenarioError with "FILE:LINE:COLUMN: key 'a.b.c': ..."; finish() reports keys that no read()
// asked for and suggests the nearest valid one ("did you mean 'position'?").

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace aerowrench::experiment {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Levenshtein distance, for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b);
// The candidate nearest to `word`, or "" when none is close (distance > max(2, |word|/3)).
std::string nearest_key(const std::string& word, const std::vector<std::string>& candidates);

// A path given in a YAML file: absolute as it is, else relative to the file's folder (as it is
// when `yaml_file` is empty).
std::filesystem::path resolve_relative_to(const std::filesystem::path& yaml_file,
                                          const std::string& path);

// "" when `path` is a regular file, else why not: "does not exist", "is not a regular file" or
// what the system says (a name longer than 255 characters: "cannot be read: File name too
// long").
std::string missing_file_reason(const std::filesystem::path& path);

// Throws ScenarioError "LABEL:LINE:COLUMN: key 'a.b': duplicate key: first given at line 3,
// again at line 7: ..." for a key given twice in one mapping, or for a key that is not a name
// (sim/model/yaml_keys.hpp). Called on every document before it is read.
void reject_key_problems(const YAML::Node& root, const std::string& label);

class YamlReader {
 public:
  // `file` and `path` only label messages; path is the dotted key prefix ("" at the root).
  YamlReader(YAML::Node node, std::string file, std::string path = "");

  bool has(const std::string& key) const;
  // The location of this mapping (or of a key in it), "FILE:LINE:COLUMN".
  std::string where() const;
  std::string where(const std::string& key) const;
  std::string key_path(const std::string& key) const;

  template <class T>
  void read(const std::string& key, T& value) {
    mark_known(key);
    if (has(key)) value = convert<T>(key);
  }
  template <class T>
  void require(const std::string& key, T& value) {
    mark_known(key);
    if (!has(key)) fail_missing(key);
    value = convert<T>(key);
  }
  // A child mapping; an absent key gives an empty mapping (defaults all round).
  YamlReader child(const std::string& key);
  // A child sequence of mappings.
  std::vector<YamlReader> children(const std::string& key);
  // The raw node (for values whose shape depends on another key).
  YAML::Node raw(const std::string& key);

  // Throws on keys never asked for.
  void finish() const;

  // Runs `check` (e.g. a parameter struct's validate()) and rethrows what it throws as a
  // ScenarioError located at this mapping: "FILE:LINE:COLUMN: <its message>".
  template <class Check>
  void located(Check check) const {
    try {
      check();
    } catch (const ScenarioError&) {
      throw;
    } catch (const std::exception& e) {
      throw ScenarioError(where() + ": " + e.what());
    }
  }

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  template <class T>
  T convert(const std::string& key) const;
  void mark_known(const std::string& key) { known_.insert(key); }
  [[noreturn]] void fail_missing(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> known_;
};

// Applies a --set override "a.b.c=value" to a document (value parsed as YAML: numbers, lists
// "[1, 2, 3]", booleans). Intermediate mappings are created. Throws ScenarioError on bad syntax.
void apply_override(YAML::Node& root, const std::string& assignment);

template <>
double YamlReader::convert<double>(const std::string& key) const;
template <>
int YamlReader::convert<int>(const std::string& key) const;
template <>
unsigned long long YamlReader::convert<unsigned long long>(const std::string& key) const;
template <>
bool YamlReader::convert<bool>(const std::string& key) const;
template <>
std::string YamlReader::convert<std::string>(const std::string& key) const;
template <>
Eigen::Vector3d YamlReader::convert<Eigen::Vector3d>(const std::string& key) const;
template <>
Eigen::Matrix<double, 6, 1> YamlReader::convert<Eigen::Matrix<double, 6, 1>>(
    const std::string& key) const;
template <>
std::vector<double> YamlReader::convert<std::vector<double>>(const std::string& key) const;
template <>
std::vector<std::string> YamlReader::convert<std::vector<std::string>>(
    const std::string& key) const;

}  // namespace aerowrench::experiment
