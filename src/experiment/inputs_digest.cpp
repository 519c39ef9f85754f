#include "experiment/inputs_digest.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include "experiment/sha256.hpp"
#include "sim/model/urdf_model.hpp"

namespace aerowrench::experiment {
namespace {

std::string file_sha256(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in.is_open())
    throw ScenarioError(path.string() + ": cannot open it to hash the run's inputs");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return sha256_hex(bytes.str());
}

}  // namespace

InputsDigest inputs_digest(const Scenario& scenario) {
  InputsDigest digest;
  const auto add = [&](std::string role, const std::filesystem::path& path) {
    digest.files.push_back({std::move(role), path.lexically_normal(), file_sha256(path)});
  };
  const runtime::CoSimulationConfig& sim = scenario.sim;
  add("urdf", sim.urdf_path);
  if (std::filesystem::exists(sim.vehicle_path)) add("vehicle", sim.vehicle_path);
  const sim::UrdfModel model = sim::parse_urdf_file(sim.urdf_path);
  std::set<std::filesystem::path> seen;
  for (const sim::Link& link : model.links) {
    for (const sim::Collision& c : link.collisions) {
      if (c.geometry.type != sim::GeometryType::mesh || !seen.insert(c.geometry.mesh_path).second) {
        continue;
      }
      add("collision_mesh " + link.name, c.geometry.mesh_path);
    }
  }
  if (!sim.tasks.empty()) {  // objects are in the world only with tasks
    for (const sim::SceneObjectSpec& o : sim.objects) {
      if (o.geometry.type == sim::GeometryType::mesh)
        add("object_mesh " + o.name, o.geometry.mesh_path);
    }
  }
  std::string text = "scenario " + scenario.sha256 + "\n";
  for (const InputFile& f : digest.files) text += f.role + " " + f.sha256 + "\n";
  digest.sha256 = sha256_hex(text);
  return digest;
}

}  // namespace aerowrench::experiment
