// Body and rotor drag in the scenario's air flows (sim/aero/disturbance_aero.hpp); at most one
// entry.

#include "experiment/disturbance_types.hpp"

namespace aerowrench::experiment {

DisturbanceType drag_disturbance() {
  DisturbanceType type;
  type.name = "drag";
  type.max_entries = 1;
  type.read = [](YamlReader& r) -> std::unique_ptr<DisturbanceEntry> {
    sim::AeroDragParams p;
    r.read("body_enabled", p.body_drag_enabled);
    r.read("rotor_enabled", p.rotor_drag_enabled);
    YamlReader body = r.child("body");
    body.read("air_density_kgpm3", p.body.air_density_kgpm3);
    body.read("linear_coeff_Nspm", p.body.linear_coeff_Nspm);
    body.read("drag_area_m2", p.body.drag_area_m2);
    body.finish();
    YamlReader rotor = r.child("rotor");
    rotor.read("drag_coeff", p.rotor.drag_coeff);
    rotor.read("disc_radius_m", p.rotor.disc_radius_m);
    rotor.finish();
    r.located([&] { p.validate(r.key_path("drag")); });
    return std::make_unique<ParamsEntry<sim::AeroDragParams>>(
        p, [](const sim::AeroDragParams& q, RunDisturbances& run, std::size_t) { run.drag = q; });
  };
  return type;
}

}  // namespace aerowrench::experiment
