// Tests of runtime/passivity_sample with the ideal rigid-body plant of `aerowrench demo`
// (runtime/ideal_flight.hpp; the Pelican of Section 7.1, exactly the nominal model):
//  - the energy balance of (20) closes as the control period shrinks: what is left is the
//    zero-order hold, first order in T for (20a) and second order for (20b);
//  - with the C printed under (4b) in the controller's (15), the rotational residual is the
//    non-skew part v_ηᵀ(½Ṁ − C_printed)v_η, computed independently from the samples;
//  - with the paper's printed attitude gains at 100 Hz, the residual injects more energy than
//    the controller dissipates while the attitude error is still small, before it diverges.

#include "runtime/passivity_sample.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "control/euler_kinematics.hpp"
#include "control/gain_presets.hpp"
#include "control/nominal_model.hpp"
#include "runtime/ideal_flight.hpp"
#include "runtime/ideal_plant.hpp"

namespace aerowrench::runtime {
namespace {

using control::Mat3;
using control::Vec3;
using control::Vec6;

struct Ledger {
  std::vector<control::PassivityTerms> terms;       // per sample
  std::vector<control::PassivityBalance> balances;  // per interval [t_{k−1}, t_k], k ≥ 1
  std::vector<control::PassivitySample> samples;

  double residual_rms(bool rotational) const {
    double sum = 0.0;
    for (const auto& b : balances) {
      const double r = rotational ? b.residual_rotational_W : b.residual_translational_W;
      sum += r * r;
    }
    return std::sqrt(sum / static_cast<double>(balances.size()));
  }
};

// The accounting of a flight (no compute delay). The unknown wrench of sample k is defined as the
// runtime defines it (docs/design.md "Ground truth for the estimator"): the residual of (4) under
// the command asked of the allocation over [t_{k−1}, t_k], so the external wrench of the ideal
// plant plus what the allocation's saturation took from that command.
Ledger account(const IdealFlightConfig& config, const IdealFlightResult& flight) {
  EXPECT_EQ(config.stack.delay_periods, 0);
  const control::PassivityParams params =
      control::passivity_params(config.stack.controller, config.stack.nominal.mass_kg,
                                config.stack.nominal.inertia_body_kgm2);
  Ledger ledger;
  for (std::size_t k = 0; k < flight.samples.size(); ++k) {
    const IdealFlightSample& s = flight.samples[k];
    Vec3 force_I_N = s.wrench.force_I_N, moment_B_Nm = s.wrench.moment_B_Nm;
    if (k > 0) {
      const IdealFlightSample& last = flight.samples[k - 1];
      const Vec3 thrust_axis_I = control::rotation_from_euler(s.state.eta_rad) * Vec3::UnitZ();
      force_I_N += (last.response.thrust_cmd_N - last.applied(0)) * thrust_axis_I;  // (4a)
      moment_B_Nm += last.applied.tail<3>() - last.response.torque_cmd_B_Nm;        // (4b)
    }
    Vec6 unknown;
    unknown << force_I_N, euler_moment_from_body(s.state.eta_rad, moment_B_Nm);
    ledger.samples.push_back(passivity_sample(s.state, s.reference, s.response.controller,
                                              s.response.wrench_estimate, unknown));
    ledger.terms.push_back(control::passivity_terms(ledger.samples.back(), params));
    if (ledger.terms.size() > 1) {
      ledger.balances.push_back(control::passivity_balance(
          ledger.terms[ledger.terms.size() - 2], ledger.terms.back(), config.stack.period_s));
    }
  }
  return ledger;
}

// Case study A's circle (r = 0.83 m at 0.5 m/s, 1 m up), entered from rest at its first point.
control::FlatReference circle(double t_s) {
  const double r = 0.83, w = 0.5 / 0.83;
  control::FlatReference ref;
  ref.p_d_I_m = Vec3(r * std::cos(w * t_s), r * std::sin(w * t_s), -1.0);
  ref.p_dot_d_I_mps = Vec3(-r * w * std::sin(w * t_s), r * w * std::cos(w * t_s), 0.0);
  ref.p_ddot_d_I_mps2 = Vec3(-r * w * w * std::cos(w * t_s), -r * w * w * std::sin(w * t_s), 0.0);
  return ref;
}

IdealPlantState at_start() {
  IdealPlantState initial;
  initial.p_I_m = Vec3(0.83, 0.0, -1.0);
  return initial;
}

ExternalWrenchFn constant_force() {
  return [](double, const IdealPlantState&) {
    ExternalWrench w;
    w.force_I_N = Vec3(0.5, 0.0, 0.0);  // the demo's default unknown force
    return w;
  };
}

IdealFlightConfig config_with_period(double period_s) {
  IdealFlightConfig config;
  config.stack.period_s = period_s;
  config.plant.max_step_s = std::min(1e-3, period_s);
  config.duration_s = 6.0;
  return config;
}

TEST(PassivitySample, BalanceClosesAsTheControlPeriodShrinks) {
  // Case A's circle under the demo's 0.5 N, at T = 10, 5, 2.5, 1.25 and 0.625 ms.
  std::vector<double> periods, rms_p, rms_o;
  for (double T = 0.01; T > 0.0005; T /= 2.0) {
    const IdealFlightConfig config = config_with_period(T);
    const IdealFlightResult flight = fly_ideal(config, at_start(), circle, constant_force());
    for (const auto& s : flight.samples) ASSERT_FALSE(s.response.allocation.saturated);
    const Ledger ledger = account(config, flight);
    periods.push_back(T);
    rms_p.push_back(ledger.residual_rms(false));
    rms_o.push_back(ledger.residual_rms(true));
  }
  for (std::size_t i = 0; i + 1 < periods.size(); ++i) {
    SCOPED_TRACE("T = " + std::to_string(periods[i]) + " s → " + std::to_string(periods[i + 1]));
    // (20a): the held µ of (19) is a first-order effect of the zero-order hold, with a
    // second-order part that dominates at the larger T: each halving divides the residual by
    // 2 … 4 (at least first order).
    EXPECT_GE(rms_p[i] / rms_p[i + 1], 1.9);
    EXPECT_LE(rms_p[i] / rms_p[i + 1], 4.0);
    // (20b): second order, each halving divides it by 4 (±0.7).
    EXPECT_NEAR(rms_o[i] / rms_o[i + 1], 4.0, 0.7);
  }
  // The first-order part alone from 1.25 to 0.625 ms: 2 ± 0.3.
  EXPECT_NEAR(rms_p[3] / rms_p[4], 2.0, 0.3);
  // The tolerance that tightens with the step, anchored on the coarsest run: first order for
  // (20a), second for (20b).
  for (std::size_t i = 1; i < periods.size(); ++i) {
    const double h = periods[i] / periods[0];
    EXPECT_LE(rms_p[i], rms_p[0] * h) << periods[i];
    EXPECT_LE(rms_o[i], 1.3 * rms_o[0] * h * h) << periods[i];
  }
}

// Hover while the yaw reference turns at 3 rad/s, under a constant unknown body moment the
// controller does not compensate: a steady v_η = ν e_η ≠ 0 while η̇ ≠ 0, so the non-skew part
// of the printed C acts all along.
control::FlatReference spinning_hover(double t_s) {
  control::FlatReference ref;
  ref.p_d_I_m = Vec3(0.0, 0.0, -1.0);
  ref.psi_d_rad = std::remainder(3.0 * t_s, 2.0 * M_PI);
  ref.psi_dot_d_radps = 3.0;
  return ref;
}

ExternalWrenchFn constant_moment() {
  return [](double, const IdealPlantState&) {
    ExternalWrench w;
    w.moment_B_Nm = Vec3(0.2, -0.15, 0.0);
    return w;
  };
}

// A rigid body without axial symmetry (I_xx ≠ I_yy), nominal and true alike, with the
// realizable gains for it: for the Pelican's I_xx = I_yy the leak vanishes for a spin about z.
IdealFlightConfig spinning_config(control::CoriolisMatrixFn coriolis) {
  IdealFlightConfig config = config_with_period(0.001);
  const Mat3 inertia = Vec3(3.4e-3, 6.0e-3, 9.0e-3).asDiagonal();
  config.plant.inertia_body_kgm2 = inertia;
  config.stack.nominal.inertia_body_kgm2 = inertia;
  config.stack.controller.attitude = control::realizable_attitude_gains(inertia);
  config.stack.controller.compensate_estimated_wrench = false;
  config.stack.controller_coriolis = coriolis;
  config.duration_s = 4.0;
  return config;
}

TEST(PassivitySample, PrintedCoriolisInTheControllerLeavesItsNonSkewPartInTheResidual) {
  IdealPlantState initial;
  initial.p_I_m = Vec3(0.0, 0.0, -1.0);
  const IdealFlightConfig correct_config = spinning_config(&control::euler_coriolis_matrix);
  const IdealFlightConfig printed_config =
      spinning_config(&control::euler_coriolis_matrix_as_printed);
  const Ledger correct = account(
      correct_config, fly_ideal(correct_config, initial, spinning_hover, constant_moment()));
  const Ledger printed = account(
      printed_config, fly_ideal(printed_config, initial, spinning_hover, constant_moment()));
  // The leak v_ηᵀ(½Ṁ − C_printed)v_η of each sample, from the samples alone.
  const control::VehicleParams& nominal = printed_config.stack.nominal;
  const double nu = printed_config.stack.controller.attitude.coupling_per_s;
  const auto leak = [&](const control::PassivitySample& s) {
    Vec3 e = s.eta_rad - s.eta_d_rad;
    e(2) = std::remainder(e(2), 2.0 * M_PI);
    const Vec3 v = s.eta_dot_radps - s.eta_dot_d_radps + nu * e;
    const Mat3 M_dot = control::euler_inertia_matrix_derivative(s.eta_rad, s.eta_dot_radps,
                                                                nominal.inertia_body_kgm2);
    const Mat3 C = control::euler_coriolis_matrix_as_printed(s.eta_rad, s.eta_dot_radps,
                                                             nominal.inertia_body_kgm2);
    return v.dot((0.5 * M_dot - C) * v);
  };
  double leak_squares = 0.0, error_squares = 0.0, correct_squares = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < printed.balances.size(); ++k) {
    if (k < 1000) continue;  // the first second: the spin-up
    const double expected = 0.5 * (leak(printed.samples[k]) + leak(printed.samples[k + 1]));
    const double r = printed.balances[k].residual_rotational_W;
    leak_squares += expected * expected;
    error_squares += (r - expected) * (r - expected);
    correct_squares +=
        correct.balances[k].residual_rotational_W * correct.balances[k].residual_rotational_W;
    ++n;
  }
  const double leak_rms = std::sqrt(leak_squares / n), error_rms = std::sqrt(error_squares / n);
  const double correct_rms = std::sqrt(correct_squares / n);
  // Measured: the leak's rms is about 3.6e-4 W, the residual with the correct C 1.5e-5 W, and
  // the residual with the printed C matches the leak to about 4 % of it.
  EXPECT_GT(leak_rms, 10.0 * correct_rms);
  EXPECT_LT(error_rms, 0.1 * leak_rms);
}

// Energy the residual and the dissipation moved over the first n intervals, and the largest
// attitude error over them.
struct Totals {
  double residual_J = 0.0, dissipated_J = 0.0, max_attitude_error_rad = 0.0;
};
Totals totals(const Ledger& ledger, std::size_t n, double period_s) {
  Totals t;
  for (std::size_t k = 0; k < n; ++k) {
    const control::PassivityBalance& b = ledger.balances[k];
    const control::PassivityTerms &a = ledger.terms[k], &c = ledger.terms[k + 1];
    t.residual_J += period_s * (b.residual_translational_W + b.residual_rotational_W);
    t.dissipated_J += 0.5 * period_s *
                      (a.dissipation_translational_W + a.dissipation_rotational_W +
                       c.dissipation_translational_W + c.dissipation_rotational_W);
    const control::PassivitySample& s = ledger.samples[k + 1];
    t.max_attitude_error_rad = std::max(t.max_attitude_error_rad, (s.eta_rad - s.eta_d_rad).norm());
  }
  return t;
}

TEST(PassivitySample, PaperGainsAt100HzInjectEnergyBeforeTheyDiverge) {
  // Hover from a 0.01 rad roll error with the paper's printed attitude gains at T = 10 ms
  // (docs/gains.md: unstable at this rate), against the realizable default set.
  IdealFlightConfig paper = config_with_period(0.01);
  paper.stack.controller.attitude = control::paper_attitude_gains();
  paper.duration_s = 3.0;
  IdealFlightConfig realizable = paper;
  realizable.stack.controller.attitude = control::AttitudeGains{};
  IdealPlantState initial;
  initial.p_I_m = Vec3(0.0, 0.0, -1.0);
  initial.q_I_B = quaternion_from_euler(Vec3(0.01, 0.0, 0.0));
  const auto hover = [](double) {
    control::FlatReference ref;
    ref.p_d_I_m = Vec3(0.0, 0.0, -1.0);
    return ref;
  };
  const Ledger printed = account(paper, fly_ideal(paper, initial, hover));
  const Ledger reference = account(realizable, fly_ideal(realizable, initial, hover));

  // The first 0.1 s, while the attitude error is still below 0.02 rad: the sampled loop with the
  // printed gains injects more energy (residual) than the controller dissipates, the loop as
  // flown is not passive; the realizable set's residual stays below a tenth of its dissipation.
  const Totals early = totals(printed, 10, 0.01), early_reference = totals(reference, 10, 0.01);
  EXPECT_LT(early.max_attitude_error_rad, 0.02);
  EXPECT_GE(early.residual_J / early.dissipated_J, 1.0);
  EXPECT_LT(early_reference.residual_J / early_reference.dissipated_J, 0.1);
  // Then it diverges: over 3 s the attitude error grows more than tenfold past where it was when
  // the residual had shown it (the realizable set stays below 1e-3 rad).
  const Totals all = totals(printed, printed.balances.size(), 0.01);
  EXPECT_GT(all.max_attitude_error_rad, 10.0 * early.max_attitude_error_rad);
  EXPECT_LT(totals(reference, reference.balances.size(), 0.01).max_attitude_error_rad, 1e-3);
}

}  // namespace
}  // namespace aerowrench::runtime
