#include "experiment/disturbance_types.hpp"

namespace aerowrench::experiment {

const std::vector<DisturbanceType>& disturbance_types() {
  static const std::vector<DisturbanceType> types = {
      constant_disturbance(), step_disturbance(), sine_disturbance(),
      fan_disturbance(),      wind_disturbance(), drag_disturbance(),
  };
  return types;
}

}  // namespace aerowrench::experiment
