#include "sim/world/world_settings.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace aerowrench::sim {
namespace {

[[noreturn]] void reject(const std::string& field, double value, const std::string& expected) {
  std::ostringstream out;
  out << "world." << field << " = " << value << ": expected " << expected;
  throw std::invalid_argument(out.str());
}

[[noreturn]] void reject(const std::string& field, const std::string& value,
                         const std::string& expected) {
  throw std::invalid_argument("world." + field + " = '" + value + "': expected " + expected);
}

}  // namespace

bool project_contact_solver_built() { return AEROWRENCH_BULLET_EXTENSIONS != 0; }

void WorldSettings::validate() const {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(gravity_W[i])) {
      reject("gravity_W[" + std::to_string(i) + "]", gravity_W[i], "a finite value");
    }
  }
  if (!(linear_damping >= 0.0) || !std::isfinite(linear_damping)) {
    reject("linear_damping", linear_damping, "a finite value >= 0");
  }
  if (!(angular_damping >= 0.0) || !std::isfinite(angular_damping)) {
    reject("angular_damping", angular_damping, "a finite value >= 0");
  }
  if (!(max_coordinate_velocity > 0.0) || !std::isfinite(max_coordinate_velocity)) {
    reject("max_coordinate_velocity", max_coordinate_velocity, "a finite value > 0");
  }
  if (solver_iterations < 1) reject("solver_iterations", solver_iterations, ">= 1");
  if (!(contact_friction >= 0.0) || !std::isfinite(contact_friction)) {
    reject("contact_friction", contact_friction, "a finite value >= 0");
  }
  if (!(contact_restitution >= 0.0 && contact_restitution <= 1.0)) {
    reject("contact_restitution", contact_restitution, "a value in [0, 1]");
  }
  if (!(sleep_speed_mps >= 0.0) || !std::isfinite(sleep_speed_mps)) {
    reject("sleep_speed_mps", sleep_speed_mps, "a finite value >= 0 m/s");
  }
  if (!(sleep_angular_speed_radps >= 0.0) || !std::isfinite(sleep_angular_speed_radps)) {
    reject("sleep_angular_speed_radps", sleep_angular_speed_radps, "a finite value >= 0 rad/s");
  }
  if (!(collision_margin_m > 0.0 && collision_margin_m <= 0.1)) {
    reject("collision_margin_m", collision_margin_m, "a value in (0, 0.1] m");
  }
  if (!project_contact_solver_built() && contact_solver == "project") {
    reject("contact_solver", contact_solver,
           "bullet: this build has no src/sim/bullet/ (AEROWRENCH_BULLET_EXTENSIONS=OFF)");
  }
  if (contact_solver != "project" && contact_solver != "bullet") {
    reject("contact_solver", contact_solver, "project or bullet");
  }
}

}  // namespace aerowrench::sim
