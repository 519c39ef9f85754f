#include "sim/aero/disturbance_drag.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "check/parameter_check.hpp"

namespace aerowrench::sim {
namespace {

std::string indexed(const std::string& field, std::size_t i) {
  return field + "[" + std::to_string(i) + "]";
}

// Air velocity relative to the body-fixed point r_B_m, world frame.
Eigen::Vector3d relative_air_velocity_W(const VehicleState& state, const AirFlow& air,
                                        const Eigen::Vector3d& r_B_m) {
  return air.air_velocity_W(state.point_position_W(r_B_m)) - state.point_velocity_W(r_B_m);
}

}  // namespace

void BodyDragParams::validate(std::string_view prefix) const {
  const std::string p(prefix);
  check::require_positive(p + ".air_density_kgpm3", air_density_kgpm3);
  check::require_non_negative(p + ".linear_coeff_Nspm", linear_coeff_Nspm);
  check::require_non_negative(p + ".drag_area_m2", drag_area_m2);
  if (sample_points_B_m.empty()) {
    throw std::invalid_argument(p + ".sample_points_B_m = []: expected at least one point");
  }
  for (std::size_t i = 0; i < sample_points_B_m.size(); ++i) {
    check::require_finite(indexed(p + ".sample_points_B_m", i), sample_points_B_m[i]);
  }
}

void RotorDragParams::validate(std::string_view prefix) const {
  const std::string p(prefix);
  check::require_non_negative(p + ".drag_coeff", drag_coeff);
  check::require_non_negative(p + ".disc_radius_m", disc_radius_m);
  if (axes_B.size() != hub_positions_B_m.size()) {
    throw std::invalid_argument(p + ".axes_B has " + std::to_string(axes_B.size()) +
                                " entries: expected one per hub in " + p + ".hub_positions_B_m (" +
                                std::to_string(hub_positions_B_m.size()) + ")");
  }
  for (std::size_t i = 0; i < hub_positions_B_m.size(); ++i) {
    check::require_finite(indexed(p + ".hub_positions_B_m", i), hub_positions_B_m[i]);
    check::require_nonzero(indexed(p + ".axes_B", i), axes_B[i]);
  }
}

BodyDrag::BodyDrag(const BodyDragParams& params) : params_(params) { params_.validate(); }

Wrench BodyDrag::wrench(const VehicleState& state, const AirFlow& air) const {
  const double share = 1.0 / static_cast<double>(params_.sample_points_B_m.size());
  const Eigen::Vector3d quadratic = 0.5 * params_.air_density_kgpm3 * params_.drag_area_m2;
  Wrench total;
  for (const Eigen::Vector3d& r_B : params_.sample_points_B_m) {
    const Eigen::Vector3d v_B = state.q_W_B.conjugate() * relative_air_velocity_W(state, air, r_B);
    const Eigen::Vector3d f_B = share * (params_.linear_coeff_Nspm.cwiseProduct(v_B) +
                                         quadratic.cwiseProduct(v_B.cwiseAbs().cwiseProduct(v_B)));
    total += force_at_offset(state.q_W_B * f_B, state.q_W_B * r_B);
  }
  return total;
}

RotorDrag::RotorDrag(const RotorDragParams& params) : params_(params) {
  params_.validate();
  const double ring = params_.disc_radius_m / std::sqrt(2.0);
  for (std::size_t i = 0; i < params_.hub_positions_B_m.size(); ++i) {
    Rotor rotor;
    rotor.hub_B_m = params_.hub_positions_B_m[i];
    rotor.axis_B = params_.axes_B[i].normalized();
    if (ring > 0.0) {
      // Two unit vectors spanning the disc plane.
      const Eigen::Vector3d helper =
          std::abs(rotor.axis_B.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
      const Eigen::Vector3d e1 = rotor.axis_B.cross(helper).normalized();
      const Eigen::Vector3d e2 = rotor.axis_B.cross(e1);
      for (const Eigen::Vector3d& e : {e1, e2, Eigen::Vector3d(-e1), Eigen::Vector3d(-e2)}) {
        rotor.samples_B_m.push_back(rotor.hub_B_m + ring * e);
      }
    } else {
      rotor.samples_B_m.push_back(rotor.hub_B_m);
    }
    hubs_.push_back(std::move(rotor));
  }
}

Wrench RotorDrag::wrench(const VehicleState& state, std::span<const double> rotor_speeds_radps,
                         const AirFlow& air) const {
  if (rotor_speeds_radps.size() != hubs_.size()) {
    throw std::invalid_argument("rotor_drag: " + std::to_string(rotor_speeds_radps.size()) +
                                " rotor speeds given: expected " + std::to_string(hubs_.size()) +
                                " (one per hub)");
  }
  Wrench total;
  for (std::size_t i = 0; i < hubs_.size(); ++i) {
    const Rotor& rotor = hubs_[i];
    Eigen::Vector3d v_rel_W = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& r_B : rotor.samples_B_m) {
      v_rel_W += relative_air_velocity_W(state, air, r_B);
    }
    v_rel_W /= static_cast<double>(rotor.samples_B_m.size());
    const Eigen::Vector3d axis_W = state.q_W_B * rotor.axis_B;
    const Eigen::Vector3d v_perp_W = v_rel_W - v_rel_W.dot(axis_W) * axis_W;
    const Eigen::Vector3d f_W = params_.drag_coeff * std::abs(rotor_speeds_radps[i]) * v_perp_W;
    total += force_at_offset(f_W, state.q_W_B * rotor.hub_B_m);
  }
  return total;
}

}  // namespace aerowrench::sim
