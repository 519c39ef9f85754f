// The manipulation wiring of the co-simulation on a shortened experiments/manipulation/
// pick_and_place.yaml (the flight up to the end of the carry): the friction grasp holds through
// lift and carry (the box moves less than 1 cm in the palm frame), and after settling the
// estimator's vertical force changes by the box's weight: mean f̂_z over the `loaded` hold minus
// mean f̂_z over the `before_grasp` hold (same arm pose, 1 s transients left out) = −m g within
// 10 %. The nominal model knows neither the arm nor the box, so the weight is only seen by the
// estimator.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "experiment/disturbance_spec.hpp"
#include "experiment/scenario.hpp"
#include "experiment/sensor_spec.hpp"
#include "runtime/co_simulation.hpp"

namespace aerowrench::experiment {
namespace {

const std::filesystem::path kFile = std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "experiments" /
                                    "manipulation" / "pick_and_place.yaml";

const runtime::TaskRecord& record(const runtime::RunStatus& status, const std::string& name) {
  for (const auto& r : status.tasks) {
    if (r.name == name) return r;
  }
  throw std::runtime_error("no task named " + name);
}

double mean_f_hat_z(const std::vector<runtime::LogRow>& rows, double begin_s, double end_s) {
  double sum = 0.0;
  int n = 0;
  for (const auto& row : rows) {
    if (row.t_s >= begin_s && row.t_s <= end_s) {
      sum += row.f_hat_W_N.z();
      ++n;
    }
  }
  return n > 0 ? sum / n : std::nan("");
}

// Runs scenario `s` with its task sequence cut after the carry, hovering at its start point;
// the log rows go to `rows` unless it is null.
runtime::RunStatus run_to_the_end_of_the_carry(Scenario s, std::vector<runtime::LogRow>* rows) {
  std::size_t carry_end = 0;
  for (std::size_t i = 0; i < s.sim.tasks.size(); ++i) {
    if (s.sim.tasks[i].name == "carry") carry_end = i + 1;
  }
  if (carry_end == 0) throw std::runtime_error("no task named carry");
  s.sim.tasks.resize(carry_end);
  s.sim.controller_thread = false;
  runtime::CoSimulation sim(s.sim, build_disturbances(s.disturbances, s.seed),
                            build_sensor(s.sensors, s.seed));
  const Eigen::Vector3d p0 = s.sim.initial_position_W_m;
  return sim.run(
      40.0,
      [&](double) {
        runtime::ReferenceWorld r;
        r.p_W_m = p0;
        return r;
      },
      [&](const runtime::LogRow& row) {
        if (rows) rows->push_back(row);
      });
}

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, kFile);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

const std::string kBase = R"(name: m
robot: {urdf: ../../urdf/pelican_arm.urdf}
trajectory: {segments: [{type: hover, duration_s: 1.0}]}
)";

TEST(Manipulation, ParserReadsObjectsTasksAndGraspAndNamesBadKeys) {
  const Scenario s = parse_scenario(kBase + R"(objects:
  - {name: t, shape: box, size_m: [0.3, 0.3, 0.7], position_m: [0.2, 0.0, 0.35]}
  - {name: c, shape: cylinder, radius_m: 0.02, length_m: 0.1, mass_kg: 0.1, position_m: [0.2, 0.0, 0.75], rpy_rad: [0.0, 0.0, 1.0], friction: 0.5}
tasks:
  - {type: reach, frame: vehicle, position_m: [0.1, 0.0, -0.2], tolerance_m: 0.01, timeout_s: 4.0}
  - {type: grasp, grip_force_N: 3.0}
grasp: {object: c, attach: true}
sequencer: {arm_kp_scale: 10.0}
)",
                                    kFile);
  ASSERT_EQ(s.sim.objects.size(), 2u);
  EXPECT_EQ(s.sim.objects[0].mass_kg, 0.0);
  EXPECT_EQ(s.sim.objects[1].geometry.type, sim::GeometryType::cylinder);
  EXPECT_DOUBLE_EQ(s.sim.objects[1].geometry.length_m, 0.1);
  EXPECT_NEAR(s.sim.objects[1].X_WO.linear()(1, 0), std::sin(1.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.sim.objects[1].friction, 0.5);
  ASSERT_EQ(s.sim.tasks.size(), 2u);
  EXPECT_EQ(s.sim.tasks[0].kind, runtime::TaskKind::reach);
  EXPECT_EQ(s.sim.tasks[0].frame, runtime::GoalFrame::vehicle);
  EXPECT_DOUBLE_EQ(s.sim.tasks[1].grip_force_N, 3.0);
  EXPECT_EQ(s.sim.grasp_object, "c");
  EXPECT_TRUE(s.sim.use_attachment);
  EXPECT_DOUBLE_EQ(s.sim.arm_kp_scale, 10.0);

  EXPECT_NE(error_of(kBase + "objects: [{name: a, shape: cone, position_m: [0, 0, 0]}]\n")
                .find("objects[0].shape"),
            std::string::npos);
  EXPECT_NE(error_of(kBase + "tasks: [{type: fly}]\n").find("tasks[0]"), std::string::npos);
  EXPECT_NE(
      error_of(kBase + "tasks: [{type: hold}]\ngrasp: {object: nothing}\n").find("grasp.object"),
      std::string::npos);
}

TEST(Manipulation, GraspHoldsThroughTheCarryAndTheEstimateSeesTheWeight) {
  std::vector<runtime::LogRow> rows;
  const runtime::RunStatus status = run_to_the_end_of_the_carry(load_scenario(kFile), &rows);
  double end_s = 0.0;
  ASSERT_EQ(status.status, "ok") << status.reason;
  for (const auto& r : status.tasks) {
    EXPECT_EQ(r.status, runtime::TaskStatus::ok)
        << r.name << " " << runtime::to_string(r.status) << ": " << r.message;
    end_s = std::max(end_s, r.end_s);
  }
  EXPECT_TRUE(status.tasks_ok);
  // The grasp held: the box stayed within 1 cm of where it sat in the palm when grasped.
  ASSERT_TRUE(std::isfinite(status.max_grasp_drift_m));
  EXPECT_LT(status.max_grasp_drift_m, 0.01);
  // It travelled with the vehicle: 1 m in x, 0.15 m up.
  EXPECT_NEAR(status.object_final_p_W_m.x(), 0.10 + 1.0, 0.05);
  EXPECT_NEAR(status.object_final_p_W_m.z(), 0.72 + 0.15, 0.05);

  const auto& before = record(status, "before_grasp");
  const auto& loaded = record(status, "loaded");
  const double f_before = mean_f_hat_z(rows, before.start_s + 1.0, before.end_s);
  const double f_loaded = mean_f_hat_z(rows, loaded.start_s + 1.0, loaded.end_s);
  const double weight_N = 0.2 * 9.80665;
  EXPECT_NEAR(f_loaded - f_before, -weight_N, 0.1 * weight_N)
      << "f_hat_z before the grasp " << f_before << " N, loaded " << f_loaded << " N";
}

// The friction grasp does not hinge on where exactly the box stands: offsets of up to 2 mm
// from the scenario's position (the fingers close on other points of its faces) all hold
// through lift, hold and carry within 1 cm (the wider random sweep:
// grasp_robustness_test.cpp; the margins: docs/grasping.md).
TEST(Manipulation, GraspHoldsForBoxPositionsWithin2mm) {
  for (const Eigen::Vector2d& offset_m :
       {Eigen::Vector2d(-0.002, 0.0), Eigen::Vector2d(0.002, 0.0), Eigen::Vector2d(0.0, 0.002),
        Eigen::Vector2d(0.0, -0.002), Eigen::Vector2d(-0.001, 0.001)}) {
    Scenario s = load_scenario(kFile);
    for (auto& object : s.sim.objects) {
      if (object.name == "box") object.X_WO.translation().head<2>() += offset_m;
    }
    const runtime::RunStatus status = run_to_the_end_of_the_carry(s, nullptr);
    ASSERT_EQ(status.status, "ok") << status.reason;
    EXPECT_TRUE(status.tasks_ok) << "offset " << offset_m.transpose();
    EXPECT_LT(status.max_grasp_drift_m, 0.01) << "offset " << offset_m.transpose();
  }
}

}  // namespace
}  // namespace aerowrench::experiment
