#include "experiment/manipulation_spec.hpp"

#include <Eigen/Geometry>
#include <stdexcept>

#include "sim/model/model_error.hpp"
#include "sim/objects/object_mass_properties.hpp"

namespace aerowrench::experiment {
namespace {

sim::SceneObjectSpec read_object(YamlReader& r, const std::filesystem::path& scenario_file) {
  sim::SceneObjectSpec o;
  r.require("name", o.name);
  std::string shape;
  r.require("shape", shape);
  if (shape == "box") {
    o.geometry.type = sim::GeometryType::box;
    r.require("size_m", o.geometry.box_size_m);
  } else if (shape == "cylinder") {
    o.geometry.type = sim::GeometryType::cylinder;
    r.require("radius_m", o.geometry.radius_m);
    r.require("length_m", o.geometry.length_m);
  } else if (shape == "sphere") {
    o.geometry.type = sim::GeometryType::sphere;
    r.require("radius_m", o.geometry.radius_m);
  } else if (shape == "mesh") {
    o.geometry.type = sim::GeometryType::mesh;
    std::string mesh;
    r.require("mesh", mesh);
    o.geometry.mesh_path = resolve_relative_to(scenario_file, mesh);
    std::error_code error;
    if (!std::filesystem::is_regular_file(o.geometry.mesh_path, error)) {
      r.fail("mesh", "'" + o.geometry.mesh_path.string() +
                         "': no such file (expected an STL, OBJ or DAE mesh, relative to the "
                         "scenario file)");
    }
    o.geometry.mesh_path = std::filesystem::absolute(o.geometry.mesh_path).lexically_normal();
    r.read("scale", o.geometry.mesh_scale);
  } else {
    r.fail("shape", "'" + shape + "': expected box, cylinder, sphere or mesh");
  }
  r.read("mass_kg", o.mass_kg);
  r.read("density_kg_m3", o.density_kg_m3);
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
  r.require("position_m", p);
  r.read("rpy_rad", rpy);
  o.X_WO.translation() = p;
  o.X_WO.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  r.read("friction", o.friction);
  r.read("rolling_friction_m", o.rolling_friction);
  r.read("spinning_friction_m", o.spinning_friction);
  r.read("restitution", o.restitution);
  r.finish();
  r.located([&] { o.validate("object"); });
  if (o.geometry.type == sim::GeometryType::mesh && o.is_free()) {
    // A mesh that cannot be read or has no volume, reported here with the scenario's location
    // (the mesh is cached for the run).
    try {
      sim::object_mass_properties(o.geometry, o.mass_kg, o.density_kg_m3);
    } catch (const sim::ModelError& e) {
      r.fail("mesh", e.what());
    }
  }
  return o;
}

runtime::TaskSpec read_task(YamlReader& r) {
  runtime::TaskSpec t;
  std::string type;
  r.require("type", type);
  try {
    t.kind = runtime::task_kind_from_string(type);
  } catch (const std::invalid_argument& e) {
    r.fail("type", e.what());
  }
  r.read("name", t.name);
  r.read("timeout_s", t.timeout_s);
  // Only the keys the kind uses (runtime::TaskSpec): any other is an unknown key here, so a
  // yaw on a reach or a duration on a go_to is an error rather than silently ignored.
  using runtime::TaskKind;
  const TaskKind k = t.kind;
  const bool moves_vehicle = k == TaskKind::take_off || k == TaskKind::land ||
                             k == TaskKind::go_to || k == TaskKind::carry || k == TaskKind::lift;
  const bool moves_tool = k == TaskKind::reach || k == TaskKind::place;
  if (moves_vehicle || moves_tool) {
    r.read("position_m", t.position_m);
    r.read("tolerance_m", t.tolerance_m);
  }
  if (k == TaskKind::go_to || k == TaskKind::carry) r.read("yaw_rad", t.yaw_rad);
  if (moves_tool) {
    std::string frame = "world";
    r.read("frame", frame);
    if (frame == "world") {
      t.frame = runtime::GoalFrame::world;
    } else if (frame == "vehicle") {
      t.frame = runtime::GoalFrame::vehicle;
    } else {
      r.fail("frame", "'" + frame + "': expected world or vehicle");
    }
  }
  if (k == TaskKind::hold) r.read("duration_s", t.duration_s);
  if (k == TaskKind::grasp) r.read("grip_force_N", t.grip_force_N);
  r.finish();
  r.located([&] { t.validate("task"); });
  return t;
}

}  // namespace

void read_manipulation(YamlReader& root, const std::filesystem::path& scenario_file,
                       runtime::CoSimulationConfig& sim) {
  for (YamlReader& entry : root.children("objects"))
    sim.objects.push_back(read_object(entry, scenario_file));
  for (YamlReader& entry : root.children("tasks")) sim.tasks.push_back(read_task(entry));
  YamlReader grasp = root.child("grasp");
  grasp.read("object", sim.grasp_object);
  grasp.read("attach", sim.use_attachment);
  grasp.read("slip_tolerance_m", sim.sequencer.slip_tolerance_m);
  grasp.finish();
  YamlReader seq = root.child("sequencer");
  seq.read("arm_kp_scale", sim.arm_kp_scale);
  seq.read("arm_kd_scale", sim.arm_kd_scale);
  seq.read("arm_velocity_fraction", sim.arm_velocity_fraction);
  seq.read("arm_acceleration_radps2", sim.arm_acceleration_radps2);
  seq.read("vehicle_speed_mps", sim.vehicle_speed_mps);
  seq.read("vehicle_accel_mps2", sim.vehicle_accel_mps2);
  seq.read("joint_tolerance_rad", sim.sequencer.joint_tolerance_rad);
  seq.read("yaw_tolerance_rad", sim.sequencer.yaw_tolerance_rad);
  seq.read("settle_s", sim.sequencer.settle_s);
  seq.read("stop_on_failure", sim.sequencer.stop_on_failure);
  seq.finish();
}

}  // namespace aerowrench::experiment
