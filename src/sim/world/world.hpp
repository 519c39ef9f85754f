#pragma once
// The simulated world: a Bullet btMultiBodyDynamicsWorld (double precision; stock Bullet's or
// src/sim/bullet/'s, by WorldSettings::contact_solver), an optional ground plane z = 0, and the
// robots in it. One World per run: Bullet's caches make a reused world
// non-deterministic, a fresh one is bitwise repeatable.
//
// Stepping: World::step(dt) applies each robot's joint damping/friction torques, then runs
// exactly one Bullet step of dt (stepSimulation(dt, 0)). Apply actuator loads before step();
// Bullet clears all applied loads at the end of every step.

#include <filesystem>
#include <memory>
#include <vector>

#include "sim/model/robot.hpp"
#include "sim/model/urdf_model.hpp"
#include "sim/world/world_settings.hpp"

class btCollisionConfiguration;
class btCollisionDispatcher;
class btBroadphaseInterface;
class btMultiBodyConstraintSolver;
class btMultiBodyDynamicsWorld;
class btCollisionObject;
class btCollisionShape;
struct btOverlapFilterCallback;

namespace aerowrench::sim {

class World {
 public:
  // Throws std::invalid_argument if settings.validate() fails.
  explicit World(const WorldSettings& settings = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Builds a robot from a validated model. The reference stays valid for the World's lifetime.
  Robot& add_robot(UrdfModel model, const RobotOptions& options = {});
  // parse_urdf_file() + add_robot().
  Robot& load_robot(const std::filesystem::path& urdf_path, const RobotOptions& options = {});

  // One physics step of dt_s [s] (> 0): joint damping/friction, then Bullet.
  void step(double dt_s);
  double time_s() const { return time_s_; }  // sum of the steps taken [s]

  const WorldSettings& settings() const { return settings_; }
  int robot_count() const { return static_cast<int>(robots_.size()); }
  Robot& robot(int index) { return *robots_.at(static_cast<std::size_t>(index)); }
  btMultiBodyDynamicsWorld& bullet_world() { return *dynamics_world_; }
  // The ground plane collision object, or nullptr without one.
  btCollisionObject* ground() { return ground_.get(); }

 private:
  WorldSettings settings_;
  std::unique_ptr<btCollisionConfiguration> collision_configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btOverlapFilterCallback> pair_filter_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<btMultiBodyDynamicsWorld> dynamics_world_;
  std::unique_ptr<btCollisionShape> ground_shape_;
  std::unique_ptr<btCollisionObject> ground_;
  std::vector<std::unique_ptr<Robot>> robots_;
  double time_s_ = 0.0;
};

}  // namespace aerowrench::sim
