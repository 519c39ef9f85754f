#include "sim/actuators/rotor_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "check/parameter_check.hpp"
#include "sim/model/model_error.hpp"
#include "sim/model/robot.hpp"

namespace aerowrench::sim {

std::string_view to_string(SpinDirection spin) {
  return spin == SpinDirection::counter_clockwise ? "ccw" : "cw";
}

std::string_view to_string(RotorHub hub) {
  return hub == RotorHub::link_origin ? "link_origin" : "inertial_origin";
}

double spin_sign(SpinDirection spin) {
  return spin == SpinDirection::counter_clockwise ? 1.0 : -1.0;
}

void RotorParams::validate(std::string_view prefix) const {
  const std::string p(prefix);
  if (link.empty()) {
    throw std::invalid_argument(p + ".link is empty: expected the name of a URDF link");
  }
  check::require_positive(p + ".thrust_coeff_Ns2", thrust_coeff_Ns2);
  check::require_non_negative(p + ".drag_coeff_Nms2", drag_coeff_Nms2);
  check::require_non_negative(p + ".min_speed_radps", min_speed_radps);
  check::require_positive(p + ".max_speed_radps", max_speed_radps);
  check::require_greater_than(p + ".max_speed_radps", max_speed_radps, min_speed_radps);
  check::require_positive(p + ".time_constant_up_s", time_constant_up_s);
  check::require_positive(p + ".time_constant_down_s", time_constant_down_s);
}

Rotor::Rotor(RotorParams params) : params_(std::move(params)) {
  params_.validate("rotor '" + params_.link + "'");
  reset(params_.min_speed_radps);
}

void Rotor::reset(double speed_radps) {
  const double w = std::isfinite(speed_radps) ? speed_radps : params_.min_speed_radps;
  speed_radps_ = std::clamp(w, params_.min_speed_radps, params_.max_speed_radps);
  command_radps_ = speed_radps;
  clamped_command_radps_ = speed_radps_;
  mean_speed_squared_ = speed_radps_ * speed_radps_;
}

double Rotor::step(double command_radps, double dt_s) {
  // The field name is built only on failure: this runs every physics step.
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    check::fail("rotor '" + params_.link + "': step dt_s", dt_s, "a finite value > 0", "s");
  }
  command_radps_ = command_radps;
  const double command = std::isfinite(command_radps) ? command_radps : params_.min_speed_radps;
  const double wc = std::clamp(command, params_.min_speed_radps, params_.max_speed_radps);
  clamped_command_radps_ = wc;
  const double e0 = speed_radps_ - wc;  // w(t) = wc + e0·exp(−t/T) over the step
  const bool rising = wc > speed_radps_;
  const double tau = rising ? params_.time_constant_up_s : params_.time_constant_down_s;
  LagFactors& lag = rising ? lag_up_ : lag_down_;
  if (lag.dt_s != dt_s) lag = lag_factors(dt_s, tau);
  const double a = lag.a;
  const double one_minus_a = lag.one_minus_a;
  const double one_minus_a2 = lag.one_minus_a2;
  // Mean of w(t)² over [0, dt]: wc² + 2·wc·e0·(T/dt)(1 − a) + e0²·(T/(2dt))(1 − a²).
  mean_speed_squared_ = wc * wc + 2.0 * wc * e0 * (tau / dt_s) * one_minus_a +
                        e0 * e0 * (0.5 * tau / dt_s) * one_minus_a2;
  speed_radps_ = wc + e0 * a;
  return speed_radps_;
}

Rotor::LagFactors Rotor::lag_factors(double dt_s, double tau_s) {
  LagFactors lag;
  lag.dt_s = dt_s;
  lag.a = std::exp(-dt_s / tau_s);
  // −expm1 keeps (1 − a) accurate when dt ≪ T.
  lag.one_minus_a = -std::expm1(-dt_s / tau_s);
  lag.one_minus_a2 = -std::expm1(-2.0 * dt_s / tau_s);
  return lag;
}

double Rotor::reaction_torque_Nm() const {
  return -efficiency_ * spin_sign(params_.spin) * params_.drag_coeff_Nms2 *
         mean_speed_squared_;  // (3d)
}

void Rotor::set_efficiency(double efficiency) {
  if (!(efficiency >= 0.0 && efficiency <= 1.0)) {
    throw std::invalid_argument("rotor '" + params_.link + "': efficiency = " +
                                std::to_string(efficiency) + ": expected a value in [0, 1]");
  }
  efficiency_ = efficiency;
}

Eigen::Vector3d rotor_hub_in_link(const UrdfModel& model, const RotorParams& rotor) {
  const Link& link = model.links[static_cast<std::size_t>(model.link_index(rotor.link))];
  if (rotor.hub == RotorHub::link_origin) return Eigen::Vector3d::Zero();
  if (!link.inertial_origin_L) {
    throw ModelError(model.source_path.string() + ": rotor link '" + rotor.link +
                     "' has no <inertial>, so hub: inertial_origin has no point to take; give the "
                     "link an <inertial> origin or use hub: link_origin");
  }
  return link.inertial_origin_L->translation();
}

RotorSet::RotorSet(std::vector<RotorParams> params, const Robot& robot) : robot_(&robot) {
  const UrdfModel& model = robot.model();
  rotors_.reserve(params.size());
  for (auto& p : params) {
    hubs_L_.push_back(rotor_hub_in_link(model, p));
    hubs_.push_back(robot.link_point(model.link_index(p.link), hubs_L_.back()));
    rotors_.emplace_back(std::move(p));
  }
}

namespace {

void check_size(const char* what, const Eigen::VectorXd& v, int expected) {
  if (v.size() != expected) {
    throw std::invalid_argument(std::string("RotorSet::") + what + ": " + std::to_string(v.size()) +
                                " values for " + std::to_string(expected) + " rotors");
  }
}

}  // namespace

void RotorSet::reset(const Eigen::VectorXd& speeds_radps) {
  check_size("reset", speeds_radps, size());
  for (int i = 0; i < size(); ++i) rotors_[static_cast<std::size_t>(i)].reset(speeds_radps[i]);
}

void RotorSet::step(const Eigen::VectorXd& commands_radps, double dt_s) {
  check_size("step", commands_radps, size());
  for (int i = 0; i < size(); ++i) {
    rotors_[static_cast<std::size_t>(i)].step(commands_radps[i], dt_s);
  }
}

void RotorSet::apply(Robot& robot, std::vector<RotorLoad>* loads) const {
  if (&robot != robot_) {
    throw std::invalid_argument("RotorSet::apply: robot '" + robot.model().name +
                                "' is not the robot the rotors were built for");
  }
  if (loads != nullptr) loads->resize(rotors_.size());
  for (std::size_t i = 0; i < rotors_.size(); ++i) {
    const Rotor& rotor = rotors_[i];
    const Robot::LinkPointW hub = robot.link_point_W(hubs_[i]);
    const Eigen::Vector3d force_W_N = rotor.thrust_N() * hub.z_W;              // (3a)
    const Eigen::Vector3d torque_W_Nm = rotor.reaction_torque_Nm() * hub.z_W;  // (3d)
    robot.apply_wrench_W(hubs_[i], hub, force_W_N, torque_W_Nm);
    if (loads != nullptr) (*loads)[i] = {hubs_[i].link, force_W_N, hub.point_W_m, torque_W_Nm};
  }
}

void RotorSet::apply(Robot& robot) const { apply(robot, nullptr); }

void RotorSet::apply(Robot& robot, std::vector<RotorLoad>& loads) const { apply(robot, &loads); }

Eigen::VectorXd RotorSet::commanded_speeds_radps() const {
  Eigen::VectorXd out(size());
  for (int i = 0; i < size(); ++i)
    out[i] = rotors_[static_cast<std::size_t>(i)].commanded_speed_radps();
  return out;
}

Eigen::VectorXd RotorSet::speeds_radps() const {
  Eigen::VectorXd out(size());
  for (int i = 0; i < size(); ++i) out[i] = rotors_[static_cast<std::size_t>(i)].speed_radps();
  return out;
}

Eigen::VectorXd RotorSet::thrusts_N() const {
  Eigen::VectorXd out(size());
  for (int i = 0; i < size(); ++i) out[i] = rotors_[static_cast<std::size_t>(i)].thrust_N();
  return out;
}

Eigen::VectorXd RotorSet::reaction_torques_Nm() const {
  Eigen::VectorXd out(size());
  for (int i = 0; i < size(); ++i)
    out[i] = rotors_[static_cast<std::size_t>(i)].reaction_torque_Nm();
  return out;
}

}  // namespace aerowrench::sim
