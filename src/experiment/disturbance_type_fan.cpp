// A fan's turbulent round jet (sim/aero/disturbance_fan_jet.hpp), felt through the drag.

#include "experiment/disturbance_types.hpp"
#include "sim/aero/disturbance_fan_jet.hpp"
#include "sim/random.hpp"

namespace aerowrench::experiment {

DisturbanceType fan_disturbance() {
  DisturbanceType type;
  type.name = "fan";
  type.air_flow = true;
  type.read = [](YamlReader& r) -> std::unique_ptr<DisturbanceEntry> {
    sim::FanJetParams p;
    r.read("exit_centre_m", p.exit_centre_W_m);
    r.read("direction", p.direction_W);
    r.read("nozzle_radius_m", p.nozzle_radius_m);
    r.read("exit_speed_mps", p.exit_speed_mps);
    r.read("decay_constant", p.decay_constant);
    r.read("spreading_rate", p.spreading_rate);
    r.read("turbulence_intensity", p.turbulence_intensity);
    r.read("turbulence_time_constant_s", p.turbulence_time_constant_s);
    if (p.direction_W.norm() < 1e-9) r.fail("direction", "expected a non-zero vector");
    r.located([&] { p.validate(r.key_path("fan")); });
    return std::make_unique<ParamsEntry<sim::FanJetParams>>(
        p, [](const sim::FanJetParams& q, RunDisturbances& run, std::size_t index) {
          run.air.add(
              std::make_unique<sim::FanJet>(q, sim::make_stream(run.run_seed, "fan", index)));
        });
  };
  return type;
}

}  // namespace aerowrench::experiment
