#pragma once
// The task side of each control period (co_simulation.hpp "Tasks"): at t_k it observes the plant
// (true base state, arm joints, grasp monitor), steps the TaskSequencer, and applies what it
// returns — arm servo targets, gripper open/close, attachment requests — and turns a new vehicle
// goal into a quintic rest-to-rest move (JointTrajectory over x, y, z, yaw within the vehicle
// limits) from the reference at that moment. Until the first goal the scenario's reference
// function flies.

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <optional>

#include "runtime/joint_trajectory.hpp"
#include "runtime/plant.hpp"
#include "runtime/reference.hpp"

namespace aerowrench::runtime {

class TaskDriver {
 public:
  // `plant` must have a sequencer (a run with tasks); both outlive the driver.
  TaskDriver(Plant& plant, const CoSimulationConfig& config, ReferenceFunction reference);

  // One period at t_s [s], before the reference of the period is taken.
  void step(double t_s);
  // The reference at t_s: the move to the latest goal, or the reference function before one.
  ReferenceWorld reference(double t_s);

  // Largest distance of the grasped object from where it sat in the tool frame at the first
  // grasped period, over the grasped periods [m]; NaN before a grasp.
  double max_grasp_drift_m() const { return max_grasp_drift_m_; }
  // When the drift first exceeded the sequencer's slip_tolerance_m [s]; NaN if it never did.
  double slip_s() const { return slip_s_; }

 private:
  Plant& plant_;
  const CoSimulationConfig& config_;
  ReferenceFunction fallback_;
  JointMotionLimits goal_limits_;
  std::optional<JointTrajectory> goal_move_;
  std::optional<ReferenceWorld> last_reference_;
  std::optional<Eigen::Vector3d> grasp_offset_T_;
  double max_grasp_drift_m_ = std::numeric_limits<double>::quiet_NaN();
  double slip_s_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace aerowrench::runtime
