#include "sim/aero/disturbance.hpp"

namespace aerowrench::sim {

Eigen::Vector3d VehicleState::point_position_W(const Eigen::Vector3d& r_B_m) const {
  return p_W_m + q_W_B * r_B_m;
}

Eigen::Vector3d VehicleState::point_velocity_W(const Eigen::Vector3d& r_B_m) const {
  return v_W_mps + omega_W_radps.cross(q_W_B * r_B_m);
}

Wrench& Wrench::operator+=(const Wrench& other) {
  force_W_N += other.force_W_N;
  torque_W_Nm += other.torque_W_Nm;
  return *this;
}

Wrench operator+(Wrench a, const Wrench& b) { return a += b; }

Wrench force_at_offset(const Eigen::Vector3d& f_W_N, const Eigen::Vector3d& r_W_m) {
  return Wrench{f_W_N, r_W_m.cross(f_W_N)};
}

}  // namespace aerowrench::sim
