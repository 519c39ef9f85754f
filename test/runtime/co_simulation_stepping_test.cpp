// CoSimulation step by step (start, begin_period, end_period, finish): the loop run() runs, with
// an optional external command per period.
#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

#include "runtime/co_simulation.hpp"

namespace aerowrench::runtime {
namespace {

const std::filesystem::path kUrdf = std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf";

CoSimulationConfig pendulum_config(int delay_periods) {
  CoSimulationConfig config;
  config.urdf_path = kUrdf / "pelican_pendulum.urdf";
  config.vehicle_path = kUrdf / "pelican_pendulum.yaml";
  config.initial_position_W_m = Eigen::Vector3d(0.0, 0.0, 1.0);
  config.controller.delay_periods = delay_periods;
  return config;
}

ReferenceWorld target(double) {
  ReferenceWorld r;
  r.p_W_m = Eigen::Vector3d(0.3, -0.2, 1.2);
  return r;
}

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

bool same_rows(const std::vector<LogRow>& a, const std::vector<LogRow>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const LogRow &r = a[i], &s = b[i];
    if (!same_bits(r.p_W_m, s.p_W_m) || !same_bits(r.eta_W_rad, s.eta_W_rad) ||
        !same_bits(r.estimate_paper, s.estimate_paper) || !same_bits(r.f_true_W_N, s.f_true_W_N) ||
        !same_bits(r.rotor_cmd_radps, s.rotor_cmd_radps) ||
        !same_bits(r.rotor_applied_radps, s.rotor_applied_radps) || r.t_s != s.t_s) {
      return false;
    }
  }
  return true;
}

// Steps a fresh co-simulation; command(k) is period k's (nullopt: the passivity controller).
template <class Command>
std::vector<LogRow> step_through(const CoSimulationConfig& config, double duration_s,
                                 Command command, std::vector<control::Vec6>* estimates = nullptr) {
  CoSimulation co_simulation(config, {});
  std::vector<LogRow> rows;
  co_simulation.start(duration_s, target, [&](const LogRow& row) { rows.push_back(row); });
  while (const PeriodObservation* obs = co_simulation.begin_period()) {
    if (estimates) estimates->push_back(obs->wrench_estimate);
    co_simulation.end_period(command(obs->period_index), Eigen::VectorXd());
  }
  EXPECT_EQ(co_simulation.finish().status, "ok");
  return rows;
}

TEST(CoSimulationStepping, WithoutCommandsIsRunBitForBit) {
  for (const int delay : {0, 2}) {
    const CoSimulationConfig config = pendulum_config(delay);
    CoSimulation whole(config, {});
    std::vector<LogRow> expected;
    whole.run(2.0, target, [&](const LogRow& row) { expected.push_back(row); });
    std::vector<control::Vec6> estimates;
    const auto stepped = step_through(
        config, 2.0, [](int) { return std::optional<ExternalCommand>(); }, &estimates);
    ASSERT_EQ(stepped.size(), 200u);
    EXPECT_TRUE(same_rows(expected, stepped)) << "delay " << delay;
    // The observation's estimate is the one of the row of the same period.
    for (std::size_t k = 0; k < stepped.size(); ++k) {
      ASSERT_TRUE(same_bits(estimates[k], stepped[k].estimate_paper)) << k;
    }
  }
}

TEST(CoSimulationStepping, AnExternalCommandActsAfterTheComputeDelay) {
  const int delay = 2;
  const CoSimulationConfig config = pendulum_config(delay);
  auto constant = [](double speed_radps) {
    return [speed_radps](int) {
      ExternalCommand c;
      c.kind = ExternalCommand::Kind::rotor_speeds;
      c.rotor_speeds_radps = control::RotorVector::Constant(4, speed_radps);
      return std::optional<ExternalCommand>(c);
    };
  };
  const auto slow = step_through(config, 0.1, constant(400.0));
  const auto fast = step_through(config, 0.1, constant(420.0));
  ASSERT_EQ(slow.size(), 10u);
  for (const LogRow& row : slow) EXPECT_EQ(row.rotor_cmd_radps, Eigen::VectorXd::Constant(4, 400));
  // The initial hover command acts over [0, d T): the rotors see the difference from t_{d+1}.
  for (int k = 0; k <= delay; ++k) {
    EXPECT_TRUE(same_bits(slow[k].rotor_applied_radps, fast[k].rotor_applied_radps)) << k;
  }
  EXPECT_LT(slow[delay + 1].rotor_applied_radps[0], fast[delay + 1].rotor_applied_radps[0]);
}

TEST(CoSimulationStepping, ThrustAndTorqueGoThroughTheAllocation) {
  const CoSimulationConfig config = pendulum_config(0);
  const auto rows = step_through(config, 0.05, [](int) {
    ExternalCommand c;
    c.kind = ExternalCommand::Kind::thrust_torque;
    c.thrust_N = 12.0;
    c.torque_B_Nm = control::Vec3(0.0, 0.0, 0.0);
    return std::optional<ExternalCommand>(c);
  });
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_DOUBLE_EQ(rows.back().thrust_cmd_N, 12.0);
  // Zero torque on the symmetric "+" Pelican: four equal speeds.
  const Eigen::VectorXd w = rows.back().rotor_cmd_radps;
  EXPECT_NEAR(w.maxCoeff() - w.minCoeff(), 0.0, 1e-9);
}

TEST(CoSimulationStepping, MisuseThrowsAndTheEndReturnsNull) {
  CoSimulation co_simulation(pendulum_config(0), {});
  EXPECT_THROW(co_simulation.begin_period(), std::logic_error);
  co_simulation.start(0.02, target, [](const LogRow&) {});
  EXPECT_THROW(co_simulation.end_period(std::nullopt, Eigen::VectorXd()), std::logic_error);
  ASSERT_NE(co_simulation.begin_period(), nullptr);
  // No servos on this vehicle: refused before anything runs; the period is still open.
  EXPECT_THROW(co_simulation.end_period(std::nullopt, Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
  co_simulation.end_period(std::nullopt, Eigen::VectorXd());
  ASSERT_NE(co_simulation.begin_period(), nullptr);
  co_simulation.end_period(std::nullopt, Eigen::VectorXd());
  EXPECT_EQ(co_simulation.begin_period(), nullptr);
  EXPECT_EQ(co_simulation.finish().periods, 2);
}

}  // namespace
}  // namespace aerowrench::runtime
