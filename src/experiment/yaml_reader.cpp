#include "experiment/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <system_error>

#include "sim/model/yaml_keys.hpp"

namespace aerowrench::experiment {

std::filesystem::path resolve_relative_to(const std::filesystem::path& yaml_file,
                                          const std::string& path) {
  const std::filesystem::path given(path);
  if (given.is_absolute() || yaml_file.empty()) return given;
  return yaml_file.parent_path() / given;
}

std::string missing_file_reason(const std::filesystem::path& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (std::filesystem::is_regular_file(status)) return "";
  if (error && error != std::errc::no_such_file_or_directory) {
    return "cannot be read: " + error.message();
  }
  return std::filesystem::exists(status) ? "is not a regular file" : "does not exist";
}

void reject_key_problems(const YAML::Node& root, const std::string& label) {
  const std::optional<sim::YamlKeyProblem> problem = sim::find_key_problem(root);
  if (!problem) return;
  std::string where = label;
  if (problem->line > 0) {
    where += ":" + std::to_string(problem->line) + ":" + std::to_string(problem->column);
  }
  const std::string key = problem->key_path.empty() ? "" : "key '" + problem->key_path + "': ";
  throw ScenarioError(where + ": " + key + problem->message);
}

namespace {

std::string location(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

const char* type_name(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Undefined:
      return "nothing";
  }
  return "?";
}

}  // namespace

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string nearest_key(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& candidate : candidates) {
    const std::size_t d = edit_distance(word, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  return best;
}

YamlReader::YamlReader(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    throw ScenarioError(location(file_, node_.Mark()) + ": key '" + path_ +
                        "': expected a mapping, found " + type_name(node_));
  }
}

bool YamlReader::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

std::string YamlReader::where() const { return location(file_, node_.Mark()); }

std::string YamlReader::where(const std::string& key) const {
  if (has(key)) return location(file_, node_[key].Mark());
  return where();
}

std::string YamlReader::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void YamlReader::fail(const std::string& key, const std::string& message) const {
  throw ScenarioError(where(key) + ": key '" + key_path(key) + "': " + message);
}

void YamlReader::fail_missing(const std::string& key) const {
  throw ScenarioError(where() + ": key '" + key_path(key) + "' is required but missing");
}

YamlReader YamlReader::child(const std::string& key) {
  mark_known(key);
  if (!has(key)) return YamlReader(YAML::Node(YAML::NodeType::Map), file_, key_path(key));
  return YamlReader(node_[key], file_, key_path(key));
}

std::vector<YamlReader> YamlReader::children(const std::string& key) {
  mark_known(key);
  std::vector<YamlReader> out;
  if (!has(key)) return out;
  const YAML::Node list = node_[key];
  if (!list.IsSequence()) fail(key, std::string("expected a list, found ") + type_name(list));
  for (std::size_t i = 0; i < list.size(); ++i) {
    out.emplace_back(list[i], file_, key_path(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

YAML::Node YamlReader::raw(const std::string& key) {
  mark_known(key);
  return has(key) ? node_[key] : YAML::Node();
}

void YamlReader::finish() const {
  if (!node_.IsMap()) return;
  const std::vector<std::string> valid(known_.begin(), known_.end());
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (known_.count(key)) continue;
    std::string message =
        location(file_, entry.first.Mark()) + ": key '" + key_path(key) + "': unknown key";
    const std::string suggestion = nearest_key(key, valid);
    if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
    std::string listing;
    for (const auto& k : valid) listing += (listing.empty() ? "" : ", ") + k;
    message += " (valid keys here: " + listing + ")";
    throw ScenarioError(message);
  }
}

template <>
double YamlReader::convert<double>(const std::string& key) const {
  const YAML::Node n = node_[key];
  double value = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, value)) {
    fail(key, std::string("expected a number, found ") +
                  (n.IsScalar() ? "'" + n.Scalar() + "'" : type_name(n)));
  }
  if (!std::isfinite(value)) fail(key, "expected a finite number, found '" + n.Scalar() + "'");
  return value;
}

template <>
int YamlReader::convert<int>(const std::string& key) const {
  const YAML::Node n = node_[key];
  int value = 0;
  if (!n.IsScalar() || !YAML::convert<int>::decode(n, value)) {
    fail(key, std::string("expected an integer, found ") +
                  (n.IsScalar() ? "'" + n.Scalar() + "'" : type_name(n)));
  }
  return value;
}

template <>
unsigned long long YamlReader::convert<unsigned long long>(const std::string& key) const {
  const YAML::Node n = node_[key];
  unsigned long long value = 0;
  // yaml-cpp wraps negative numbers into unsigned ones: reject a sign explicitly.
  if (!n.IsScalar() || n.Scalar().find('-') != std::string::npos ||
      !YAML::convert<unsigned long long>::decode(n, value)) {
    fail(key, std::string("expected an integer in [0, 2^64), found ") +
                  (n.IsScalar() ? "'" + n.Scalar() + "'" : type_name(n)));
  }
  return value;
}

template <>
bool YamlReader::convert<bool>(const std::string& key) const {
  const YAML::Node n = node_[key];
  bool value = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, value)) {
    fail(key, std::string("expected true or false, found ") +
                  (n.IsScalar() ? "'" + n.Scalar() + "'" : type_name(n)));
  }
  return value;
}

template <>
std::string YamlReader::convert<std::string>(const std::string& key) const {
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) fail(key, std::string("expected a string, found ") + type_name(n));
  return n.Scalar();
}

template <>
std::vector<double> YamlReader::convert<std::vector<double>>(const std::string& key) const {
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, std::string("expected a list of numbers, found ") + type_name(n));
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double value = 0.0;
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], value) || !std::isfinite(value)) {
      fail(key, "element " + std::to_string(i) + ": expected a finite number, found " +
                    (n[i].IsScalar() ? "'" + n[i].Scalar() + "'" : type_name(n[i])));
    }
    out.push_back(value);
  }
  return out;
}

template <>
std::vector<std::string> YamlReader::convert<std::vector<std::string>>(
    const std::string& key) const {
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, std::string("expected a list of strings, found ") + type_name(n));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) fail(key, "element " + std::to_string(i) + ": expected a string");
    out.push_back(n[i].Scalar());
  }
  return out;
}

template <>
Eigen::Vector3d YamlReader::convert<Eigen::Vector3d>(const std::string& key) const {
  const std::vector<double> v = convert<std::vector<double>>(key);
  if (v.size() != 3) fail(key, "expected 3 numbers, found " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

template <>
Eigen::Matrix<double, 6, 1> YamlReader::convert<Eigen::Matrix<double, 6, 1>>(
    const std::string& key) const {
  const YAML::Node n = node_[key];
  Eigen::Matrix<double, 6, 1> out;
  if (n.IsScalar()) {  // one value for all six components
    out.setConstant(convert<double>(key));
    return out;
  }
  const std::vector<double> v = convert<std::vector<double>>(key);
  if (v.size() != 6)
    fail(key, "expected one number or 6 numbers, found " + std::to_string(v.size()));
  for (int i = 0; i < 6; ++i) out[i] = v[static_cast<std::size_t>(i)];
  return out;
}

void apply_override(YAML::Node& root, const std::string& assignment) {
  const auto equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw ScenarioError("--set '" + assignment + "': expected key.path=value");
  }
  const std::string path = assignment.substr(0, equals);
  const std::string text = assignment.substr(equals + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError("--set '" + assignment + "': value is not valid YAML: " + e.msg);
  }
  reject_key_problems(value, "--set '" + assignment + "'");
  std::vector<std::string> keys;
  std::stringstream stream(path);
  for (std::string part; std::getline(stream, part, '.');) {
    if (part.empty())
      throw ScenarioError("--set '" + assignment + "': empty key in '" + path + "'");
    keys.push_back(part);
  }
  // yaml-cpp nodes are handles: walk down with fresh handles, never by assignment.
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i < keys.size(); ++i) {
    // "name[index]" addresses an existing element of the list `name` (e.g. disturbances[0]).
    std::string key = keys[i];
    std::optional<std::size_t> index;
    if (const auto open = key.find('['); open != std::string::npos) {
      const std::string digits = key.substr(open + 1, key.size() - open - 2);
      if (key.back() != ']' || open == 0 || digits.empty() ||
          digits.find_first_not_of("0123456789") != std::string::npos) {
        throw ScenarioError("--set '" + assignment + "': bad list index in '" + key +
                            "' (expected name[index])");
      }
      index = std::stoul(digits);
      key = key.substr(0, open);
    }
    const bool last = i + 1 == keys.size();
    if (index) {
      const YAML::Node list = chain.back()[key];
      if (!list.IsSequence() || *index >= list.size()) {
        throw ScenarioError("--set '" + assignment + "': '" + key + "' has no element " +
                            std::to_string(*index) + " (list of " +
                            std::to_string(list.IsSequence() ? list.size() : 0) + ")");
      }
      if (last) {
        chain.back()[key][*index] = value;
        return;
      }
      YAML::Node element = list[*index];
      if (!element.IsMap())
        throw ScenarioError("--set '" + assignment + "': '" + keys[i] + "' is not a mapping");
      chain.push_back(element);
      continue;
    }
    if (last) break;
    YAML::Node next = chain.back()[key];
    if (next.IsDefined() && !next.IsNull() && !next.IsMap()) {
      throw ScenarioError("--set '" + assignment + "': '" + key + "' is not a mapping");
    }
    if (!next.IsDefined() || next.IsNull()) chain.back()[key] = YAML::Node(YAML::NodeType::Map);
    chain.push_back(chain.back()[key]);
  }
  chain.back()[keys.back()] = value;
}

}  // namespace aerowrench::experiment
