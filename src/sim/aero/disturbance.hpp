#pragma once
// Disturbances on the vehicle: the common interface and the quantities it exchanges.
//
// A disturbance maps (time, vehicle state, rotor speeds) to a wrench about the vehicle's
// reference point O in the simulation world frame W (z up). It knows nothing of Bullet: the
// caller reads the state of O from the simulated base and applies the result as a force at O and
// a pure torque (e.g. Robot::apply_force_W(0, force_W_N, p_W_m) and apply_torque_W(0,
// torque_W_Nm)). The co-simulation (runtime/co_simulation.cpp) takes O = the URDF base link
// origin, the centre of the rotor plane, which is the centre of mass (COM) of the nominal
// Pelican; added masses and arms move the true COM away from it, and the wrench is still exact
// because force and torque are both taken about O. Below, "COM" in field comments means O.
//
// Frames. W: world, z up. B: the vehicle's URDF body frame (x forward, y left, z up). Body-fixed
// points (application points, rotor hubs, drag sample points) are given in B axes relative to O.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>

namespace aerowrench::sim {

// Rigid-body state of the vehicle, world frame (same fields as runtime::BodyStateWorld).
struct VehicleState {
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();            // COM position
  Eigen::Vector3d v_W_mps = Eigen::Vector3d::Zero();          // COM velocity
  Eigen::Quaterniond q_W_B = Eigen::Quaterniond::Identity();  // body B → world W
  Eigen::Vector3d omega_W_radps = Eigen::Vector3d::Zero();    // angular velocity, W axes

  // World position and velocity of the body-fixed point at r_B_m (B axes, from the COM).
  Eigen::Vector3d point_position_W(const Eigen::Vector3d& r_B_m) const;
  Eigen::Vector3d point_velocity_W(const Eigen::Vector3d& r_B_m) const;
};

// A force through the COM plus a torque (about the COM), world frame.
struct Wrench {
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_W_Nm = Eigen::Vector3d::Zero();

  Wrench& operator+=(const Wrench& other);
};
Wrench operator+(Wrench a, const Wrench& b);

// The wrench about the COM of force f_W_N acting at the point r_W_m from the COM (W axes):
// force f, torque r × f.
Wrench force_at_offset(const Eigen::Vector3d& f_W_N, const Eigen::Vector3d& r_W_m);

class Disturbance {
 public:
  virtual ~Disturbance() = default;
  // The wrench at time t_s [s] on the vehicle in `state`. Calls must come with non-decreasing
  // t_s (stochastic models advance their noise to t_s; std::invalid_argument otherwise).
  // rotor_speeds_radps: the actual rotor speeds, one per rotor, in the order the model's
  // parameters list the rotors (only rotor drag reads them; others accept an empty span).
  virtual Wrench wrench(double t_s, const VehicleState& state,
                        std::span<const double> rotor_speeds_radps) = 0;
};

}  // namespace aerowrench::sim
