#include "runtime/faults/rotor_thrust_loss.hpp"

#include <stdexcept>

#include "check/parameter_check.hpp"

namespace aerowrench::runtime {
namespace {

class RotorThrustLossEffect final : public FaultEffect {
 public:
  explicit RotorThrustLossEffect(const RotorThrustLoss& fault) : fault_(fault) {}

  bool acts_on_rotors() const override { return true; }
  double rotor_efficiency(double t_s, int rotor) const override {
    return fault_.rotor == rotor + 1 && fault_.active(t_s) ? fault_.remaining_fraction : 1.0;
  }

 private:
  RotorThrustLoss fault_;
};

}  // namespace

std::string RotorThrustLoss::target() const { return "rotor " + std::to_string(rotor); }

void RotorThrustLoss::check_params(std::string_view prefix) const {
  if (rotor < 1) {
    throw std::invalid_argument(check::field(prefix, "rotor") + " = " + std::to_string(rotor) +
                                ": expected a rotor number >= 1 (the vehicle file's order)");
  }
  check::require_in_closed_range(check::field(prefix, "remaining_fraction"), remaining_fraction,
                                 0.0, 1.0);
}

void RotorThrustLoss::check_vehicle(const FaultVehicle& vehicle, std::string_view prefix) const {
  if (rotor > vehicle.rotor_count) {
    throw std::invalid_argument(check::field(prefix, "rotor") + " = " + std::to_string(rotor) +
                                ": expected 1.." + std::to_string(vehicle.rotor_count) +
                                " (the rotors of " + vehicle.vehicle_path.string() + ")");
  }
}

std::unique_ptr<FaultEffect> RotorThrustLoss::start(const FaultRun&) const {
  return std::make_unique<RotorThrustLossEffect>(*this);
}

}  // namespace aerowrench::runtime
