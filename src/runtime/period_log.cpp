#include "runtime/period_log.hpp"

#include "control/angle_wrap.hpp"
#include "control/euler_kinematics.hpp"
#include "runtime/passivity_sample.hpp"

namespace aerowrench::runtime {

using control::Vec3;

Vec3 euler_world(const Vec3& eta_paper) { return {eta_paper[0], -eta_paper[1], -eta_paper[2]}; }

WorldMoments::WorldMoments(const control::EulerTrig& trig)
    : R_I_B_Q_inverse_transpose_(control::rotation_from_euler(trig) *
                                 control::body_rate_to_euler_rate(trig).transpose()) {}

Vec3 WorldMoments::operator()(const Vec3& tau_eta) const {
  return inertial_to_world(R_I_B_Q_inverse_transpose_ * tau_eta);  // τ_η = Qᵀ τ_B
}

Vec3 moment_world(const Vec3& tau_eta, const Vec3& eta_paper) {
  return WorldMoments(control::EulerTrig(eta_paper))(tau_eta);
}

PeriodLog::PeriodLog(const control::PassivityParams& params, double period_s)
    : params_(params), period_s_(period_s) {}

void PeriodLog::begin(double t_s, const BodyStateWorld& truth, const BodyStatePaper& truth_paper,
                      const control::EulerTrig& eta_trig, const ReferenceWorld& reference,
                      const std::optional<control::Vec6>& truth_last_period,
                      const std::optional<WrenchSplit>& physical_last_period, Plant& plant) {
  LogRow row;
  row.t_s = t_s;
  row.p_W_m = truth.p_W_m;
  row.p_d_W_m = reference.p_W_m;
  row.eta_W_rad = euler_world(truth_paper.eta_rad);
  row.e_p_norm_m = (truth.p_W_m - reference.p_W_m).norm();
  const WorldMoments to_world(eta_trig);
  if (truth_last_period) {
    row.truth_paper = *truth_last_period;
    row.f_true_W_N = inertial_to_world(truth_last_period->head<3>());
    row.tau_true_W_Nm = to_world(truth_last_period->tail<3>());
  }
  if (physical_last_period) {
    for (std::size_t i = 0; i < kWrenchSourceCount; ++i) {
      const control::Vec6& part = (*physical_last_period)[i];
      row.physical_W[i].f_W_N = inertial_to_world(part.head<3>());
      row.physical_W[i].tau_W_Nm = to_world(part.tail<3>());
    }
  }
  row.rotor_applied_radps = plant.rotors().speeds_radps();
  if (const sim::ServoSet* servos = plant.servos()) {
    for (int i = 0; i < servos->size(); ++i) {
      row.joint_q.push_back(plant.robot().joint_position(servos->joint_index(i)));
      row.joint_tau.push_back(servos->applied_torques()[i]);
      row.joint_target.push_back(servos->targets()[i]);
    }
  }
  if (const sim::ArmKinematics* arm = plant.arm()) {
    row.p_tool_W_m =
        plant.robot().base_pose_W() * arm->tool_position_B(plant.arm_joint_positions());
  }
  control::FlatReference reference_paper;
  reference_paper.p_d_I_m = world_to_inertial(reference.p_W_m);
  reference_paper.p_dot_d_I_mps = world_to_inertial(reference.v_W_mps);
  pending_.push_back({std::move(row), truth_paper, eta_trig, to_world, reference_paper});
}

LogRow PeriodLog::complete(const ControlResponse& response) {
  Pending pending = std::move(pending_.front());
  pending_.pop_front();
  LogRow& row = pending.row;
  const Vec3& eta_paper = pending.truth.eta_rad;
  row.estimate_paper = response.wrench_estimate;
  row.f_hat_W_N = inertial_to_world(response.wrench_estimate.head<3>());
  row.tau_hat_W_Nm = pending.to_world(response.wrench_estimate.tail<3>());
  row.eta_d_W_rad = euler_world(response.controller.eta_d_rad);
  // The true attitude against the desired one (the controller's own e_η uses the measured one).
  Vec3 e_eta = eta_paper - response.controller.eta_d_rad;
  e_eta[2] = control::wrap_to_pi(e_eta[2]);
  row.e_eta_norm_rad = e_eta.norm();
  row.rotor_cmd_radps = response.rotor_speed_cmd_radps;
  row.thrust_cmd_N = response.thrust_cmd_N;
  row.mixer_saturated = response.allocation.saturated;
  row.passivity = control::passivity_terms(
      passivity_sample(pending.truth, pending.reference, response.controller,
                       response.wrench_estimate, row.truth_paper),
      pending.eta_trig, params_);
  row.passivity_balance = control::passivity_balance(previous_.value_or(row.passivity),
                                                     row.passivity, previous_ ? period_s_ : 0.0);
  previous_ = row.passivity;
  return std::move(row);
}

}  // namespace aerowrench::runtime
