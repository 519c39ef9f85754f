#include "runtime/co_simulation.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <random>
#include <thread>

#include "control/gain_presets.hpp"
#include "sim/aero/disturbance_profiles.hpp"

namespace aerowrench::runtime {
namespace {

const std::filesystem::path kUrdf = std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf";

CoSimulationConfig hover_config(const std::string& model) {
  CoSimulationConfig config;
  config.urdf_path = kUrdf / (model + ".urdf");
  config.vehicle_path = kUrdf / (model + ".yaml");
  config.initial_position_W_m = Eigen::Vector3d(0.0, 0.0, 1.0);
  return config;
}

ReferenceWorld hold(const Eigen::Vector3d& p_W_m) {
  ReferenceWorld r;
  r.p_W_m = p_W_m;
  return r;
}

std::vector<LogRow> fly(CoSimulation& co_simulation, double duration_s,
                        const Eigen::Vector3d& target_W_m, RunStatus* status = nullptr) {
  std::vector<LogRow> rows;
  const RunStatus s = co_simulation.run(
      duration_s, [&](double) { return hold(target_W_m); },
      [&](const LogRow& row) { rows.push_back(row); });
  if (status) *status = s;
  return rows;
}

// Bitwise equality of two logs (NaN-safe, and -0.0 differs from 0.0).
bool identical(const std::vector<LogRow>& a, const std::vector<LogRow>& b) {
  if (a.size() != b.size()) return false;
  auto same = [](const auto& x, const auto& y) {
    return std::memcmp(x.data(), y.data(), sizeof(double) * x.size()) == 0;
  };
  for (std::size_t i = 0; i < a.size(); ++i) {
    const LogRow &r = a[i], &s = b[i];
    if (std::memcmp(&r.t_s, &s.t_s, sizeof(double)) != 0 || !same(r.p_W_m, s.p_W_m) ||
        !same(r.eta_W_rad, s.eta_W_rad) || !same(r.f_hat_W_N, s.f_hat_W_N) ||
        !same(r.tau_hat_W_Nm, s.tau_hat_W_Nm) || !same(r.f_true_W_N, s.f_true_W_N) ||
        !same(r.rotor_cmd_radps, s.rotor_cmd_radps) ||
        !same(r.rotor_applied_radps, s.rotor_applied_radps) || r.joint_q != s.joint_q) {
      return false;
    }
  }
  return true;
}

TEST(CoSimulation, HoldsHoverOfTheNominalVehicle) {
  CoSimulation co_simulation(hover_config("pelican"), {});
  RunStatus status;
  const auto rows = fly(co_simulation, 5.0, Eigen::Vector3d(0.0, 0.0, 1.0), &status);
  ASSERT_EQ(status.status, "ok") << status.reason;
  ASSERT_EQ(rows.size(), 500u);  // t = 0, 0.01, …, 4.99
  // The URDF vehicle is the nominal one up to g (9.80665 vs 9.81) and the rotor lag: within
  // 5 mm of the set point after 5 s.
  EXPECT_LT(rows.back().e_p_norm_m, 5e-3);
}

TEST(CoSimulation, CompensationRemovesTheOffsetOfAConstantForce) {
  // Remark 9: without compensation a constant force f leaves an offset f/K_p (K_p,x = 25 N/m);
  // with it the offset vanishes.
  auto run = [](bool compensate) {
    CoSimulationConfig config = hover_config("pelican");
    config.controller.controller.compensate_estimated_wrench = compensate;
    sim::ConstantWrenchParams push;
    push.force_W_N = Eigen::Vector3d(0.5, 0.0, 0.0);
    std::vector<std::unique_ptr<sim::Disturbance>> disturbances;
    disturbances.push_back(std::make_unique<sim::ConstantWrench>(push));
    CoSimulation co_simulation(config, std::move(disturbances));
    return fly(co_simulation, 8.0, Eigen::Vector3d(0.0, 0.0, 1.0)).back();
  };
  const LogRow off = run(false), on = run(true);
  EXPECT_NEAR(off.p_W_m.x(), 0.5 / 25.0, 2e-3);
  EXPECT_LT(on.e_p_norm_m, 2e-3);
  // The estimate finds the push (world x) within 2 %.
  EXPECT_NEAR(on.f_hat_W_N.x(), 0.5, 0.01);
  EXPECT_NEAR(on.f_true_W_N.x(), 0.5, 0.01);
}

TEST(CoSimulation, PendulumRunIsBitIdenticalWhateverTheThreadTiming) {
  CoSimulationConfig config = hover_config("pelican_pendulum");
  const Eigen::Vector3d target(0.3, -0.2, 1.2);
  CoSimulation first(config, {});
  const auto reference = fly(first, 3.0, target);

  CoSimulation second(config, {});
  EXPECT_TRUE(identical(reference, fly(second, 3.0, target)));

  // The controller thread delayed at random (up to 200 µs per step): same rows.
  for (const HandoffMode mode : {HandoffMode::kSpin, HandoffMode::kFutex, HandoffMode::kHybrid}) {
    config.handoff = mode;
    CoSimulation delayed(config, {});
    std::mt19937 rng(42);
    delayed.set_controller_hook(
        [&rng](int) { std::this_thread::sleep_for(std::chrono::microseconds(rng() % 200)); });
    EXPECT_TRUE(identical(reference, fly(delayed, 3.0, target))) << to_string(mode);
  }
  // Inline (no thread) gives the same rows too.
  config.controller_thread = false;
  CoSimulation inline_run(config, {});
  EXPECT_TRUE(identical(reference, fly(inline_run, 3.0, target)));
}

// With one CPU for the run a spin hand-off starts no thread (two threads spinning on one core
// are ~280x slower): the steps run on the sim thread, the rows are the threaded run's, and the
// status says so; with two it spins on a thread; hybrid with one runs inline too.
TEST(CoSimulation, SpinWithOneCpuFallsBackToTheSimThread) {
  CoSimulationConfig config = hover_config("pelican_pendulum");
  const Eigen::Vector3d target(0.3, -0.2, 1.2);
  config.handoff = HandoffMode::kSpin;
  config.cpus = 2;
  CoSimulation threaded(config, {});
  RunStatus threaded_status;
  const auto reference = fly(threaded, 2.0, target, &threaded_status);
  EXPECT_EQ(threaded_status.controller_handoff, "thread (spin)");
  EXPECT_FALSE(threaded_status.handoff_fell_back);

  config.cpus = 1;
  CoSimulation one_cpu(config, {});
  RunStatus status;
  EXPECT_TRUE(identical(reference, fly(one_cpu, 2.0, target, &status)));
  EXPECT_TRUE(status.handoff_fell_back);
  EXPECT_EQ(status.controller_handoff, "sim thread (spin with 1 CPU: fell back)");

  config.handoff = HandoffMode::kHybrid;
  CoSimulation hybrid(config, {});
  RunStatus hybrid_status;
  EXPECT_TRUE(identical(reference, fly(hybrid, 2.0, target, &hybrid_status)));
  EXPECT_FALSE(hybrid_status.handoff_fell_back);
  EXPECT_EQ(hybrid_status.controller_handoff, "sim thread (hybrid with 1 CPU)");
}

TEST(CoSimulation, ComputeDelayShiftsTheCommandByWholePeriods) {
  // With a delay of d periods the initial (hover) command is held over [0, d T) and the
  // response to sample 0 acts from d T on. Runs with d = 2 and d = 3 therefore see the same
  // rotor speeds up to t = 2 T and differ from t = 3 T on.
  auto run = [](int delay) {
    CoSimulationConfig config = hover_config("pelican");
    config.controller.delay_periods = delay;
    // The damped preset: the default rings with more than one period of delay (docs/gains.md).
    config.controller.controller.attitude =
        control::damped_attitude_gains(config.controller.nominal.inertia_body_kgm2);
    CoSimulation co_simulation(config, {});
    RunStatus status;
    auto rows = fly(co_simulation, 4.0, Eigen::Vector3d(0.2, 0.0, 1.0), &status);
    EXPECT_EQ(status.status, "ok") << status.reason;
    return rows;
  };
  const auto two = run(2), three = run(3);
  ASSERT_EQ(two.size(), 400u);
  for (int k = 0; k <= 2; ++k) EXPECT_EQ(two[k].rotor_applied_radps, three[k].rotor_applied_radps);
  EXPECT_NE(two[3].rotor_applied_radps, three[3].rotor_applied_radps);
  // Both still reach the set point 20 cm away.
  EXPECT_LT(two.back().e_p_norm_m, 0.02);
}

TEST(CoSimulation, AForceTooLargeToHoldEndsTheRunWithAStatusAndKeepsTheRows) {
  sim::StepWrenchParams shove;
  shove.force_W_N = Eigen::Vector3d(0.0, 0.0, -60.0);  // 5 g downwards from t = 1 s
  shove.start_s = 1.0;
  std::vector<std::unique_ptr<sim::Disturbance>> disturbances;
  disturbances.push_back(std::make_unique<sim::StepWrench>(shove));
  CoSimulation co_simulation(hover_config("pelican"), std::move(disturbances));
  RunStatus status;
  const auto rows = fly(co_simulation, 10.0, Eigen::Vector3d(0.0, 0.0, 1.0), &status);
  EXPECT_EQ(status.status, "crashed") << status.reason;
  EXPECT_FALSE(status.reason.empty());
  EXPECT_GT(status.sim_time_s, 1.0);
  EXPECT_LT(status.sim_time_s, 3.0);
  // Every period up to the stop has its row, with its estimate.
  EXPECT_EQ(static_cast<int>(rows.size()), status.periods);
  for (const auto& row : rows) EXPECT_TRUE(row.p_W_m.allFinite());
}

}  // namespace
}  // namespace aerowrench::runtime
