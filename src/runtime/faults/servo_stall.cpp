#include "runtime/faults/servo_stall.hpp"

#include <algorithm>
#include <stdexcept>

#include "check/parameter_check.hpp"

namespace aerowrench::runtime {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

class ServoStallEffect final : public FaultEffect {
 public:
  ServoStallEffect(const ServoStall& fault, int servo) : fault_(fault), servo_(servo) {}

  bool acts_on_servos() const override { return true; }
  void hold_servos(double t_s, const Eigen::VectorXd& q, sim::ServoSet& servos) override {
    if (!fault_.active(t_s)) {
      hold_.reset();
      return;
    }
    if (!hold_) hold_ = q[servo_];
    servos.set_target(servo_, *hold_);
  }

 private:
  ServoStall fault_;
  int servo_;                   // its index in the ServoSet
  std::optional<double> hold_;  // the held position [rad or m], while active
};

}  // namespace

void ServoStall::check_params(std::string_view prefix) const {
  if (joint.empty()) {
    throw std::invalid_argument(check::field(prefix, "joint") + ": expected a servo joint name");
  }
}

void ServoStall::check_vehicle(const FaultVehicle& vehicle, std::string_view prefix) const {
  const auto& servos = vehicle.servo_joints;
  if (std::find(servos.begin(), servos.end(), joint) == servos.end()) {
    throw std::invalid_argument(check::field(prefix, "joint") + " = '" + joint +
                                "': not a servo joint of " + vehicle.vehicle_path.string() +
                                " (servos: " + joined(servos) + ")");
  }
}

std::unique_ptr<FaultEffect> ServoStall::start(const FaultRun& run) const {
  const auto& servos = run.servo_joints;
  const auto servo = std::find(servos.begin(), servos.end(), joint) - servos.begin();
  if (servo == static_cast<long>(servos.size())) {
    throw std::invalid_argument("servo_stall: joint '" + joint +
                                "' is not a servo (servos: " + joined(servos) + ")");
  }
  return std::make_unique<ServoStallEffect>(*this, static_cast<int>(servo));
}

}  // namespace aerowrench::runtime
