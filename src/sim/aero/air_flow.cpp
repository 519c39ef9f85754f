#include "sim/aero/air_flow.hpp"

#include <stdexcept>

namespace aerowrench::sim {

void CombinedAirFlow::add(std::unique_ptr<AirFlow> flow) {
  if (!flow) {
    throw std::invalid_argument("CombinedAirFlow::add: flow = nullptr: expected a flow");
  }
  flows_.push_back(std::move(flow));
}

void CombinedAirFlow::advance_to(double t_s) {
  for (const auto& flow : flows_) {
    flow->advance_to(t_s);
  }
}

Eigen::Vector3d CombinedAirFlow::air_velocity_W(const Eigen::Vector3d& p_W_m) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& flow : flows_) {
    sum += flow->air_velocity_W(p_W_m);
  }
  return sum;
}

}  // namespace aerowrench::sim
