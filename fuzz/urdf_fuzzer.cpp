// Fuzzes the URDF loader: any text either gives a model that passes every check (and whose mass
// properties are finite) or a sim::ModelError; anything else — a crash, another exception, an
// ASan report, a NaN that slipped through — is a finding.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sim/model/model_error.hpp"
#include "sim/model/model_kinematics.hpp"
#include "sim/model/urdf_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // Relative mesh paths resolve against the shipped urdf/ folder, so seeds with meshes load.
    const aerowrench::sim::UrdfModel model = aerowrench::sim::parse_urdf_string(
        text, std::string(AEROWRENCH_SOURCE_DIR) + "/urdf/fuzz.urdf");
    const aerowrench::sim::MassProperties mass = aerowrench::sim::compute_mass_properties(model);
    if (!std::isfinite(mass.total_mass_kg) || !(mass.total_mass_kg > 0)) std::abort();
  } catch (const aerowrench::sim::ModelError&) {
  }
  return 0;
}
