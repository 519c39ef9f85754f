#include "experiment/faults_spec.hpp"

#include <optional>
#include <string>

#include "experiment/fault_types.hpp"
#include "sim/model/vehicle_config.hpp"

namespace aerowrench::experiment {
namespace {

std::optional<runtime::FaultVehicle> vehicle_targets(const std::filesystem::path& path) {
  try {
    const sim::VehicleConfig v = sim::load_vehicle_config(path);
    runtime::FaultVehicle t;
    t.rotor_count = static_cast<int>(v.rotors.size());
    for (const auto& s : v.servos) t.servo_joints.push_back(s.joint);
    t.vehicle_path = path;
    return t;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

const FaultType* find_type(const std::string& kind) {
  for (const FaultType& t : fault_types()) {
    if (t.name == kind) return &t;
  }
  return nullptr;
}

[[noreturn]] void fail_unknown_kind(YamlReader& r, const std::string& kind) {
  std::vector<std::string> names;
  for (const FaultType& t : fault_types()) names.push_back(t.name);
  std::string listed;
  for (std::size_t i = 0; i < names.size(); ++i) {
    listed += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  }
  r.fail("kind", "unknown fault kind '" + kind + "' (expected " + listed + ")" +
                     fault_suggestion(kind, names));
}

std::shared_ptr<const runtime::Fault> read_fault(
    YamlReader& r, const std::string& prefix, const std::optional<runtime::FaultVehicle>& vehicle) {
  std::string kind;
  r.require("kind", kind);
  double start_s = 0.0;
  r.require("start_s", start_s);
  if (!(start_s >= 0)) r.fail("start_s", fault_number(start_s) + ": expected a value >= 0");
  const FaultType* type = find_type(kind);
  if (!type) fail_unknown_kind(r, kind);
  const std::shared_ptr<const runtime::Fault> fault = type->read(r, {start_s, vehicle});
  r.finish();
  r.located([&] { fault->validate(prefix); });
  return fault;
}

}  // namespace

runtime::FaultList read_faults(YamlReader& scenario, const std::filesystem::path& vehicle_path) {
  runtime::FaultList faults;
  std::vector<YamlReader> entries = scenario.children("faults");
  if (entries.empty()) return faults;
  const std::optional<runtime::FaultVehicle> vehicle = vehicle_targets(vehicle_path);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    faults.push_back(read_fault(entries[i], "faults[" + std::to_string(i) + "]", vehicle));
  }
  return faults;
}

runtime::FaultDetectionParams read_fault_detection(YamlReader r) {
  runtime::FaultDetectionParams p;
  r.read("dropout_periods", p.dropout_periods);
  r.read("freeze_periods", p.freeze_periods);
  r.read("noise_sigma_factor", p.noise_sigma_factor);
  r.read("noise_hits", p.noise_hits);
  r.read("noise_window_periods", p.noise_window_periods);
  r.read("rotor_lost_thrust_N", p.rotor_lost_thrust_N);
  r.read("rotor_periods", p.rotor_periods);
  r.read("rotor_baseline_time_constant_s", p.rotor_baseline_time_constant_s);
  r.read("servo_error_rad", p.servo_error_rad);
  r.read("servo_still_radps", p.servo_still_radps);
  r.read("servo_periods", p.servo_periods);
  r.finish();
  r.located([&] { p.validate("fault_detection"); });
  return p;
}

}  // namespace aerowrench::experiment
