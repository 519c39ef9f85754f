#pragma once
// The disturbance types a scenario's `disturbances` list may hold, and the one list that names
// them (disturbance_types()).
//
// Adding a type takes: its physics, a sim::Disturbance or sim::AirFlow in a file pair of its own
// under src/sim/aero/; the reader of its entry, experiment/disturbance_type_<name>.cpp (one
// function returning its DisturbanceType: the `type:` name, how to read and validate an entry's
// keys and what the entry adds to a run); one registration line in disturbance_types.cpp; its row
// in docs/scenario.md ("disturbances"); a bad-input case under test/bad_input/scenario/.

#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "experiment/yaml_reader.hpp"
#include "sim/aero/air_flow.hpp"
#include "sim/aero/disturbance.hpp"
#include "sim/aero/disturbance_aero.hpp"

namespace aerowrench::experiment {

// What the disturbance entries of a scenario add to one run.
struct RunDisturbances {
  unsigned long long run_seed = 1;  // every entry's random stream derives from it
  std::vector<std::unique_ptr<sim::Disturbance>> wrenches;  // at the base origin
  sim::CombinedAirFlow air;                                 // air flows, felt through the drag
  std::optional<sim::AeroDragParams> drag;                  // body and rotor drag in `air`
};

// One parsed and validated entry.
class DisturbanceEntry {
 public:
  virtual ~DisturbanceEntry() = default;
  // Adds the entry's part to a run; `index` counts the entries of its type before it (it names
  // the entry's random stream, sim::make_stream(seed, type, index)).
  virtual void add_to(RunDisturbances& run, std::size_t index) const = 0;
};

// An entry holding its parameters and a function that adds them to a run.
template <class Params>
class ParamsEntry final : public DisturbanceEntry {
 public:
  using AddFn = void (*)(const Params&, RunDisturbances&, std::size_t index);
  ParamsEntry(Params params, AddFn add) : params_(std::move(params)), add_(add) {}
  void add_to(RunDisturbances& run, std::size_t index) const override { add_(params_, run, index); }
  const Params& params() const { return params_; }

 private:
  Params params_;
  AddFn add_;
};

struct DisturbanceType {
  std::string name;       // the entry's `type:`
  bool air_flow = false;  // felt through the drag: a scenario with one gets the default drag
  std::size_t max_entries = std::numeric_limits<std::size_t>::max();  // per scenario
  // Reads and validates the entry's keys (all but `type`); throws ScenarioError located there.
  std::function<std::unique_ptr<DisturbanceEntry>(YamlReader& entry)> read;
};

// The registered types. A run adds them type by type in this order, each type's entries in the
// order of the file.
const std::vector<DisturbanceType>& disturbance_types();

// The types' readers, one file each.
DisturbanceType constant_disturbance();
DisturbanceType step_disturbance();
DisturbanceType sine_disturbance();
DisturbanceType fan_disturbance();
DisturbanceType wind_disturbance();
DisturbanceType drag_disturbance();

}  // namespace aerowrench::experiment
