#include "experiment/faults_spec.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#include "sim/model/vehicle_config.hpp"

namespace aerowrench::experiment {
namespace {

using runtime::FaultKind;
using runtime::FaultSensor;
using runtime::FaultSpec;

const std::vector<std::string> kKinds{"rotor_thrust_loss", "sensor_dropout", "sensor_freeze",
                                      "noise_burst", "servo_stall"};

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string s = nearest_key(word, candidates);
  return s.empty() ? "" : "; did you mean '" + s + "'?";
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

void read_sensor(YamlReader& r, FaultSpec& f) {
  std::string sensor;
  r.require("sensor", sensor);
  if (sensor == "motion_capture") {
    f.sensor = FaultSensor::motion_capture;
  } else if (sensor == "imu") {
    f.sensor = FaultSensor::imu;
  } else {
    r.fail("sensor", "unknown sensor '" + sensor + "' (expected motion_capture or imu)" +
                         suggestion(sensor, {"motion_capture", "imu"}));
  }
}

void read_duration(YamlReader& r, FaultSpec& f) {
  double duration_s = 0.0;
  r.require("duration_s", duration_s);
  if (!(duration_s > 0)) r.fail("duration_s", number(duration_s) + ": expected a value > 0");
  f.end_s = f.start_s + duration_s;
}

// The vehicle's rotor count and servo joints, when the file loads (else the co-simulation
// reports it).
struct VehicleTargets {
  bool loaded = false;
  int rotors = 0;
  std::vector<std::string> servos;
};

VehicleTargets vehicle_targets(const std::filesystem::path& path) {
  VehicleTargets t;
  try {
    const sim::VehicleConfig v = sim::load_vehicle_config(path);
    t.loaded = true;
    t.rotors = static_cast<int>(v.rotors.size());
    for (const auto& s : v.servos) t.servos.push_back(s.joint);
  } catch (const std::exception&) {
    t.loaded = false;
  }
  return t;
}

FaultSpec read_fault(YamlReader& r, const std::string& prefix, const VehicleTargets& vehicle,
                     const std::filesystem::path& vehicle_path) {
  FaultSpec f;
  std::string kind;
  r.require("kind", kind);
  r.require("start_s", f.start_s);
  if (!(f.start_s >= 0)) r.fail("start_s", number(f.start_s) + ": expected a value >= 0");
  if (kind == "rotor_thrust_loss") {
    f.kind = FaultKind::rotor_thrust_loss;
    r.require("rotor", f.rotor);
    r.require("remaining_fraction", f.remaining_fraction);
    r.read("end_s", f.end_s);
    if (vehicle.loaded && (f.rotor < 1 || f.rotor > vehicle.rotors)) {
      r.fail("rotor", std::to_string(f.rotor) + ": expected 1.." + std::to_string(vehicle.rotors) +
                          " (the rotors of " + vehicle_path.string() + ", in its order)");
    }
  } else if (kind == "sensor_dropout" || kind == "sensor_freeze" || kind == "noise_burst") {
    f.kind = kind == "sensor_dropout"  ? FaultKind::sensor_dropout
             : kind == "sensor_freeze" ? FaultKind::sensor_freeze
                                       : FaultKind::noise_burst;
    read_sensor(r, f);
    read_duration(r, f);
    if (f.kind == FaultKind::noise_burst) r.require("noise_scale", f.noise_scale);
  } else if (kind == "servo_stall") {
    f.kind = FaultKind::servo_stall;
    r.require("joint", f.joint);
    read_duration(r, f);
    if (vehicle.loaded &&
        std::find(vehicle.servos.begin(), vehicle.servos.end(), f.joint) == vehicle.servos.end()) {
      r.fail("joint", "'" + f.joint + "' is not a servo joint of " + vehicle_path.string() +
                          " (servos: " + joined(vehicle.servos) + ")" +
                          suggestion(f.joint, vehicle.servos));
    }
  } else {
    r.fail("kind", "unknown fault kind '" + kind +
                       "' (expected rotor_thrust_loss, sensor_dropout, sensor_freeze, "
                       "noise_burst or servo_stall)" +
                       suggestion(kind, kKinds));
  }
  r.finish();
  r.located([&] { f.validate(prefix); });
  return f;
}

}  // namespace

std::vector<FaultSpec> read_faults(YamlReader& scenario,
                                   const std::filesystem::path& vehicle_path) {
  std::vector<FaultSpec> faults;
  std::vector<YamlReader> entries = scenario.children("faults");
  if (entries.empty()) return faults;
  const VehicleTargets vehicle = vehicle_targets(vehicle_path);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    faults.push_back(
        read_fault(entries[i], "faults[" + std::to_string(i) + "]", vehicle, vehicle_path));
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
