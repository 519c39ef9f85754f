#include "experiment/disturbance_spec.hpp"

#include <string>

namespace aerowrench::experiment {
namespace {

std::size_t type_index(std::string_view name) {
  const std::vector<DisturbanceType>& types = disturbance_types();
  for (std::size_t t = 0; t < types.size(); ++t) {
    if (types[t].name == name) return t;
  }
  return types.size();
}

}  // namespace

std::size_t DisturbanceSpec::count(std::string_view type) const {
  const std::size_t t = type_index(type);
  std::size_t n = 0;
  for (const Item& item : items) n += item.type == t;
  return n;
}

const DisturbanceEntry& DisturbanceSpec::nth(std::string_view type, std::size_t index) const {
  const std::size_t t = type_index(type);
  for (const Item& item : items) {
    if (item.type == t && index-- == 0) return *item.entry;
  }
  throw std::out_of_range("DisturbanceSpec: no " + std::string(type) + " entry " +
                          std::to_string(index));
}

DisturbanceSpec read_disturbances(YamlReader& scenario) {
  const std::vector<DisturbanceType>& types = disturbance_types();
  std::vector<std::string> names;
  for (const DisturbanceType& t : types) names.push_back(t.name);
  DisturbanceSpec spec;
  bool air_flow = false;
  for (YamlReader& entry : scenario.children("disturbances")) {
    std::string type;
    entry.require("type", type);
    const std::size_t t = type_index(type);
    if (t == types.size()) {
      std::string listed;
      for (std::size_t i = 0; i < names.size(); ++i) {
        listed += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
      }
      const std::string suggestion = nearest_key(type, names);
      entry.fail("type", "unknown disturbance type '" + type + "' (expected " + listed + ")" +
                             (suggestion.empty() ? "" : "; did you mean '" + suggestion + "'?"));
    }
    if (spec.count(type) >= types[t].max_entries) {
      entry.fail("type", "only one " + type + " entry is allowed");
    }
    spec.items.push_back({t, types[t].read(entry)});
    air_flow = air_flow || types[t].air_flow;
    entry.finish();
  }
  if (air_flow && spec.count("drag") == 0) {
    YAML::Node none(YAML::NodeType::Map);
    YamlReader defaults(none, "<default drag>");
    const std::size_t drag = type_index("drag");
    spec.items.push_back({drag, types[drag].read(defaults)});
  }
  return spec;
}

std::vector<std::unique_ptr<sim::Disturbance>> build_disturbances(const DisturbanceSpec& spec,
                                                                  unsigned long long run_seed) {
  RunDisturbances run;
  run.run_seed = run_seed;
  for (std::size_t t = 0; t < disturbance_types().size(); ++t) {
    std::size_t index = 0;
    for (const DisturbanceSpec::Item& item : spec.items) {
      if (item.type == t) item.entry->add_to(run, index++);
    }
  }
  if (run.drag) {
    run.wrenches.push_back(
        std::make_unique<sim::AerodynamicDisturbance>(*run.drag, std::move(run.air)));
  }
  return std::move(run.wrenches);
}

}  // namespace aerowrench::experiment
