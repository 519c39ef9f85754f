// Tests of the momentum-based estimator (12) against the analytic response of G(s) of (11),
// on an ideal vehicle: the nominal model (4) itself, integrated with RK4 far below the control
// period, with a known unknown wrench w(t) and commands held over each period as the runtime
// holds them. The plant's rotational dynamics are integrated in body coordinates (Euler's
// equation, (2c)), not through M and C, so the estimator's use of them is checked, not copied.

#include "control/wrench_estimator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "check/parameter_check.hpp"
#include "control/euler_kinematics.hpp"
#include "control/nominal_model.hpp"

namespace aerowrench::control {
namespace {

constexpr double kPeriod = 0.01;  // T [s], the project's 100 Hz
constexpr int kSubsteps = 100;    // RK4 steps per period
constexpr double kRk4Step = kPeriod / kSubsteps;

// ---------------------------------------------------------------------------------------------
// Closed-form responses of G(s) = ω²/(s² + 2ζωs + ω²) from rest at τ = 0.
//   h(τ): the homogeneous solution with h(0) = 1, ḣ(0) = 0 (so the unit step response is 1 − h);
//   g(τ) = −ḣ(τ): the impulse response (g(0) = 0, ġ(0) = ω²).
//   ζ < 1, ω_d = ω√(1−ζ²):  h = e^{−ζωτ}(cos ω_dτ + ζω/ω_d sin ω_dτ),  g = ω²/ω_d e^{−ζωτ} sin ω_dτ
//   ζ = 1:                  h = (1 + ωτ)e^{−ωτ},                       g = ω²τ e^{−ωτ}
//   ζ > 1, s± = −ω(ζ ∓ √(ζ²−1)):  h = (s₊e^{s₋τ} − s₋e^{s₊τ})/(s₊ − s₋),
//                                  g = ω²(e^{s₊τ} − e^{s₋τ})/(s₊ − s₋)
// Ramp a·τ: integrating ḧ + 2ζωḣ + ω²h = 0 from 0 to τ gives ∫h = (2ζω(1 − h) + g)/ω², so
//   y = a(τ − ∫₀^τ h) = a(τ − (2ζω(1 − h(τ)) + g(τ))/ω²).
// Sine A sin Ωτ: y = y_ss + y_h with y_ss = A|G(jΩ)| sin(Ωτ + ∠G(jΩ)) and the homogeneous part
//   y_h = −y_ss(0) h(τ) − ẏ_ss(0) g(τ)/ω²  (h and g/ω² are the solutions with unit value and
//   unit slope at 0), so that y(0) = ẏ(0) = 0.
class SecondOrderResponse {
 public:
  SecondOrderResponse(double natural_frequency_radps, double damping_ratio)
      : w_(natural_frequency_radps), z_(damping_ratio) {}

  double h(double t) const {
    if (t <= 0.0) return 1.0;
    if (std::abs(z_ - 1.0) < 1e-12) return (1.0 + w_ * t) * std::exp(-w_ * t);
    if (z_ < 1.0) {
      const double wd = w_ * std::sqrt(1.0 - z_ * z_);
      return std::exp(-z_ * w_ * t) * (std::cos(wd * t) + z_ * w_ / wd * std::sin(wd * t));
    }
    const double root = std::sqrt(z_ * z_ - 1.0);
    const double s_plus = -w_ * (z_ - root), s_minus = -w_ * (z_ + root);
    return (s_plus * std::exp(s_minus * t) - s_minus * std::exp(s_plus * t)) / (s_plus - s_minus);
  }
  double g(double t) const {
    if (t <= 0.0) return 0.0;
    if (std::abs(z_ - 1.0) < 1e-12) return w_ * w_ * t * std::exp(-w_ * t);
    if (z_ < 1.0) {
      const double wd = w_ * std::sqrt(1.0 - z_ * z_);
      return w_ * w_ / wd * std::exp(-z_ * w_ * t) * std::sin(wd * t);
    }
    const double root = std::sqrt(z_ * z_ - 1.0);
    const double s_plus = -w_ * (z_ - root), s_minus = -w_ * (z_ + root);
    return w_ * w_ * (std::exp(s_plus * t) - std::exp(s_minus * t)) / (s_plus - s_minus);
  }
  double step(double amplitude, double t) const { return t <= 0.0 ? 0.0 : amplitude * (1 - h(t)); }
  double ramp(double slope, double t) const {
    if (t <= 0.0) return 0.0;
    return slope * (t - (2.0 * z_ * w_ * (1.0 - h(t)) + g(t)) / (w_ * w_));
  }
  double sine(double amplitude, double frequency_radps, double t) const {
    if (t <= 0.0) return 0.0;
    const double W = frequency_radps;
    const double re = w_ * w_ - W * W, im = 2.0 * z_ * w_ * W;
    const double gain = w_ * w_ / std::hypot(re, im), phase = -std::atan2(im, re);
    const double y_ss = amplitude * gain * std::sin(W * t + phase);
    const double y_ss0 = amplitude * gain * std::sin(phase);
    const double y_ss_dot0 = amplitude * gain * W * std::cos(phase);
    return y_ss - y_ss0 * h(t) - y_ss_dot0 * g(t) / (w_ * w_);
  }
  // Decay rate of the slowest mode [1/s]: ζω for ζ <= 1, ω(ζ − √(ζ²−1)) ≈ ω/(2ζ) for ζ > 1.
  double slowest_decay_rate() const {
    return z_ <= 1.0 ? z_ * w_ : w_ * (z_ - std::sqrt(z_ * z_ - 1.0));
  }
  // ∫₀^∞ |g| and max g, by summation at 1e-4 s over 20 time constants of the slowest mode
  // (e^{−20} ≈ 2e-9 left out) plus 20/ω for the rise (for tolerances).
  double impulse_response_l1() const {
    double sum = 0.0;
    const double horizon = 20.0 / slowest_decay_rate() + 20.0 / w_;
    for (double t = 0.0; t < horizon; t += 1e-4) sum += std::abs(g(t)) * 1e-4;
    return sum;
  }
  double impulse_response_peak() const {
    double peak = 0.0;
    for (double t = 0.0; t < 20.0 / w_; t += 1e-4) peak = std::max(peak, std::abs(g(t)));
    return peak;
  }

 private:
  double w_, z_;
};

// The helper solves what it claims: y(0) = ẏ(0) = 0 and ÿ + 2ζωẏ + ω²y = ω²w, by differences.
TEST(SecondOrderResponseHelper, SolvesTheDifferentialEquation) {
  for (double zeta : {0.4, 1.0, 2.5}) {
    const SecondOrderResponse G(6.0, zeta);
    const double d = 1e-4;
    const auto residual = [&](const std::function<double(double)>& y, double w, double t) {
      const double y_dot = (y(t + d) - y(t - d)) / (2 * d);
      const double y_ddot = (y(t + d) - 2 * y(t) + y(t - d)) / (d * d);
      return y_ddot + 2 * zeta * 6.0 * y_dot + 36.0 * y(t) - 36.0 * w;
    };
    for (double t : {0.05, 0.3, 0.9, 2.0}) {
      EXPECT_NEAR(residual([&](double s) { return G.step(1.5, s); }, 1.5, t), 0.0, 1e-5);
      EXPECT_NEAR(residual([&](double s) { return G.ramp(0.7, s); }, 0.7 * t, t), 0.0, 1e-5);
      EXPECT_NEAR(
          residual([&](double s) { return G.sine(2.0, 3.0, s); }, 2.0 * std::sin(3.0 * t), t), 0.0,
          1e-4);
    }
    for (const auto& y : std::vector<std::function<double(double)>>{
             [&](double s) { return G.step(1.5, s); }, [&](double s) { return G.ramp(0.7, s); },
             [&](double s) { return G.sine(2.0, 3.0, s); }}) {
      EXPECT_NEAR(y(1e-5), 0.0, 1e-8);  // starts at rest: O(τ²)
      EXPECT_NEAR(y(2e-5) - 2.0 * y(1e-5), 0.0, 1e-8);
    }
    // ∫|g| is the total variation of the step response 1 − h: 1 if it is monotone (ζ >= 1);
    // for ζ < 1 its extrema 1 − (−q)ⁿ at nπ/ω_d, q = e^{−ζπ/√(1−ζ²)}, give (1 + q)/(1 − q).
    const double q =
        std::exp(-zeta * std::numbers::pi / std::sqrt(std::max(1.0 - zeta * zeta, 0.0)));
    EXPECT_NEAR(G.impulse_response_l1(), zeta >= 1.0 ? 1.0 : (1.0 + q) / (1.0 - q), 1e-3);
  }
}

// ---------------------------------------------------------------------------------------------
// Test signals for one component of w, starting at t_s (a sample instant). The RK4 integrator
// asks for w on substep [t0, t0 + h] at t0 + dt; a step is constant on every substep.
struct Signal {
  enum class Kind { step, ramp, sine } kind = Kind::step;
  double amplitude = 0.0;        // step height, ramp slope [per s], sine amplitude
  double frequency_radps = 0.0;  // sine only
  double start_s = 0.0;

  double value(double t0, double dt) const {
    if (t0 < start_s - 0.5 * kRk4Step) return 0.0;
    const double t = t0 + dt - start_s;
    switch (kind) {
      case Kind::step:
        return amplitude;
      case Kind::ramp:
        return amplitude * t;
      case Kind::sine:
        return amplitude * std::sin(frequency_radps * t);
    }
    return 0.0;
  }
  double response(const SecondOrderResponse& G, double t) const {
    switch (kind) {
      case Kind::step:
        return G.step(amplitude, t - start_s);
      case Kind::ramp:
        return G.ramp(amplitude, t - start_s);
      case Kind::sine:
        return G.sine(amplitude, frequency_radps, t - start_s);
    }
    return 0.0;
  }
  // Leading error of the held interval means at the samples (header of wrench_estimator.hpp):
  // (T²/12)(G ẅ)(t_k), where ẅ has a smooth part and, at t_s, the impulse of the jump in ẇ.
  double staircase_error_bound(const SecondOrderResponse& G) const {
    const double T2_12 = kPeriod * kPeriod / 12.0;
    switch (kind) {
      case Kind::step:
        return 0.0;  // constant on every interval: exact
      case Kind::ramp:
        return T2_12 * std::abs(amplitude) * G.impulse_response_peak();
      case Kind::sine: {
        const double W = frequency_radps, A = std::abs(amplitude);
        return T2_12 * (A * W * W * G.impulse_response_l1() + A * W * G.impulse_response_peak());
      }
    }
    return 0.0;
  }
};

// ---------------------------------------------------------------------------------------------
// The ideal vehicle: (4a) in Σi and Euler's equation (2c) in Σb, with τ_u of (4b) entering the
// body as Q⁻ᵀτ_u. State at t: ṗ, η, η̇ (position is irrelevant to the estimator).
struct PlantState {
  Vec3 p_dot_I = Vec3::Zero();
  Vec3 eta = Vec3::Zero();
  Vec3 eta_dot = Vec3::Zero();
};

struct PlantRate {
  Vec3 p_ddot_I, eta_dot, eta_ddot;
};

using WrenchFn = std::function<Vec6(double t0, double dt)>;

PlantRate plant_rate(const VehicleParams& v, const PlantState& s, double thrust_N,
                     const Vec3& torque_B, const Vec6& wrench) {
  const Mat3 R = rotation_from_euler(s.eta);
  const Mat3 Q = euler_rate_to_body_rate(s.eta);
  const Mat3 Q_dot = euler_rate_to_body_rate_derivative(s.eta, s.eta_dot);
  const Vec3 omega_B = Q * s.eta_dot;
  const Mat3& I = v.inertia_body_kgm2;
  PlantRate d;
  d.p_ddot_I = Vec3(0, 0, v.gravity_mps2) - thrust_N / v.mass_kg * R.col(2) +
               wrench.head<3>() / v.mass_kg;  // (4a)
  const Vec3 torque_u_B = Q.transpose().inverse() * wrench.tail<3>();
  const Vec3 omega_dot_B = I.inverse() * (torque_B + torque_u_B - omega_B.cross(I * omega_B));
  d.eta_dot = s.eta_dot;
  d.eta_ddot = Q.inverse() * (omega_dot_B - Q_dot * s.eta_dot);  // ω̇ = Qη̈ + Q̇η̇
  return d;
}

PlantState advanced(const PlantState& s, const PlantRate& d, double h) {
  return {s.p_dot_I + h * d.p_ddot_I, s.eta + h * d.eta_dot, s.eta_dot + h * d.eta_ddot};
}

// Attitude reference flown by a simple attitude controller (test scaffolding, not the paper's).
struct Reference {
  Vec3 roll_pitch_amplitude_rad = Vec3::Zero();  // (φ, θ, unused)
  Vec3 frequency_radps = Vec3::Zero();           // (φ, θ, ψ)
  double yaw_amplitude_rad = 0.0;
  double yaw_rate_radps = 0.0;  // ψ_ref = A sin(Ω t) + rate·t

  void at(double t, Vec3& eta, Vec3& eta_dot, Vec3& eta_ddot) const {
    for (int i = 0; i < 2; ++i) {
      const double A = roll_pitch_amplitude_rad[i], W = frequency_radps[i], ph = 0.7 * i;
      eta[i] = A * std::sin(W * t + ph);
      eta_dot[i] = A * W * std::cos(W * t + ph);
      eta_ddot[i] = -A * W * W * std::sin(W * t + ph);
    }
    const double A = yaw_amplitude_rad, W = frequency_radps[2];
    eta[2] = A * std::sin(W * t) + yaw_rate_radps * t;
    eta_dot[2] = A * W * std::cos(W * t) + yaw_rate_radps;
    eta_ddot[2] = -A * W * W * std::sin(W * t);
  }
};

Reference hover() { return {}; }
Reference moderate_maneuver() { return {Vec3(0.3, 0.25, 0.0), Vec3(2.0, 1.7, 0.9), 0.5, 0.0}; }
// |η̇| between ~2 and ~4.5 rad/s: fast roll and pitch oscillations while spinning in yaw.
Reference fast_rotation() { return {Vec3(0.4, 0.35, 0.0), Vec3(5.0, 6.0, 2.0), 0.5, 3.0}; }

struct Command {
  double thrust_N;
  Vec3 torque_B;
};

// Computed at t_k from the sampled state, then held over (t_k, t_{k+1}]: exact tracking law
// ω̇_des = Q(η̈_ref + K_d ė + K_p e) + Q̇η̇, τ = I ω̇_des + ω × Iω (ω_c = 12 rad/s, ζ = 1),
// thrust m(g + 2ż)/(cos φ cos θ) (damps the vertical drift a force wrench causes).
Command attitude_command(const VehicleParams& v, const Reference& ref, double t,
                         const PlantState& s) {
  Vec3 eta_r, eta_dot_r, eta_ddot_r;
  ref.at(t, eta_r, eta_dot_r, eta_ddot_r);
  const double kp = 144.0, kd = 24.0;
  const Mat3 Q = euler_rate_to_body_rate(s.eta);
  const Vec3 omega_B = Q * s.eta_dot;
  const Vec3 eta_ddot_des = eta_ddot_r + kd * (eta_dot_r - s.eta_dot) + kp * (eta_r - s.eta);
  const Vec3 omega_dot_des =
      Q * eta_ddot_des + euler_rate_to_body_rate_derivative(s.eta, s.eta_dot) * s.eta_dot;
  const Mat3& I = v.inertia_body_kgm2;
  Command c;
  c.torque_B = I * omega_dot_des + omega_B.cross(I * omega_B);
  c.thrust_N = v.mass_kg * (v.gravity_mps2 + 2.0 * s.p_dot_I.z()) /
               (std::cos(s.eta[0]) * std::cos(s.eta[1]));
  return c;
}

struct Trajectory {
  std::vector<double> t;
  std::vector<EstimatorInput>
      samples;  // samples[k]: state at t_k, command held over (t_{k−1}, t_k]
  std::vector<PlantState> states;
  // coriolis_integral[k]: ∫ C(η, η̇)ᵀη̇ dt over (t_{k−1}, t_k] by the composite trapezoid on the
  // RK4 substeps (relative error (h/T)² = 1e-4 of the estimator's own trapezoid error); [0] = 0.
  std::vector<Vec3> coriolis_integral;
};

Vec3 coriolis_term(const VehicleParams& v, const Vec3& eta, const Vec3& eta_dot) {
  return euler_coriolis_matrix(eta, eta_dot, v.inertia_body_kgm2).transpose() * eta_dot;  // (9)
}

Trajectory simulate(const VehicleParams& v, const Reference& ref, const WrenchFn& wrench,
                    double duration_s) {
  Trajectory out;
  PlantState s;
  Vec3 unused1, unused2;
  ref.at(0.0, s.eta, unused1, unused2);
  s.eta_dot = unused1;
  const int periods = static_cast<int>(std::lround(duration_s / kPeriod));
  Command held{v.mass_kg * v.gravity_mps2, Vec3::Zero()};
  for (int k = 0; k <= periods; ++k) {
    const double t_k = k * kPeriod;
    EstimatorInput in;
    in.eta_rad = s.eta;
    in.eta_dot_radps = s.eta_dot;
    in.p_dot_I_mps = s.p_dot_I;
    in.thrust_cmd_N = held.thrust_N;
    in.torque_cmd_B_Nm = held.torque_B;
    out.t.push_back(t_k);
    out.samples.push_back(in);
    out.states.push_back(s);
    if (k == 0) out.coriolis_integral.push_back(Vec3::Zero());
    if (k == periods) break;
    held = attitude_command(v, ref, t_k, s);
    Vec3 coriolis_integral = Vec3::Zero();
    for (int n = 0; n < kSubsteps; ++n) {
      coriolis_integral += 0.5 * kRk4Step * coriolis_term(v, s.eta, s.eta_dot);
      const double t0 = t_k + n * kRk4Step, h = kRk4Step;
      const auto rate = [&](const PlantState& x, double dt) {
        return plant_rate(v, x, held.thrust_N, held.torque_B, wrench(t0, dt));
      };
      const PlantRate k1 = rate(s, 0.0);
      const PlantRate k2 = rate(advanced(s, k1, h / 2), h / 2);
      const PlantRate k3 = rate(advanced(s, k2, h / 2), h / 2);
      const PlantRate k4 = rate(advanced(s, k3, h), h);
      s.p_dot_I += h / 6 * (k1.p_ddot_I + 2 * k2.p_ddot_I + 2 * k3.p_ddot_I + k4.p_ddot_I);
      s.eta += h / 6 * (k1.eta_dot + 2 * k2.eta_dot + 2 * k3.eta_dot + k4.eta_dot);
      s.eta_dot += h / 6 * (k1.eta_ddot + 2 * k2.eta_ddot + 2 * k3.eta_ddot + k4.eta_ddot);
      coriolis_integral += 0.5 * kRk4Step * coriolis_term(v, s.eta, s.eta_dot);
    }
    out.coriolis_integral.push_back(coriolis_integral);
  }
  return out;
}

// Runs an estimator over the trajectory: reset at t_0, update at every later sample.
std::vector<Vec6> estimate(WrenchEstimator& estimator, const Trajectory& trajectory) {
  std::vector<Vec6> r;
  estimator.reset(trajectory.samples.front());
  r.push_back(estimator.estimate());
  for (std::size_t k = 1; k < trajectory.samples.size(); ++k) {
    r.push_back(estimator.update(trajectory.samples[k]));
  }
  return r;
}

// Bound on the estimate error that the estimator's plain trapezoid on c = C(η, η̇)ᵀη̇ causes
// (header of wrench_estimator.hpp), per moment component j. Over each interval the trapezoid
// errs on the mean unknown input by e_k = (T/2 (c_{k−1} + c_k) − ∫c dt)/T, of order
// (T²/12)·c̈ — but c̈ is not smooth across samples (the held torque jumps there, and with it η̈
// and ċ), so e_k is taken from the finely integrated trajectory, not from sample differences.
// The map from that staircase to r_k is the step-invariant G_j, so |error in r_j| ≤
// ∫|g_j| dt · max_k |e_k,j| (the total variation of the step response; 1 for ζ >= 1).
Vec3 coriolis_quadrature_bound(const VehicleParams& v, const Trajectory& trajectory,
                               const EstimatorParams& params) {
  Vec3 worst = Vec3::Zero();
  for (std::size_t k = 1; k < trajectory.samples.size(); ++k) {
    const EstimatorInput& a = trajectory.samples[k - 1];
    const EstimatorInput& b = trajectory.samples[k];
    const Vec3 trapezoid = 0.5 * kPeriod *
                           (coriolis_term(v, a.eta_rad, a.eta_dot_radps) +
                            coriolis_term(v, b.eta_rad, b.eta_dot_radps));
    worst = worst.cwiseMax(((trapezoid - trajectory.coriolis_integral[k]) / kPeriod).cwiseAbs());
  }
  Vec3 bound;
  for (int j = 0; j < 3; ++j) {
    const SecondOrderResponse G(params.natural_frequency_radps[3 + j], params.damping_ratio[3 + j]);
    bound[j] = G.impulse_response_l1() * worst[j];
  }
  return bound;
}

// ---------------------------------------------------------------------------------------------
TEST(EstimatorDiscretization, StepResponseIsTheSampledContinuousOne) {
  for (double zeta : {0.3, 1.0, 1.8}) {
    for (double wn : {2.0, 7.0, 40.0}) {
      const EstimatorComponentDiscretization d = discretize_estimator_component(wn, zeta, kPeriod);
      const SecondOrderResponse G(wn, zeta);
      Eigen::Vector2d z = Eigen::Vector2d::Zero();
      for (int k = 1; k <= 300; ++k) {
        z = d.transition * z + d.input_gain * 1.0;
        ASSERT_NEAR(z(1), G.step(1.0, k * kPeriod), 1e-12) << "ζ " << zeta << " ω " << wn;
        // The other state, e = q − x: from ṙ = k1(k2 e − r), e = r/k2 + ṙ/(k1 k2), ṙ = g.
        const double k1 = 2 * zeta * wn, k2 = wn * wn / k1;
        const double r_dot = G.g(k * kPeriod);  // derivative of the unit step response
        ASSERT_NEAR(z(0), z(1) / k2 + r_dot / (k1 * k2), 1e-12);
      }
    }
  }
}

TEST(EstimatorParams, GainsFollowDesignRule) {
  EstimatorParams p;
  p.natural_frequency_radps << 7, 8, 9, 10, 11, 12;
  p.damping_ratio << 1, 0.5, 2, 0.7, 1.2, 3;
  const Vec6 k1 = p.k1_per_s(), k2 = p.k2_per_s();
  for (int i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(k1[i], 2 * p.damping_ratio[i] * p.natural_frequency_radps[i]);
    EXPECT_NEAR(k1[i] * k2[i], p.natural_frequency_radps[i] * p.natural_frequency_radps[i], 1e-12);
  }
  EXPECT_DOUBLE_EQ(EstimatorParams{}.k1_per_s()[0], 14.0);  // paper: ω_n = 7, ζ = 1
  EXPECT_DOUBLE_EQ(EstimatorParams{}.k2_per_s()[5], 3.5);
}

std::string rejection(const std::function<void()>& f) {
  try {
    f();
  } catch (const check::ParameterError& e) {
    return e.what();
  }
  return "";
}

TEST(EstimatorParams, ValidateRejectsNonPositiveAndNonFinite) {
  EstimatorParams p;
  EXPECT_EQ(rejection([&] { p.validate(); }), "");
  p.natural_frequency_radps[3] = 0.0;
  EXPECT_NE(rejection([&] { p.validate(); }).find("estimator.natural_frequency_radps[3] = 0"),
            std::string::npos);
  p = EstimatorParams{};
  p.natural_frequency_radps[0] = -7.0;
  EXPECT_NE(rejection([&] {
              p.validate("scenario.estimator");
            }).find("scenario.estimator.natural_frequency_radps[0] = -7"),
            std::string::npos);
  p = EstimatorParams{};
  p.damping_ratio[5] = 0.0;
  EXPECT_NE(rejection([&] { p.validate(); }).find("estimator.damping_ratio[5] = 0"),
            std::string::npos);
  p = EstimatorParams{};
  p.damping_ratio[1] = -1.0;
  EXPECT_NE(rejection([&] { p.validate(); }).find("estimator.damping_ratio[1] = -1"),
            std::string::npos);
  p = EstimatorParams{};
  p.damping_ratio[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(rejection([&] { p.validate(); }).find("estimator.damping_ratio[2] = nan"),
            std::string::npos);
}

TEST(WrenchEstimator, ConstructorRejectsBadPeriodBandwidthAndVehicle) {
  const VehicleParams v;
  const EstimatorParams p;
  EXPECT_NE(rejection([&] { WrenchEstimator(v, p, 0.0); }).find("estimator.period_s = 0"),
            std::string::npos);
  EXPECT_NE(rejection([&] { WrenchEstimator(v, p, -0.01); }).find("estimator.period_s = -0.01"),
            std::string::npos);
  EstimatorParams fast;
  fast.natural_frequency_radps[4] = 400.0;  // above π/T = 314 rad/s
  EXPECT_NE(rejection([&] {
              WrenchEstimator(v, fast, kPeriod);
            }).find("estimator.natural_frequency_radps[4] = 400"),
            std::string::npos);
  EstimatorParams zero_zeta;
  zero_zeta.damping_ratio[0] = 0.0;
  EXPECT_NE(rejection([&] { WrenchEstimator(v, zero_zeta, kPeriod); }), "");
  VehicleParams heavy;
  heavy.mass_kg = -1.0;
  EXPECT_NE(rejection([&] { WrenchEstimator(heavy, p, kPeriod); }).find("vehicle.mass_kg"),
            std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// G(s) responses, one component at a time, while the vehicle manoeuvres (so β of (9) varies).
class EstimatorResponse : public testing::TestWithParam<std::tuple<int, Signal::Kind, bool>> {};

std::string component_name(int i) {
  static const char* const names[] = {"Fx", "Fy", "Fz", "TauPhi", "TauTheta", "TauPsi"};
  return names[i];
}

std::string kind_name(Signal::Kind k) {
  return k == Signal::Kind::step ? "Step" : k == Signal::Kind::ramp ? "Ramp" : "Sine";
}

TEST_P(EstimatorResponse, MatchesAnalyticResponseOfG) {
  const auto [component, kind, general_bandwidth] = GetParam();
  const VehicleParams vehicle;
  EstimatorParams params;  // the paper's ω_n = 7, ζ = 1, or a mix of ζ < 1 and ζ > 1
  if (general_bandwidth) {
    params.natural_frequency_radps << 5.0, 9.0, 6.0, 8.0, 4.0, 10.0;
    params.damping_ratio << 0.5, 2.0, 0.7, 1.5, 0.35, 3.0;
  }
  const bool force = component < 3;
  Signal signal;
  signal.kind = kind;
  signal.start_s = 0.5;
  signal.frequency_radps = 3.0;
  // Force [N] / moment [N m] sizes of a pendulum or a grasped object; ramps per second.
  signal.amplitude = (force ? 1.0 : 0.02) * (kind == Signal::Kind::ramp ? 0.5 : 1.0);
  const WrenchFn wrench = [&](double t0, double dt) {
    Vec6 w = Vec6::Zero();
    w[component] = signal.value(t0, dt);
    return w;
  };
  const Trajectory trajectory = simulate(vehicle, moderate_maneuver(), wrench, 5.0);
  WrenchEstimator estimator(vehicle, params, kPeriod);
  const std::vector<Vec6> r = estimate(estimator, trajectory);

  const SecondOrderResponse G(params.natural_frequency_radps[component],
                              params.damping_ratio[component]);
  // Tolerance: the staircase term of the header, ×2 for higher orders, plus the quadrature
  // error of the known input in every component: the trapezoid on Cᵀη̇ (≈ T²/12·|c̈|) for the
  // moments, and for the forces the O(T⁴) of the corrected trapezoid (≈ T⁴/720·u·|ω|⁴ ≈ 1e-9 N
  // here), plus RK4 and the reference integral (1e-9).
  const Vec3 quadrature_moment =
      coriolis_quadrature_bound(vehicle, trajectory, params) + Vec3::Constant(1e-9);
  const double quadrature_force = 1e-7;
  double worst_error = 0.0, worst_cross = 0.0, largest = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const double expected = signal.response(G, trajectory.t[k]);
    worst_error = std::max(worst_error, std::abs(r[k][component] - expected));
    largest = std::max(largest, std::abs(expected));
    for (int j = 0; j < 6; ++j) {
      if (j == component) continue;
      const double bound = j < 3 ? quadrature_force : quadrature_moment[j - 3];
      worst_cross = std::max(worst_cross, std::abs(r[k][j]) / bound);
    }
  }
  const double tolerance = 2.0 * signal.staircase_error_bound(G) +
                           (force ? quadrature_force : quadrature_moment[component - 3]);
  EXPECT_LT(worst_error, tolerance) << "largest response " << largest;
  EXPECT_LT(worst_cross, 1.0);  // other components stay within their quadrature bound
  EXPECT_GT(largest, 0.3 * std::abs(signal.amplitude));  // the comparison is not vacuous
  RecordProperty("worst_error", std::to_string(worst_error));
  RecordProperty("tolerance", std::to_string(tolerance));
}

INSTANTIATE_TEST_SUITE_P(AllComponents, EstimatorResponse,
                         testing::Combine(testing::Range(0, 6),
                                          testing::Values(Signal::Kind::step, Signal::Kind::ramp,
                                                          Signal::Kind::sine),
                                          testing::Bool()),
                         [](const testing::TestParamInfo<EstimatorResponse::ParamType>& info) {
                           return component_name(std::get<0>(info.param)) +
                                  kind_name(std::get<1>(info.param)) +
                                  (std::get<2>(info.param) ? "MixedZeta" : "Paper");
                         });

// Corollary 1: a constant wrench is recovered exactly. The vehicle hovers under its attitude
// loop; the estimator starts at rest at t = 0 as the wrench appears. After 5 s the transient
// (1 + ω_n t)e^{−ω_n t} is 2e-14 and the quadrature is exact for a settled vehicle.
TEST(WrenchEstimator, RecoversConstantWrenchExactly) {
  const VehicleParams vehicle;
  Vec6 w;
  w << 0.8, -0.5, 1.2, 0.012, -0.015, 0.008;
  const Trajectory trajectory = simulate(
      vehicle, hover(), [&](double, double) { return w; }, 5.0);
  WrenchEstimator estimator(vehicle, EstimatorParams{}, kPeriod);
  const std::vector<Vec6> r = estimate(estimator, trajectory);
  for (int i = 0; i < 6; ++i) {
    EXPECT_LT(std::abs(r.back()[i] - w[i]), 1e-6 * std::abs(w[i])) << "component " << i;
  }
  EXPECT_LT((estimator.force_I_N() - w.head<3>()).norm(), 1e-6 * w.head<3>().norm());
  EXPECT_LT((estimator.moment_N_m() - w.tail<3>()).norm(), 1e-6 * w.tail<3>().norm());
}

// No wrench, fast rotations (|η̇| ≈ 2–4.5 rad/s): the estimate stays near zero. Bound: the
// quadrature error, T²/12·max|c̈| for moments; the corrected trapezoid for the thrust term,
// O(T⁴ u |ω|⁴/720) ≈ 1e-7 N at these rates. The estimator built with the printed C sees the
// gyroscopic moment Qᵀ(ω × I_bω) of nominal_model_test as a spurious τ̂_u, ~10³ times larger.
TEST(WrenchEstimator, StaysNearZeroDuringFastRotationWithoutWrench) {
  const VehicleParams vehicle;
  const Trajectory trajectory = simulate(
      vehicle, fast_rotation(), [](double, double) { return Vec6::Zero(); }, 6.0);
  double slowest = INFINITY, fastest = 0.0;
  for (const EstimatorInput& in : trajectory.samples) {
    slowest = std::min(slowest, in.eta_dot_radps.norm());
    fastest = std::max(fastest, in.eta_dot_radps.norm());
  }
  ASSERT_GT(fastest, 3.5);
  ASSERT_LT(slowest, 3.0);

  WrenchEstimator estimator(vehicle, EstimatorParams{}, kPeriod);
  WrenchEstimator printed(vehicle, EstimatorParams{}, kPeriod, &euler_coriolis_matrix_as_printed);
  const std::vector<Vec6> r = estimate(estimator, trajectory);
  const std::vector<Vec6> r_printed = estimate(printed, trajectory);
  double force = 0.0, moment = 0.0, moment_printed = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    force = std::max(force, r[k].head<3>().norm());
    moment = std::max(moment, r[k].tail<3>().norm());
    moment_printed = std::max(moment_printed, r_printed[k].tail<3>().norm());
  }
  const double moment_bound =
      coriolis_quadrature_bound(vehicle, trajectory, EstimatorParams{}).norm() + 1e-9;
  RecordProperty("max_force_N", std::to_string(force));
  RecordProperty("max_moment_Nm", std::to_string(moment));
  RecordProperty("max_moment_printed_Nm", std::to_string(moment_printed));
  RecordProperty("moment_bound_Nm", std::to_string(moment_bound));
  EXPECT_LT(force, 1e-6);
  EXPECT_LT(moment, moment_bound);
  EXPECT_GT(moment_printed, 1e-3);
  EXPECT_GT(moment_printed, 100.0 * moment);
}

// Non-finite input: the state is kept, the flag is raised, the estimate is held; the next valid
// sample bridges the gap with the exact momentum change, close to the uninterrupted estimate.
// After the last gap both estimators see the same samples, so their difference is a homogeneous
// solution of (13), decaying as (1 + ω_n t)e^{−ω_n t}: 2.5 s later (ω_n = 7 rad/s) that is
// ≈ 5e-7 of the deviation the bridging left (≲ 0.02, checked below): ≲ 1e-8 at the end.
TEST(WrenchEstimator, HoldsEstimateOnNonFiniteInputAndBridgesTheGap) {
  const VehicleParams vehicle;
  Signal signal{Signal::Kind::sine, 1.0, 3.0, 0.2};
  const WrenchFn wrench = [&](double t0, double dt) {
    Vec6 w = Vec6::Zero();
    w[0] = signal.value(t0, dt);
    w[4] = 0.02 * signal.value(t0, dt);
    return w;
  };
  const Trajectory trajectory = simulate(vehicle, moderate_maneuver(), wrench, 4.0);
  WrenchEstimator reference(vehicle, EstimatorParams{}, kPeriod);
  const std::vector<Vec6> r = estimate(reference, trajectory);

  WrenchEstimator estimator(vehicle, EstimatorParams{}, kPeriod);
  estimator.reset(trajectory.samples[0]);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double largest_deviation = 0.0;
  for (std::size_t k = 1; k < trajectory.samples.size(); ++k) {
    EstimatorInput in = trajectory.samples[k];
    const bool corrupt = (k >= 100 && k < 103) || k == 150;
    if (k == 150) in.thrust_cmd_N = std::numeric_limits<double>::infinity();
    if (k >= 100 && k < 103) in.eta_dot_radps[1] = nan;
    const Vec6 before = estimator.estimate();
    const Vec6 out = estimator.update(in);
    EXPECT_EQ(estimator.last_input_valid(), !corrupt) << k;
    ASSERT_TRUE(out.allFinite()) << k;
    if (corrupt) {
      EXPECT_EQ(out, before) << k;
    } else {
      // Bridging assumes the gap's mean wrench held and its last command throughout: a small
      // deviation, decaying with the estimator's own dynamics.
      EXPECT_LT(std::abs(out[0] - r[k][0]), 0.02) << k;
      EXPECT_LT(std::abs(out[4] - r[k][4]), 0.02 * 0.02) << k;
      largest_deviation = std::max(largest_deviation, (out - r[k]).norm());
    }
  }
  RecordProperty("largest_deviation", std::to_string(largest_deviation));
  EXPECT_GT(largest_deviation, 0.0);  // the gaps did perturb the estimate
  EXPECT_LT((estimator.estimate() - r.back()).norm(), 1e-6);
}

TEST(WrenchEstimator, FirstValidUpdateResetsWhenNotInitialized) {
  const VehicleParams vehicle;
  WrenchEstimator estimator(vehicle, EstimatorParams{}, kPeriod);
  EXPECT_FALSE(estimator.initialized());
  EstimatorInput bad;
  bad.eta_rad[0] = std::numeric_limits<double>::quiet_NaN();
  estimator.reset(bad);
  EXPECT_FALSE(estimator.initialized());
  EXPECT_FALSE(estimator.last_input_valid());
  EstimatorInput moving;  // moving, not at rest: no transient regardless
  moving.p_dot_I_mps = Vec3(1.0, -2.0, 0.5);
  moving.eta_dot_radps = Vec3(0.3, 0.1, -0.2);
  moving.thrust_cmd_N = vehicle.mass_kg * vehicle.gravity_mps2;
  EXPECT_EQ(estimator.update(moving), Vec6::Zero());
  EXPECT_TRUE(estimator.initialized());
  EXPECT_TRUE(estimator.last_input_valid());
}

}  // namespace
}  // namespace aerowrench::control
