#pragma once
// servo_stall: over [start_s, end_s) the servo of `joint` ignores its commanded target and holds
// the position the joint had at the first control period of the fault (its target is set to that
// position: a stuck servo that keeps its position loop on the old set point; the PD holds it
// against the load, |Δq| is the load change over kp). At end_s the commanded target returns.

#include <string>

#include "runtime/faults/fault.hpp"

namespace aerowrench::runtime {

class ServoStall final : public Fault {
 public:
  static constexpr std::string_view kKind = "servo_stall";

  std::string joint;  // a servo joint of the vehicle

  std::string_view kind() const override { return kKind; }
  // The joint name.
  std::string target() const override { return joint; }
  std::optional<DetectorKind> detector() const override { return DetectorKind::servo_stall; }
  // The joint among the vehicle's servos.
  void check_vehicle(const FaultVehicle& vehicle, std::string_view prefix) const override;
  std::unique_ptr<FaultEffect> start(const FaultRun& run) const override;

 protected:
  void check_params(std::string_view prefix) const override;
};

}  // namespace aerowrench::runtime
