// The wrench profiles at a body point: constant, step, sine (sim/aero/disturbance_profiles.hpp).

#include "experiment/disturbance_types.hpp"
#include "sim/aero/disturbance_profiles.hpp"

namespace aerowrench::experiment {

DisturbanceType constant_disturbance() {
  DisturbanceType type;
  type.name = "constant";
  type.read = [](YamlReader& r) -> std::unique_ptr<DisturbanceEntry> {
    sim::ConstantWrenchParams p;
    r.read("force_N", p.force_W_N);
    r.read("torque_Nm", p.torque_W_Nm);
    r.read("point_m", p.point_B_m);
    r.located([&] { p.validate(r.key_path("constant")); });
    return std::make_unique<ParamsEntry<sim::ConstantWrenchParams>>(
        p, [](const sim::ConstantWrenchParams& q, RunDisturbances& run, std::size_t) {
          run.wrenches.push_back(std::make_unique<sim::ConstantWrench>(q));
        });
  };
  return type;
}

DisturbanceType step_disturbance() {
  DisturbanceType type;
  type.name = "step";
  type.read = [](YamlReader& r) -> std::unique_ptr<DisturbanceEntry> {
    sim::StepWrenchParams p;
    r.read("force_N", p.force_W_N);
    r.read("torque_Nm", p.torque_W_Nm);
    r.read("point_m", p.point_B_m);
    r.require("start_s", p.start_s);
    r.read("end_s", p.end_s);
    r.located([&] { p.validate(r.key_path("step")); });
    return std::make_unique<ParamsEntry<sim::StepWrenchParams>>(
        p, [](const sim::StepWrenchParams& q, RunDisturbances& run, std::size_t) {
          run.wrenches.push_back(std::make_unique<sim::StepWrench>(q));
        });
  };
  return type;
}

DisturbanceType sine_disturbance() {
  DisturbanceType type;
  type.name = "sine";
  type.read = [](YamlReader& r) -> std::unique_ptr<DisturbanceEntry> {
    sim::SinusoidalWrenchParams p;
    r.read("force_offset_N", p.force_offset_W_N);
    r.read("force_amplitude_N", p.force_amplitude_W_N);
    r.read("torque_offset_Nm", p.torque_offset_W_Nm);
    r.read("torque_amplitude_Nm", p.torque_amplitude_W_Nm);
    r.read("frequency_hz", p.frequency_hz);
    r.read("phase_rad", p.phase_rad);
    r.read("point_m", p.point_B_m);
    r.located([&] { p.validate(r.key_path("sine")); });
    return std::make_unique<ParamsEntry<sim::SinusoidalWrenchParams>>(
        p, [](const sim::SinusoidalWrenchParams& q, RunDisturbances& run, std::size_t) {
          run.wrenches.push_back(std::make_unique<sim::SinusoidalWrench>(q));
        });
  };
  return type;
}

}  // namespace aerowrench::experiment
