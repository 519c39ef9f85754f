#include "control/gain_stability.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "check/parameter_check.hpp"

namespace aerowrench::control {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Eigenvalues this small are the deadbeat modes of the delay line (rounding keeps them off 0).
constexpr double kDeadbeatMagnitude = 1e-12;

// A continuous plant ẋ = A x + B c with one input c (the command after the delay line); its
// first `measured` states are sampled by the controller (the rotor-lag state is not), the first
// `delayed` of them `measurement_latency_s` late.
struct ContinuousPlant {
  MatrixXd A;
  VectorXd B;
  int measured = 0;
  int delayed = 0;
};

// The plant [angle-like states; acceleration row gets the input through `input_gain`] with the
// rotor lag appended as one more state (applied input), unless τ_m = 0.
ContinuousPlant with_rotor_lag(const MatrixXd& A0, const VectorXd& B0, double tau_m_s,
                               int delayed) {
  const int n = static_cast<int>(A0.rows());
  ContinuousPlant plant;
  plant.measured = n;
  plant.delayed = delayed;
  if (tau_m_s <= 0.0) {
    plant.A = A0;
    plant.B = B0;
    return plant;
  }
  plant.A = MatrixXd::Zero(n + 1, n + 1);
  plant.A.topLeftCorner(n, n) = A0;
  plant.A.topRightCorner(n, 1) = B0;  // the applied input drives the plant
  plant.A(n, n) = -1.0 / tau_m_s;     // ẋ_lag = (c − x_lag)/τ_m
  plant.B = VectorXd::Zero(n + 1);
  plant.B(n) = 1.0 / tau_m_s;
  return plant;
}

// Exact discretization for an input held over T: [Φ Γ; 0 1] = exp([A B; 0 0] T).
void zero_order_hold(const MatrixXd& A, const MatrixXd& B, double period_s, MatrixXd& Phi,
                     MatrixXd& Gamma) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(B.cols());
  MatrixXd augmented = MatrixXd::Zero(n + m, n + m);
  augmented.topLeftCorner(n, n) = A;
  augmented.topRightCorner(n, m) = B;
  const MatrixXd discrete = (augmented * period_s).exp();
  Phi = discrete.topLeftCorner(n, n);
  Gamma = discrete.topRightCorner(n, m);
}

// A latency D = (n + f) T split into whole periods n >= 0 and the fraction f in [0, 1).
struct LatencySplit {
  int periods = 0;
  double fraction = 0.0;
};
LatencySplit split_latency(double latency_s, double period_s) {
  const double periods = latency_s / period_s;
  // A latency within rounding of a whole number of periods is that number.
  const double whole = std::round(periods);
  if (std::abs(periods - whole) < 1e-9) return {static_cast<int>(whole), 0.0};
  const double floor = std::floor(periods);
  return {static_cast<int>(floor), periods - floor};
}

// A discrete controller given as one step of its (linear) code: reads the sample y, updates
// its state x in place and returns the command.
using ControllerStep = std::function<double(const VectorXd& y, VectorXd& x)>;

// Closed loop of plant, controller and delay line; the controller's matrices are read off its
// step by superposition (exact: the step is linear).
//
// A measurement latency D = (n + f) T (split_latency) needs the past: the sample at t_j of a
// delayed state is x(t_j − D) = x(t_{j−n}) when f = 0, else (the input held over the period
// [t_{j−n−1}, t_{j−n}) is the command computed at t_{j−n−1−k})
//   x(t_{j−n} − f T) = Φ((1 − f) T) x(t_{j−n−1}) + Γ((1 − f) T) c_{j−n−1−k},
// so the state keeps the plant's last N = n + 1 states and the delay line N more commands.
MatrixXd assemble_closed_loop(const ContinuousPlant& plant, int controller_states,
                              const ControllerStep& step, const LoopTiming& timing) {
  const int np = static_cast<int>(plant.A.rows()), ny = plant.measured, nc = controller_states;
  const int d = timing.delay_periods;
  const double T = timing.control_period_s;

  MatrixXd Ak(nc, nc), Bk(nc, ny), Ck(1, nc), Dk(1, ny);
  for (int i = 0; i < nc; ++i) {
    VectorXd x = VectorXd::Unit(nc, i);
    Ck(0, i) = step(VectorXd::Zero(ny), x);
    Ak.col(i) = x;
  }
  for (int i = 0; i < ny; ++i) {
    VectorXd x = VectorXd::Zero(nc);
    Dk(0, i) = step(VectorXd::Unit(ny, i), x);
    Bk.col(i) = x;
  }

  MatrixXd Phi, Gamma;
  zero_order_hold(plant.A, plant.B, T, Phi, Gamma);
  const LatencySplit latency = split_latency(timing.measurement_latency_s, T);
  const bool late = plant.delayed > 0 && (latency.periods > 0 || latency.fraction > 0.0);
  const int history = late ? latency.periods + 1 : 0;  // N past plant states

  // z_j = [x_plant; x_controller; c_{j−1} … c_{j−L}; x_{j−1} … x_{j−N}], L = k + N.
  const int commands = d + history;
  const int command_at = np + nc, history_at = command_at + commands;
  const int n = history_at + history * np;
  const auto command_slot = [&](int age) { return command_at + age - 1; };       // c_{j−age}
  const auto plant_slot = [&](int age) { return history_at + (age - 1) * np; };  // x_{j−age}

  // y_j = M z_j: the current sample, or its delayed part as above.
  MatrixXd M = MatrixXd::Zero(ny, n);
  M.leftCols(ny).setIdentity();
  if (late) {
    const int delayed = plant.delayed, age = latency.periods;
    M.topLeftCorner(delayed, ny).setZero();
    if (latency.fraction == 0.0) {
      M.block(0, plant_slot(age), delayed, delayed).setIdentity();
    } else {
      MatrixXd Phi_part, Gamma_part;
      zero_order_hold(plant.A, plant.B, (1.0 - latency.fraction) * T, Phi_part, Gamma_part);
      M.block(0, plant_slot(age + 1), delayed, np) = Phi_part.topRows(delayed);
      M.block(0, command_slot(age + 1 + d), delayed, 1) = Gamma_part.topRows(delayed);
    }
  }

  MatrixXd A = MatrixXd::Zero(n, n);
  const MatrixXd command_row = [&] {  // c_j = Ck x_c + Dk y_j
    MatrixXd row = Dk * M;
    row.middleCols(np, nc) += Ck;
    return row;
  }();
  A.topLeftCorner(np, np) = Phi;
  if (d == 0) {
    A.topRows(np) += Gamma * command_row;
  } else {
    A.block(0, command_slot(d), np, 1) = Gamma;  // c_{j−k} is applied over [t_j, t_{j+1})
  }
  A.block(np, 0, nc, n) = Bk * M;
  A.block(np, np, nc, nc) += Ak;
  if (commands > 0) {
    A.row(command_slot(1)) = command_row;
    for (int age = 2; age <= commands; ++age) A(command_slot(age), command_slot(age - 1)) = 1.0;
  }
  for (int age = 1; age <= history; ++age) {
    const int from = age == 1 ? 0 : plant_slot(age - 1);
    A.block(plant_slot(age), from, np, np).setIdentity();
  }
  return A;
}

// One component of the estimator (12) as wrench_estimator.hpp discretizes it: the mean unknown
// input over the last period w̄ = (Δq − J)/T drives z = [e; r] exactly, z ← Φ z + Γ w̄.
struct EstimatorComponent {
  Eigen::Matrix2d Phi;
  Eigen::Vector2d Gamma;
};
EstimatorComponent estimator_component(const EstimatorParams& params, int index, double period_s) {
  const double k1 = params.k1_per_s()(index), k1k2 = k1 * params.k2_per_s()(index);
  MatrixXd A(2, 2), B(2, 1);
  A << 0.0, -1.0, k1k2, -k1;  // ė = w − r, ṙ = k1(k2 e − r), (12)–(13)
  B << 1.0, 0.0;
  MatrixXd Phi, Gamma;
  zero_order_hold(A, B, period_s, Phi, Gamma);
  return {Phi, Gamma};
}

// Index of the force and moment components of r = [f̂_u (x, y, z); τ̂_u (φ, θ, ψ)].
constexpr int kForceX = 0, kForceY = 1, kForceZ = 2, kMomentRoll = 3, kMomentPitch = 4,
              kMomentYaw = 5;

// Per-axis constants of one loop.
struct AxisModel {
  double inertia_kgm2 = 0.0;        // diagonal entry of I_b
  double stiffness = 0.0;           // K_o [N m/rad]
  double damping = 0.0;             // D_o [N m s/rad]
  double position_stiffness = 0.0;  // K_p [N/m]
  double position_damping = 0.0;    // D_p [N s/m]
  double tilt_sign = 0.0;           // p̈ = tilt_sign g angle: +1 y–roll, −1 x–pitch
  int force_index = 0;              // components of r for this axis
  int moment_index = 0;
};

// (14)–(15) linearized about hover, with M = I_b, Q = I and C η̇_r of second order.
double attitude_torque(double angle, double rate, double eta_d, double eta_dot_d, double eta_ddot_d,
                       double tau_hat, const AxisModel& axis, double nu) {
  const double e = angle - eta_d, e_dot = rate - eta_dot_d;
  const double eta_ddot_r = eta_ddot_d - nu * e_dot;  // (14) differentiated
  const double v = e_dot + nu * e;
  return axis.inertia_kgm2 * eta_ddot_r - tau_hat - axis.damping * v - axis.stiffness * e;  // (15)
}

// The estimator's part of a loop's controller state, at `offset`: per estimated component
// z = [e; r] (2 states each), then the previous sample of each measured quantity the
// quadrature needs, then the last d + 1 commands h_0 = c_{j−1}, …, h_d = c_{j−1−d}.
struct EstimatorLayout {
  int offset = 0;
  int components = 0;   // estimated components in this loop
  int previous = 0;     // previous-sample values kept
  int delay = 0;        // d
  bool active = false;  // the estimator is part of the loop
  int size() const { return active ? 2 * components + previous + delay + 1 : 0; }
  int z(int component) const { return offset + 2 * component; }
  int prev(int i) const { return offset + 2 * components + i; }
  int history(int i) const { return offset + 2 * components + previous + i; }
  // The command that acted over (t_{j−1}, t_j].
  int acting() const { return history(delay); }
};

class LoopBuilder {
 public:
  explicit LoopBuilder(const GainCheckInput& input) : in_(input) {
    const double T = input.timing.control_period_s;
    if (input.include_estimator) {
      for (int i = 0; i < 6; ++i) {
        estimator_[i] = estimator_component(input.estimator, i, T);
      }
    }
    const auto& filter = input.controller.reference_filter;
    const double wn = filter.natural_frequency_radps, zeta = filter.damping_ratio;
    MatrixXd A(2, 2), B(2, 1);
    A << 0.0, 1.0, -wn * wn, -2.0 * zeta * wn;
    B << 0.0, wn * wn;
    zero_order_hold(A, B, T, filter_A_, filter_B_);
  }

  MatrixXd build(GainLoop loop) const {
    switch (loop) {
      case GainLoop::attitude_roll:
        return rotation_loop(axis(0), false);
      case GainLoop::attitude_pitch:
        return rotation_loop(axis(1), false);
      case GainLoop::attitude_yaw:
        return rotation_loop(axis(2), false);
      case GainLoop::y_roll:
        return tilt_channel(axis(0));
      case GainLoop::x_pitch:
        return tilt_channel(axis(1));
      case GainLoop::z_thrust:
        return thrust_channel();
      case GainLoop::yaw:
        return rotation_loop(axis(2), !in_.controller.reference_filter.yaw_from_planner);
    }
    return {};
  }

 private:
  AxisModel axis(int i) const {
    const auto& gains = in_.controller.attitude;
    const auto& position = in_.controller.position;
    AxisModel a;
    a.inertia_kgm2 = in_.vehicle.inertia_body_kgm2(i, i);
    a.stiffness = gains.stiffness_Nm_per_rad(i);
    a.damping = gains.damping_Nms_per_rad(i);
    a.moment_index = kMomentRoll + i;
    if (i < 2) {
      // roll moves y (ÿ = g φ), pitch moves x (ẍ = −g θ): (4a) with R(η) i3 ≈ [θ, −φ, 1]ᵀ.
      const int p = i == 0 ? 1 : 0;
      a.position_stiffness = position.stiffness_N_per_m(p);
      a.position_damping = position.damping_Ns_per_m(p);
      a.tilt_sign = i == 0 ? 1.0 : -1.0;
      a.force_index = i == 0 ? kForceY : kForceX;
    }
    return a;
  }

  double nu() const { return in_.controller.attitude.coupling_per_s; }
  double period() const { return in_.timing.control_period_s; }
  bool estimating() const { return in_.include_estimator; }
  // Remark 4: without compensation the estimate is computed but not used.
  double compensation() const {
    return estimating() && in_.controller.compensate_estimated_wrench ? 1.0 : 0.0;
  }
  EstimatorLayout layout(int offset, int components, int previous) const {
    return {offset, components, previous, in_.timing.delay_periods, estimating()};
  }

  // One estimated component: z ← Φ z + Γ (Δq − J)/T; returns r_j.
  double estimate(int component_index, int slot, const EstimatorLayout& l, double delta_q,
                  double impulse, VectorXd& x) const {
    const EstimatorComponent& c = estimator_[component_index];
    const double w_mean = (delta_q - impulse) / period();
    const Eigen::Vector2d z = c.Phi * x.segment<2>(l.z(slot)) + c.Gamma * w_mean;
    x.segment<2>(l.z(slot)) = z;
    return z(1);
  }
  static void push_command(const EstimatorLayout& l, double command, VectorXd& x) {
    for (int i = l.delay; i > 0; --i) {
      x(l.history(i)) = x(l.history(i - 1));
    }
    x(l.history(0)) = command;
  }

  // The ZOH reference filter (attitude_reference_filter.hpp) with state x(o), x(o + 1): returns
  // (η_d, η̇_d, η̈_d) at t_j and advances the state with the held input.
  Eigen::Vector3d filter_step(double raw, int o, VectorXd& x) const {
    const auto& filter = in_.controller.reference_filter;
    const double wn = filter.natural_frequency_radps;
    const double eta_d = x(o), eta_dot_d = x(o + 1);
    const double eta_ddot_d = wn * wn * (raw - eta_d) - 2.0 * filter.damping_ratio * wn * eta_dot_d;
    x(o) = filter_A_(0, 0) * eta_d + filter_A_(0, 1) * eta_dot_d + filter_B_(0) * raw;
    x(o + 1) = filter_A_(1, 0) * eta_d + filter_A_(1, 1) * eta_dot_d + filter_B_(1) * raw;
    return {eta_d, eta_dot_d, eta_ddot_d};
  }

  // Rotation about one axis, [angle, rate], I θ̈ = τ, with η_d ≡ 0 (inner loop alone) or, with
  // `filtered`, the reference filter driven by a constant ψ_d. Controller state: [filter (2)],
  // [moment estimator (2), previous rate, command history].
  MatrixXd rotation_loop(const AxisModel& a, bool filtered) const {
    MatrixXd A0 = MatrixXd::Zero(2, 2);
    A0(0, 1) = 1.0;
    VectorXd B0 = VectorXd::Zero(2);
    B0(1) = 1.0 / a.inertia_kgm2;
    const ContinuousPlant plant = with_rotor_lag(A0, B0, in_.timing.motor_time_constant_s, 0);
    const int filter_states = filtered ? 2 : 0;
    const EstimatorLayout l = layout(filter_states, 1, 1);
    const ControllerStep step = [=, this](const VectorXd& y, VectorXd& x) {
      const double angle = y(0), rate = y(1);
      double tau_hat = 0.0;
      if (estimating()) {
        const double delta_q = a.inertia_kgm2 * (rate - x(l.prev(0)));  // q = I_b η̇, (7)
        tau_hat = estimate(a.moment_index, 0, l, delta_q, period() * x(l.acting()), x);
        x(l.prev(0)) = rate;
      }
      const Eigen::Vector3d ref = filtered ? filter_step(0.0, 0, x) : Eigen::Vector3d::Zero();
      const double tau =
          attitude_torque(angle, rate, ref(0), ref(1), ref(2), compensation() * tau_hat, a, nu());
      if (estimating()) {
        push_command(l, tau, x);
      }
      return tau;
    };
    return assemble_closed_loop(plant, filter_states + l.size(), step, in_.timing);
  }

  // Position through tilt: [p, ṗ, angle, rate], p̈ = ±g angle, I θ̈ = τ. Controller state:
  // [filter (2); force and moment estimators (2 + 2), previous ṗ, angle, rate, history].
  MatrixXd tilt_channel(const AxisModel& a) const {
    const double m = in_.vehicle.mass_kg, g = in_.vehicle.gravity_mps2, T = period();
    MatrixXd A0 = MatrixXd::Zero(4, 4);
    A0(0, 1) = 1.0;
    A0(1, 2) = a.tilt_sign * g;
    A0(2, 3) = 1.0;
    VectorXd B0 = VectorXd::Zero(4);
    B0(3) = 1.0 / a.inertia_kgm2;
    // p and ṗ come from the motion capture, the angle and its rate from the IMU.
    const ContinuousPlant plant = with_rotor_lag(A0, B0, in_.timing.motor_time_constant_s, 2);
    const EstimatorLayout l = layout(2, 2, 3);
    const ControllerStep step = [=, this](const VectorXd& y, VectorXd& x) {
      const double p = y(0), p_dot = y(1), angle = y(2), rate = y(3);
      double f_hat = 0.0, tau_hat = 0.0;
      if (estimating()) {
        const double p_dot_prev = x(l.prev(0)), angle_prev = x(l.prev(1));
        const double rate_prev = x(l.prev(2));
        // J = ∫(−u R i3 + m g) dt along this axis, with R i3 ≈ ±angle and its rate ± angle rate
        // (the corrected trapezoid of wrench_estimator.hpp), u ≈ m g.
        const double impulse = m * g * a.tilt_sign *
                               (0.5 * T * (angle_prev + angle) + T * T / 12.0 * (rate_prev - rate));
        f_hat = estimate(a.force_index, 0, l, m * (p_dot - p_dot_prev), impulse, x);
        tau_hat = estimate(a.moment_index, 1, l, a.inertia_kgm2 * (rate - rate_prev),
                           T * x(l.acting()), x);
        x(l.prev(0)) = p_dot;
        x(l.prev(1)) = angle;
        x(l.prev(2)) = rate;
      }
      const double mu = -(a.position_damping * p_dot + a.position_stiffness * p) / m;  // (19)
      const double mu_bar = mu - compensation() * f_hat / m;
      const double raw = a.tilt_sign * mu_bar / g;  // (16) about hover
      const Eigen::Vector3d ref = filter_step(raw, 0, x);
      const double tau =
          attitude_torque(angle, rate, ref(0), ref(1), ref(2), compensation() * tau_hat, a, nu());
      if (estimating()) {
        push_command(l, tau, x);
      }
      return tau;
    };
    return assemble_closed_loop(plant, 2 + l.size(), step, in_.timing);
  }

  // Altitude: [z, ż], z̈ = −δu/m. Controller state: [force estimator (2), previous ż, history].
  MatrixXd thrust_channel() const {
    const double m = in_.vehicle.mass_kg;
    MatrixXd A0 = MatrixXd::Zero(2, 2);
    A0(0, 1) = 1.0;
    VectorXd B0 = VectorXd::Zero(2);
    B0(1) = -1.0 / m;
    const ContinuousPlant plant = with_rotor_lag(A0, B0, in_.timing.motor_time_constant_s, 2);
    const double kp = in_.controller.position.stiffness_N_per_m(2);
    const double dp = in_.controller.position.damping_Ns_per_m(2);
    const EstimatorLayout l = layout(0, 1, 1);
    const ControllerStep step = [=, this](const VectorXd& y, VectorXd& x) {
      double f_hat = 0.0;
      if (estimating()) {
        const double impulse = -period() * x(l.acting());  // ∫(−u + m g) dt ≈ −T δu, (9)
        f_hat = estimate(kForceZ, 0, l, m * (y(1) - x(l.prev(0))), impulse, x);
        x(l.prev(0)) = y(1);
      }
      const double mu = -(dp * y(1) + kp * y(0)) / m;  // (19)
      const double mu_bar = mu - compensation() * f_hat / m;
      const double delta_u = -m * mu_bar;  // (21a) about hover: u = m|g − µ̄| ≈ m(g − µ̄_3)
      if (estimating()) {
        push_command(l, delta_u, x);
      }
      return delta_u;
    };
    return assemble_closed_loop(plant, l.size(), step, in_.timing);
  }

  const GainCheckInput& in_;
  std::array<EstimatorComponent, 6> estimator_{};
  MatrixXd filter_A_, filter_B_;
};

LoopStability evaluate(GainLoop loop, const MatrixXd& A, double period_s) {
  LoopStability result;
  result.loop = loop;
  const Eigen::VectorXcd eigenvalues = Eigen::EigenSolver<MatrixXd>(A, false).eigenvalues();
  result.modes.reserve(static_cast<std::size_t>(eigenvalues.size()));
  double worst = -1.0, least_damping = std::numeric_limits<double>::infinity();
  for (const auto& z : eigenvalues) {
    const DiscreteMode mode = discrete_mode(z, period_s);
    result.modes.push_back(mode);
    if (mode.magnitude > worst) {
      worst = mode.magnitude;
      result.worst = mode;
    }
    if (mode.magnitude > kDeadbeatMagnitude && mode.damping_ratio < least_damping) {
      least_damping = mode.damping_ratio;
      result.least_damped = mode;
    }
  }
  if (!(least_damping < std::numeric_limits<double>::infinity())) {
    result.least_damped = result.worst;
  }
  result.spectral_radius = std::max(worst, 0.0);
  result.margin = 1.0 - result.spectral_radius;
  result.stable = result.spectral_radius < 1.0;
  return result;
}

}  // namespace

void LoopTiming::validate(std::string_view prefix) const {
  const std::string p(prefix);
  check::require_positive(p + ".control_period_s", control_period_s);
  check::require_in_closed_range(p + ".motor_time_constant_s", motor_time_constant_s, 0.0, 10.0);
  check::require_in_closed_range(p + ".delay_periods", delay_periods, 0.0, 100.0);
  check::require_in_closed_range(p + ".measurement_latency_s", measurement_latency_s, 0.0,
                                 100.0 * control_period_s);
}

void GainCheckInput::validate(std::string_view prefix) const {
  const std::string p(prefix);
  vehicle.validate(p + ".vehicle");
  controller.validate(p + ".controller");
  timing.validate(p + ".timing");
  if (include_estimator) {
    estimator.validate(p + ".estimator");
  }
}

DiscreteMode discrete_mode(std::complex<double> z, double period_s) {
  DiscreteMode mode;
  mode.z = z;
  mode.magnitude = std::abs(z);
  if (mode.magnitude <= kDeadbeatMagnitude) {
    mode.natural_frequency_radps = std::numeric_limits<double>::infinity();
    mode.damping_ratio = 1.0;
    return mode;
  }
  const std::complex<double> s = std::log(z) / period_s;
  mode.natural_frequency_radps = std::abs(s);
  mode.damping_ratio = mode.natural_frequency_radps > 0.0 ? -s.real() / std::abs(s) : 0.0;
  return mode;
}

std::string_view gain_loop_name(GainLoop loop) {
  switch (loop) {
    case GainLoop::attitude_roll:
      return "attitude roll (inner loop alone)";
    case GainLoop::attitude_pitch:
      return "attitude pitch (inner loop alone)";
    case GainLoop::attitude_yaw:
      return "attitude yaw (inner loop alone)";
    case GainLoop::y_roll:
      return "y-roll";
    case GainLoop::x_pitch:
      return "x-pitch";
    case GainLoop::z_thrust:
      return "z-thrust";
    case GainLoop::yaw:
      return "yaw";
  }
  return "unknown";
}

Eigen::MatrixXd closed_loop_matrix(const GainCheckInput& input, GainLoop loop) {
  input.validate();
  return LoopBuilder(input).build(loop);
}

GainCheckReport check_gain_stability(const GainCheckInput& input) {
  input.validate();
  const LoopBuilder builder(input);
  GainCheckReport report;
  for (int i = 0; i < kGainLoopCount; ++i) {
    const auto loop = static_cast<GainLoop>(i);
    report.loops[i] = evaluate(loop, builder.build(loop), input.timing.control_period_s);
  }
  report.stable = true;
  report.spectral_radius = -1.0;
  report.min_damping_ratio = std::numeric_limits<double>::infinity();
  for (GainLoop loop : {GainLoop::y_roll, GainLoop::x_pitch, GainLoop::z_thrust, GainLoop::yaw}) {
    const LoopStability& l = report.loop(loop);
    report.stable = report.stable && l.stable;
    if (l.spectral_radius > report.spectral_radius) {
      report.spectral_radius = l.spectral_radius;
      report.worst_loop = loop;
      report.worst = l.worst;
    }
    if (l.least_damped.damping_ratio < report.min_damping_ratio) {
      report.min_damping_ratio = l.least_damped.damping_ratio;
      report.least_damped_loop = loop;
    }
  }
  report.margin = 1.0 - report.spectral_radius;
  return report;
}

}  // namespace aerowrench::control
