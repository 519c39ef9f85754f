#pragma once
// The disturbances of a scenario as data, and the objects built from it for one run. The types
// an entry may have are registered in experiment/disturbance_types.hpp.
//
// Wind and fan jets are air flows: they act on the vehicle only through its drag (body and rotor
// drag, sim/aero/disturbance_aero.hpp), which sees their summed velocity once. A scenario with a
// flow and no `drag` entry gets the default drag.

#include <memory>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "experiment/disturbance_types.hpp"
#include "experiment/yaml_reader.hpp"
#include "sim/aero/disturbance.hpp"

namespace aerowrench::experiment {

struct DisturbanceSpec {
  struct Item {
    std::size_t type = 0;                           // index into disturbance_types()
    std::shared_ptr<const DisturbanceEntry> entry;  // shared: a Scenario is copied per run
  };
  std::vector<Item> items;  // in the order of the file (a default drag last)

  bool empty() const { return items.empty(); }
  // Entries of the named type.
  std::size_t count(std::string_view type) const;
  // The parameters of the index-th entry of the named type (tests, tables). Throws
  // std::out_of_range when there is none, std::invalid_argument for other parameters.
  template <class Params>
  const Params& params(std::string_view type, std::size_t index) const {
    const auto* entry = dynamic_cast<const ParamsEntry<Params>*>(&nth(type, index));
    if (!entry) throw std::invalid_argument("DisturbanceSpec::params: another parameter type");
    return entry->params();
  }

 private:
  const DisturbanceEntry& nth(std::string_view type, std::size_t index) const;
};

// Reads the `disturbances` list (each entry has a `type`, one of disturbance_types()). Throws
// ScenarioError with the location of the bad entry.
DisturbanceSpec read_disturbances(YamlReader& scenario);

// Fresh disturbance objects for one run; random streams derive from run_seed.
std::vector<std::unique_ptr<sim::Disturbance>> build_disturbances(const DisturbanceSpec& spec,
                                                                  unsigned long long run_seed);

}  // namespace aerowrench::experiment
