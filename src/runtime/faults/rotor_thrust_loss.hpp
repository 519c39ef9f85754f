#pragma once
// rotor_thrust_loss: rotor `rotor` (1-based, the vehicle file's order) keeps remaining_fraction η
// of its thrust AND of its reaction torque (sim::Rotor::set_efficiency) over [start_s, end_s),
// checked every physics step. The controller is not told.

#include "runtime/faults/fault.hpp"

namespace aerowrench::runtime {

class RotorThrustLoss final : public Fault {
 public:
  static constexpr std::string_view kKind = "rotor_thrust_loss";

  int rotor = 1;                    // 1 .. rotor count
  double remaining_fraction = 0.0;  // η [–] in [0, 1] (0: all thrust lost)

  std::string_view kind() const override { return kKind; }
  // "rotor N".
  std::string target() const override;
  std::optional<DetectorKind> detector() const override { return DetectorKind::rotor_thrust_loss; }
  // The rotor number within the vehicle's rotors.
  void check_vehicle(const FaultVehicle& vehicle, std::string_view prefix) const override;
  std::unique_ptr<FaultEffect> start(const FaultRun& run) const override;

 protected:
  void check_params(std::string_view prefix) const override;
};

}  // namespace aerowrench::runtime
