// A uniform mean wind with optional Dryden turbulence (sim/aero/disturbance_wind.hpp), felt through
// the drag.

#include <algorithm>

#include "experiment/disturbance_types.hpp"
#include "sim/aero/disturbance_wind.hpp"
#include "sim/random.hpp"

namespace aerowrench::experiment {

DisturbanceType wind_disturbance() {
  DisturbanceType type;
  type.name = "wind";
  type.air_flow = true;
  type.read = [](YamlReader& r) -> std::unique_ptr<DisturbanceEntry> {
    sim::WindParams p;
    r.read("mean_velocity_mps", p.mean_velocity_W_mps);
    if (r.has("turbulence")) {
      p.turbulence_enabled = true;
      YamlReader t = r.child("turbulence");
      t.read("sigma_mps", p.turbulence.sigma_mps);
      t.read("length_m", p.turbulence.length_m);
      p.turbulence.airspeed_mps = std::max(p.mean_velocity_W_mps.norm(), 0.1);
      t.read("airspeed_mps", p.turbulence.airspeed_mps);
      t.finish();
    }
    r.located([&] { p.validate(r.key_path("wind")); });
    return std::make_unique<ParamsEntry<sim::WindParams>>(
        p, [](const sim::WindParams& q, RunDisturbances& run, std::size_t index) {
          run.air.add(
              std::make_unique<sim::Wind>(q, sim::make_stream(run.run_seed, "wind", index)));
        });
  };
  return type;
}

}  // namespace aerowrench::experiment
