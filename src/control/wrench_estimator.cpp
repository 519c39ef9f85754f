#include "control/wrench_estimator.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "check/parameter_check.hpp"
#include "control/euler_kinematics.hpp"

namespace aerowrench::control {
namespace {

bool all_finite(const EstimatorInput& in) {
  return in.eta_rad.allFinite() && in.eta_dot_radps.allFinite() && in.p_dot_I_mps.allFinite() &&
         std::isfinite(in.thrust_cmd_N) && in.torque_cmd_B_Nm.allFinite();
}

// "prefix.name[i]"
std::string indexed_field(std::string_view prefix, std::string_view name, int i) {
  std::string field(prefix);
  field.append(name).append("[").append(std::to_string(i)).append("]");
  return field;
}

// Validates what the estimator is built from (check::ParameterError) and returns params.
const EstimatorParams& validated(const VehicleParams& nominal, const EstimatorParams& params,
                                 double period_s) {
  nominal.validate();
  params.validate();
  check::require_positive("estimator.period_s", period_s);
  for (int i = 0; i < 6; ++i) {
    // Above the Nyquist frequency the sampled estimator cannot have the bandwidth asked of it.
    check::require_in_open_range(indexed_field("estimator", ".natural_frequency_radps", i),
                                 params.natural_frequency_radps[i], 0.0,
                                 std::numbers::pi / period_s);
  }
  return params;
}

}  // namespace

void EstimatorParams::validate(std::string_view prefix) const {
  for (int i = 0; i < 6; ++i) {
    check::require_positive(indexed_field(prefix, ".natural_frequency_radps", i),
                            natural_frequency_radps[i]);
    check::require_positive(indexed_field(prefix, ".damping_ratio", i), damping_ratio[i]);
  }
}

Vec6 EstimatorParams::k1_per_s() const {
  return 2.0 * damping_ratio.cwiseProduct(natural_frequency_radps);  // k1 = 2ζω_n
}

Vec6 EstimatorParams::k2_per_s() const {
  return natural_frequency_radps.cwiseAbs2().cwiseQuotient(k1_per_s());  // k1 k2 = ω_n²
}

EstimatorComponentDiscretization discretize_estimator_component(double natural_frequency_radps,
                                                                double damping_ratio,
                                                                double period_s) {
  const double k1 = 2.0 * damping_ratio * natural_frequency_radps;
  const double k1k2 = natural_frequency_radps * natural_frequency_radps;
  // [ė; ṙ; ẇ] = [0 −1 1; k1k2 −k1 0; 0 0 0][e; r; w]: ė = w − r, ṙ = k1(k2 e − r), (12)–(13).
  Eigen::Matrix3d augmented = Eigen::Matrix3d::Zero();
  augmented(0, 1) = -1.0;
  augmented(0, 2) = 1.0;
  augmented(1, 0) = k1k2;
  augmented(1, 1) = -k1;
  const Eigen::Matrix3d discrete = (augmented * period_s).exp();
  return {discrete.topLeftCorner<2, 2>(), discrete.topRightCorner<2, 1>()};
}

WrenchEstimator::WrenchEstimator(const VehicleParams& nominal, const EstimatorParams& params,
                                 double period_s, CoriolisMatrixFn coriolis)
    : nominal_(nominal),
      params_(params),
      period_s_(period_s),
      coriolis_(coriolis != nullptr ? coriolis : CoriolisMatrixFn{&euler_coriolis_matrix}),
      filter_(validated(nominal, params, period_s), period_s) {}

EstimatorFilter::EstimatorFilter(const EstimatorParams& params, double period_s) {
  for (int i = 0; i < 6; ++i) {
    const EstimatorComponentDiscretization d = discretize_estimator_component(
        params.natural_frequency_radps[i], params.damping_ratio[i], period_s);
    phi11_[i] = d.transition(0, 0);
    phi12_[i] = d.transition(0, 1);
    phi21_[i] = d.transition(1, 0);
    phi22_[i] = d.transition(1, 1);
    gamma1_[i] = d.input_gain(0);
    gamma2_[i] = d.input_gain(1);
  }
}

void EstimatorFilter::reset() {
  e_.setZero();
  r_.setZero();
}

const Vec6& EstimatorFilter::step(const Vec6& w_mean) {
  const Vec6 e_next =
      phi11_.cwiseProduct(e_) + phi12_.cwiseProduct(r_) + gamma1_.cwiseProduct(w_mean);
  r_ = phi21_.cwiseProduct(e_) + phi22_.cwiseProduct(r_) + gamma2_.cwiseProduct(w_mean);  // (12)
  e_ = e_next;
  return r_;
}

WrenchEstimator::SampleTerms WrenchEstimator::terms_of(const EstimatorInput& in) const {
  SampleTerms t;
  const Mat3& inertia = nominal_.inertia_body_kgm2;
  const EulerTrig trig(in.eta_rad);
  const Mat3 R = rotation_from_euler(trig);
  t.Q = euler_rate_to_body_rate(trig);
  t.Q_dot = euler_rate_to_body_rate_derivative(trig, in.eta_dot_radps);
  const Vec3 omega_B = t.Q * in.eta_dot_radps;                   // (1c)
  t.momentum.head<3>() = nominal_.mass_kg * in.p_dot_I_mps;      // (7)
  t.momentum.tail<3>() = t.Q.transpose() * (inertia * omega_B);  // (7): M(η)η̇ = QᵀI_bω
  t.thrust_axis_I = R.col(2);                                    // R i3
  t.thrust_axis_rate_I = R.col(0) * omega_B.y() - R.col(1) * omega_B.x();  // R(ω × i3), (2b)
  t.coriolis_term =
      coriolis_(trig, in.eta_dot_radps, inertia).transpose() * in.eta_dot_radps;  // (9)
  return t;
}

void WrenchEstimator::reset(const EstimatorInput& at_rest) {
  last_input_valid_ = all_finite(at_rest);
  filter_.reset();
  missed_periods_ = 0;
  initialized_ = last_input_valid_;
  if (initialized_) previous_ = terms_of(at_rest);  // x(0) = q(0): e(0) = 0
}

const Vec6& WrenchEstimator::update(const EstimatorInput& sample) {
  if (!all_finite(sample)) {
    last_input_valid_ = false;
    if (initialized_) ++missed_periods_;
    return filter_.output();
  }
  if (!initialized_) {
    reset(sample);
    return filter_.output();
  }
  last_input_valid_ = true;
  const SampleTerms now = terms_of(sample);
  const int steps = missed_periods_ + 1;
  const double h = steps * period_s_;
  const double half_h = 0.5 * h, h2_12 = h * h / 12.0;

  // J = ∫β dt over the interval, β the known part of (9).
  const Vec3 thrust_axis_integral = half_h * (previous_.thrust_axis_I + now.thrust_axis_I) +
                                    h2_12 * (previous_.thrust_axis_rate_I - now.thrust_axis_rate_I);
  const Mat3 Q_integral = half_h * (previous_.Q + now.Q) + h2_12 * (previous_.Q_dot - now.Q_dot);
  Vec6 impulse;
  impulse.head<3>() = -sample.thrust_cmd_N * thrust_axis_integral;  // −u ∫R i3 dt
  impulse(2) += nominal_.mass_kg * nominal_.gravity_mps2 * h;       // + m g h
  impulse.tail<3>() = Q_integral.transpose() * sample.torque_cmd_B_Nm +
                      half_h * (previous_.coriolis_term + now.coriolis_term);  // ∫(Qᵀτ + Cᵀη̇)

  const Vec6 w_mean = (now.momentum - previous_.momentum - impulse) / h;  // mean of w, (9)
  for (int i = 0; i < steps; ++i) filter_.step(w_mean);                   // (12)
  previous_ = now;
  missed_periods_ = 0;
  return filter_.output();
}

}  // namespace aerowrench::control
