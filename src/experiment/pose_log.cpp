#include "experiment/pose_log.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "runtime/pose_log_writer.hpp"
#include "sim/aero/disturbance_fan_jet.hpp"

namespace aerowrench::experiment {
namespace {

nlohmann::json vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json geometry_json(const Eigen::Isometry3d& X_LG, const sim::Geometry& g) {
  const Eigen::Quaterniond q(X_LG.linear());
  nlohmann::json j = {{"origin_xyz_m", vec3(X_LG.translation())},
                      {"origin_quat_xyzw", {q.x(), q.y(), q.z(), q.w()}}};
  switch (g.type) {
    case sim::GeometryType::box:
      j["type"] = "box";
      j["size_m"] = vec3(g.box_size_m);
      break;
    case sim::GeometryType::cylinder:
      j["type"] = "cylinder";
      j["radius_m"] = g.radius_m;
      j["length_m"] = g.length_m;
      break;
    case sim::GeometryType::sphere:
      j["type"] = "sphere";
      j["radius_m"] = g.radius_m;
      break;
    case sim::GeometryType::mesh:
      j["type"] = "mesh";
      j["file"] = g.mesh_path.string();
      j["scale"] = vec3(g.mesh_scale);
      break;
  }
  return j;
}

// A visual: its geometry, its colour when the URDF gives one; a mesh that was not found is
// {"type": "missing", "file": the URDF's name for it}, which the replay reports and skips.
nlohmann::json visual_json(const sim::Visual& v) {
  if (!v.missing_mesh.empty()) return {{"type", "missing"}, {"file", v.missing_mesh}};
  nlohmann::json j = geometry_json(v.X_LG, v.geometry);
  if (v.rgba) j["rgba"] = {(*v.rgba)[0], (*v.rgba)[1], (*v.rgba)[2], (*v.rgba)[3]};
  return j;
}

}  // namespace

bool writes_pose_log(const Scenario& scenario, const runtime::CoSimulation& co_simulation) {
  if (scenario.pose_log == "on") return true;
  if (scenario.pose_log == "off") return false;
  return scenario.write_log && co_simulation.has_articulation_or_objects();
}

int pose_log_every_periods(const Scenario& scenario) {
  const double control_rate_hz = 1.0 / scenario.sim.controller.period_s;
  return std::max(1, static_cast<int>(std::lround(control_rate_hz / scenario.pose_rate_hz)));
}

std::string pose_log_header(const Scenario& scenario, const runtime::CoSimulation& co_simulation) {
  const int every = pose_log_every_periods(scenario);
  const double period_s = scenario.sim.controller.period_s;
  nlohmann::json bodies = nlohmann::json::array();
  for (const runtime::PoseBody& b : co_simulation.pose_bodies()) {
    nlohmann::json geometry = nlohmann::json::array();
    for (const sim::Collision& c : b.geometry)
      geometry.push_back(geometry_json(c.X_LG, c.geometry));
    nlohmann::json visual = nlohmann::json::array();
    for (const sim::Visual& v : b.visuals) visual.push_back(visual_json(v));
    bodies.push_back({{"name", b.name},
                      {"kind", runtime::to_string(b.kind)},
                      {"moves", b.moves},
                      {"geometry", geometry},
                      {"visual", visual}});
  }
  nlohmann::json segments = nlohmann::json::array();
  for (const SegmentInfo& s : scenario.trajectory.segments()) {
    segments.push_back({{"label", s.label},
                        {"kind", std::string(to_string(s.kind))},
                        {"t_begin_s", s.t_begin_s},
                        {"t_end_s", s.t_end_s}});
  }
  nlohmann::json fans = nlohmann::json::array();
  for (std::size_t i = 0; i < scenario.disturbances.count("fan"); ++i) {
    const auto& p = scenario.disturbances.params<sim::FanJetParams>("fan", i);
    fans.push_back({{"exit_centre_W_m", vec3(p.exit_centre_W_m)},
                    {"direction_W", vec3(p.direction_W.normalized())},
                    {"nozzle_radius_m", p.nozzle_radius_m},
                    {"exit_speed_mps", p.exit_speed_mps},
                    {"decay_constant", p.decay_constant},
                    {"spreading_rate", p.spreading_rate}});
  }
  const nlohmann::json header = {
      {"format", "aerowrench poses"},
      {"version", 1},
      {"frame", "W"},
      {"pose_rate_hz", 1.0 / (every * period_s)},
      {"every_periods", every},
      {"control_period_s", period_s},
      {"floats_per_frame", 1 + 7 * co_simulation.pose_bodies().size()},
      {"frame_bytes",
       runtime::PoseLogWriter::frame_bytes(static_cast<int>(co_simulation.pose_bodies().size()))},
      {"frame_layout", "t_s, then per body p_x_W_m p_y_W_m p_z_W_m q_x q_y q_z q_w (float32 LE)"},
      {"urdf", scenario.sim.urdf_path.string()},
      {"bodies", bodies},
      {"segments", segments},
      {"fans", fans}};
  return header.dump();
}

}  // namespace aerowrench::experiment
