#pragma once
// Grasp state of one scene object in a robot's gripper, read from the contact manifolds Bullet
// kept after the last step, and an optional attachment constraint.
//
// Per finger link, the normal force on the object is the sum over the manifold points between
// the finger's collider and the object (distance <= contact_distance_m) of Bullet's normal
// impulse over the step divided by dt. Then:
//  - grasped:  every finger touches the object with a normal force >= grasp_force_N;
//  - slipping: some finger touches it and the object's centre moves relative to the tool link
//              (as if rigidly fixed to it) faster than slip_speed_mps;
//  - dropped:  no finger touches it and it falls (vertical velocity < −fall_speed_mps) while
//              not attached.
//
// Attachment (optional, off unless attach() is called). A btMultiBodyFixedConstraint between
// the tool link and the object, holding the object's pose relative to the link as it is at the
// call, with an impulse limit of max_force_N·dt per row. attach() creates it only while grasped
// (both fingers pressing with >= grasp_force_N), so it models a latch or a strong grip that
// friction alone (μ·2F ≥ m g) might not give; release() removes it. It is not needed for a
// friction grasp: with μ = 0.8 a 0.2 kg box needs F >= 1.23 N per finger. Expect a sag of about
// g·dt²/erp in the constraint (erp2 = 0.2: ~0.05 mm at dt = 1 ms).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "sim/model/robot.hpp"
#include "sim/objects/scene_objects.hpp"
#include "sim/world/world.hpp"

class btMultiBodyFixedConstraint;

namespace aerowrench::sim {

struct GraspMonitorParams {
  // From the vehicle file's gripper (sim/model/arm_setup.hpp).
  std::vector<std::string> finger_links;  // >= 1
  std::string tool_link;                  // the palm: the link the fingers slide on
  double contact_distance_m = 1e-3;       // a manifold point counts at distance <= this [m], >= 0
  double grasp_force_N = 1.0;             // per finger, > 0
  double slip_speed_mps = 0.005;          // relative speed that counts as slip [m/s], > 0
  double fall_speed_mps = 0.05;           // downward speed that counts as falling [m/s], > 0
  double attachment_max_force_N = 50.0;   // per constraint row [N], > 0

  // Throws std::invalid_argument naming `prefix`.field, its value and the allowed range.
  void validate(std::string_view prefix = "grasp") const;
};

struct GraspStatus {
  std::vector<double> finger_force_N;  // per finger link, normal force on the object [N]
  std::vector<int> finger_points;      // per finger link, manifold points counted
  bool any_contact = false;
  bool grasped = false;
  bool slipping = false;
  bool dropped = false;
  bool attached = false;
  double relative_speed_mps = 0.0;  // |v_object − v_gripper at the object's centre| [m/s]
  // Object's centre in the tool link frame [m] (for holding the grasp pose, logging).
  Eigen::Vector3d p_object_T_m = Eigen::Vector3d::Zero();
};

class GraspMonitor {
 public:
  // Resolves the links (ModelError naming the missing link) and checks the parameters
  // (std::invalid_argument). `object` must be a free object of `objects`.
  GraspMonitor(World& world, Robot& robot, SceneObjects& objects, int object,
               const GraspMonitorParams& params);
  ~GraspMonitor();  // removes an attachment
  GraspMonitor(const GraspMonitor&) = delete;
  GraspMonitor& operator=(const GraspMonitor&) = delete;

  // Reads the contacts of the step of dt_s [s] just taken (call it after a World::step()); keeps
  // nothing from earlier calls, so it may be called after some steps only.
  const GraspStatus& update(double dt_s);
  const GraspStatus& status() const { return status_; }
  const GraspMonitorParams& params() const { return params_; }
  int object() const { return object_; }

  // Creates the attachment if the last update() reported a grasp; returns whether the object
  // is attached. A second call while attached does nothing.
  bool attach(double dt_s);
  void release();
  bool attached() const { return constraint_ != nullptr; }

 private:
  World& world_;
  Robot& robot_;
  SceneObjects& objects_;
  int object_;
  GraspMonitorParams params_;
  std::vector<int> fingers_;
  int tool_;
  std::unique_ptr<btMultiBodyFixedConstraint> constraint_;
  GraspStatus status_;
};

}  // namespace aerowrench::sim
