#include "experiment/paper_variant.hpp"

#include <yaml-cpp/yaml.h>

#include "experiment/yaml_reader.hpp"
#include "sim/model/input_file.hpp"

namespace aerowrench::experiment {

PaperVariant load_paper_variant(const std::filesystem::path& file) {
  const sim::InputFile input =
      sim::read_input_file(file, sim::kMaxYamlInputBytes, "a paper variant file");
  if (!input.error.empty())
    throw ScenarioError(file.string() + ": cannot read it: it " + input.error);
  const std::string label = file.string();
  YAML::Node root;
  try {
    root = YAML::Load(input.text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(label + ":" + std::to_string(e.mark.line + 1) + ":" +
                        std::to_string(e.mark.column + 1) + ": not valid YAML: " + e.msg);
  }
  reject_key_problems(root, label);
  if (!root.IsMap()) throw ScenarioError(label + ": expected a mapping with name and set");
  YamlReader r(root, label);
  PaperVariant variant;
  r.require("name", variant.name);
  if (!r.has("set")) r.fail("set", "is required but missing");
  const YAML::Node entries = root["set"];
  if (!entries.IsMap() || entries.size() == 0)
    r.fail("set", "expected a mapping of dotted scenario keys to values");
  const YamlReader set = r.child("set");
  for (const auto& entry : entries) {
    const std::string key = entry.first.as<std::string>();
    if (!entry.second.IsScalar() && !entry.second.IsSequence())
      set.fail(key, "expected a value (a number, a string or a list)");
    YAML::Emitter value;
    value << YAML::Flow << entry.second;
    variant.overrides.push_back(key + "=" + value.c_str());
  }
  r.finish();
  return variant;
}

}  // namespace aerowrench::experiment
