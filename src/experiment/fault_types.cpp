#include "experiment/fault_types.hpp"

namespace aerowrench::experiment {

const std::vector<FaultType>& fault_types() {
  static const std::vector<FaultType> types = {
      rotor_thrust_loss_fault(), sensor_dropout_fault(), sensor_freeze_fault(),
      noise_burst_fault(),       servo_stall_fault(),
  };
  return types;
}

}  // namespace aerowrench::experiment
