#include "sim/world/world_settings.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "check/parameter_check.hpp"

namespace aerowrench::sim {
namespace {

constexpr int kMaxSolverIterations = 10000;

[[noreturn]] void reject(const std::string& field, const std::string& value,
                         const std::string& expected) {
  throw check::ParameterError("world." + field + " = '" + value + "': expected " + expected);
}

}  // namespace

bool project_contact_solver_built() { return AEROWRENCH_BULLET_EXTENSIONS != 0; }

void WorldSettings::validate() const {
  check::require_finite("world.gravity_W", gravity_W, "m/s^2");
  check::require_non_negative("world.linear_damping", linear_damping);
  check::require_non_negative("world.angular_damping", angular_damping);
  check::require_positive("world.max_coordinate_velocity", max_coordinate_velocity);
  // Bullet stops iterating at convergence, but a contact that never converges runs them all, in
  // every step: an iteration count in the millions is a hang, not a setting.
  check::require_in_closed_range("world.solver_iterations", solver_iterations, 1,
                                 kMaxSolverIterations);
  check::require_non_negative("world.solver_tolerance_mps", solver_tolerance_mps, "m/s");
  check::require_in_closed_range("world.solver_warm_start", solver_warm_start, 0.0, 1.0);
  check::require_non_negative("world.contact_friction", contact_friction);
  check::require_in_closed_range("world.contact_restitution", contact_restitution, 0.0, 1.0);
  check::require_non_negative("world.sleep_speed_mps", sleep_speed_mps, "m/s");
  check::require_non_negative("world.sleep_angular_speed_radps", sleep_angular_speed_radps,
                              "rad/s");
  if (!(collision_margin_m > 0.0 && collision_margin_m <= 0.1)) {
    check::fail("world.collision_margin_m", collision_margin_m, "a value in (0, 0.1]", "m");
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
