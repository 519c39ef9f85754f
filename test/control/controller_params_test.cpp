// Tests of ControllerParams::validate: defaults pass; each bad field is rejected with its name.

#include "control/controller_params.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "check/parameter_check.hpp"

namespace aerowrench::control {
namespace {

TEST(ControllerParams, DefaultsAreValid) { EXPECT_NO_THROW(ControllerParams{}.validate()); }

TEST(ControllerParams, EachBadFieldIsNamed) {
  const std::vector<std::pair<std::string, std::function<void(ControllerParams&)>>> cases = {
      {"controller.position.stiffness_N_per_m[2]",
       [](ControllerParams& p) { p.position.stiffness_N_per_m.z() = 0.0; }},
      {"controller.position.damping_Ns_per_m[0]",
       [](ControllerParams& p) { p.position.damping_Ns_per_m.x() = -1.0; }},
      {"controller.attitude.stiffness_Nm_per_rad[1]",
       [](ControllerParams& p) { p.attitude.stiffness_Nm_per_rad.y() = -0.1; }},
      {"controller.attitude.damping_Nms_per_rad[2]",
       [](ControllerParams& p) { p.attitude.damping_Nms_per_rad.z() = 0.0; }},
      {"controller.attitude.coupling_per_s",
       [](ControllerParams& p) { p.attitude.coupling_per_s = 0.0; }},
      {"controller.reference_filter.natural_frequency_radps",
       [](ControllerParams& p) { p.reference_filter.natural_frequency_radps = -3.0; }},
      {"controller.reference_filter.damping_ratio",
       [](ControllerParams& p) { p.reference_filter.damping_ratio = 0.0; }},
      {"controller.inversion.min_thrust_N",
       [](ControllerParams& p) { p.inversion.min_thrust_N = 0.0; }},
      {"controller.inversion.max_tilt_rad",
       [](ControllerParams& p) { p.inversion.max_tilt_rad = 1.6; }},
      {"controller.inversion.max_thrust_N",
       [](ControllerParams& p) { p.inversion.max_thrust_N = 0.4; }},
  };
  for (const auto& [field, spoil] : cases) {
    ControllerParams params;
    spoil(params);
    try {
      params.validate();
      ADD_FAILURE() << field << " accepted";
    } catch (const check::ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace aerowrench::control
