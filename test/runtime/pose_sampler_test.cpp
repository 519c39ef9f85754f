// The pose sampler through the co-simulation's pose sink: frames at the requested decimation,
// the base link's logged pose equal to the log's true position, the pendulum link hanging below
// the base, and the log unchanged by sampling.
#include "runtime/pose_sampler.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "runtime/co_simulation.hpp"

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

struct Flight {
  std::vector<LogRow> rows;
  std::vector<double> t_s;
  std::vector<std::vector<Eigen::Isometry3d>> poses;
};

Flight fly(const std::string& model, int every_periods) {
  CoSimulation co_simulation(hover_config(model), {});
  Flight f;
  if (every_periods > 0) {
    co_simulation.set_pose_sink(every_periods,
                                [&](double t_s, const std::vector<Eigen::Isometry3d>& X_W) {
                                  f.t_s.push_back(t_s);
                                  f.poses.push_back(X_W);
                                });
  }
  ReferenceWorld hold;
  hold.p_W_m = Eigen::Vector3d(0.2, 0.0, 1.0);  // a step, so that the pendulum swings
  co_simulation.run(
      0.5, [&](double) { return hold; }, [&](const LogRow& row) { f.rows.push_back(row); });
  return f;
}

TEST(PoseSampler, FramesAtTheDecimatedRateMatchTheLog) {
  const Flight f = fly("pelican_pendulum", 5);
  // Periods k = 0, 5, …, 50 (the run's last sample at t = 0.5 s included).
  ASSERT_EQ(f.t_s.size(), 11u);
  for (std::size_t i = 0; i < f.t_s.size(); ++i) EXPECT_NEAR(f.t_s[i], 0.05 * i, 1e-12);
  // Row k holds the true base position at t_k: the base link's frame is it.
  for (std::size_t i = 0; i + 1 < f.t_s.size(); ++i) {
    const LogRow& row = f.rows.at(5 * i);
    ASSERT_NEAR(row.t_s, f.t_s[i], 1e-12);
    EXPECT_LT((f.poses[i][0].translation() - row.p_W_m).norm(), 1e-12) << i;
  }
}

TEST(PoseSampler, ListsEveryLinkAndThePendulumHangsBelowTheBase) {
  CoSimulation co_simulation(hover_config("pelican_pendulum"), {});
  const std::vector<PoseBody>& bodies = co_simulation.pose_bodies();
  const Flight f = fly("pelican_pendulum", 1);
  ASSERT_EQ(f.poses.front().size(), bodies.size());
  EXPECT_TRUE(co_simulation.has_articulation_or_objects());
  int pendulum = -1;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    EXPECT_EQ(bodies[i].kind, PoseBody::Kind::link);
    if (bodies[i].name.find("pendulum") != std::string::npos) pendulum = static_cast<int>(i);
  }
  ASSERT_GE(pendulum, 0);
  const Eigen::Isometry3d& X_base = f.poses.back()[0];
  EXPECT_LT(f.poses.back()[pendulum].translation().z(), X_base.translation().z());
}

TEST(PoseSampler, ABareVehicleHasNoArticulation) {
  CoSimulation co_simulation(hover_config("pelican"), {});
  EXPECT_FALSE(co_simulation.has_articulation_or_objects());
}

TEST(PoseSampler, SamplingLeavesTheLogBitIdentical) {
  const Flight with = fly("pelican_pendulum", 1);
  const Flight without = fly("pelican_pendulum", 0);
  ASSERT_EQ(with.rows.size(), without.rows.size());
  for (std::size_t k = 0; k < with.rows.size(); ++k) {
    const LogRow &a = with.rows[k], &b = without.rows[k];
    ASSERT_EQ(std::memcmp(a.p_W_m.data(), b.p_W_m.data(), 3 * sizeof(double)), 0) << k;
    ASSERT_EQ(std::memcmp(a.f_hat_W_N.data(), b.f_hat_W_N.data(), 3 * sizeof(double)), 0) << k;
    ASSERT_EQ(std::memcmp(a.f_true_W_N.data(), b.f_true_W_N.data(), 3 * sizeof(double)), 0) << k;
  }
}

}  // namespace
}  // namespace aerowrench::runtime
