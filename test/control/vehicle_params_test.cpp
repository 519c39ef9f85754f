// Tests of VehicleParams::validate: every rejection names the field and the offending value.

#include "control/vehicle_params.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>
#include <string>

#include "check/parameter_check.hpp"

namespace aerowrench::control {
namespace {

// Runs validate() and returns the check::ParameterError message, or "" if it did not throw.
std::string rejection_of(const VehicleParams& params, std::string_view prefix = "vehicle") {
  try {
    params.validate(prefix);
  } catch (const check::ParameterError& error) {
    return error.what();
  }
  return "";
}

testing::AssertionResult contains(const std::string& message, std::string_view expected) {
  if (message.find(expected) != std::string::npos) return testing::AssertionSuccess();
  return testing::AssertionFailure()
         << "\"" << message << "\" does not contain \"" << expected << "\"";
}

TEST(VehicleParams, PaperDefaultsAreValid) {
  const VehicleParams defaults;
  EXPECT_EQ(rejection_of(defaults), "");
  EXPECT_DOUBLE_EQ(defaults.mass_kg, 1.2);
  EXPECT_DOUBLE_EQ(defaults.inertia_body_kgm2(0, 0), 3.4e-3);
  EXPECT_DOUBLE_EQ(defaults.inertia_body_kgm2(2, 2), 4.7e-3);
}

TEST(VehicleParams, GeneralSymmetricInertiaIsValid) {
  VehicleParams params;
  const Mat3 axes = Eigen::AngleAxisd(0.4, Vec3(1.0, -1.0, 2.0).normalized()).toRotationMatrix();
  params.inertia_body_kgm2 = axes * Vec3(3.0e-3, 4.0e-3, 6.5e-3).asDiagonal() * axes.transpose();
  EXPECT_EQ(rejection_of(params), "");
}

TEST(VehicleParams, RejectsNegativeMassNamingFieldAndValue) {
  VehicleParams params;
  params.mass_kg = -1.5;
  const std::string message = rejection_of(params);
  EXPECT_TRUE(contains(message, "vehicle.mass_kg"));
  EXPECT_TRUE(contains(message, "-1.5"));
  EXPECT_TRUE(contains(message, "> 0"));
}

TEST(VehicleParams, UsesTheGivenPrefix) {
  VehicleParams params;
  params.mass_kg = 0.0;
  EXPECT_TRUE(contains(rejection_of(params, "scenario.nominal"), "scenario.nominal.mass_kg = 0"));
}

TEST(VehicleParams, RejectsNotANumber) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  VehicleParams params;
  params.thrust_coeff_Ns2 = nan;
  const std::string message = rejection_of(params);
  EXPECT_TRUE(contains(message, "vehicle.thrust_coeff_Ns2"));
  EXPECT_TRUE(contains(message, "nan"));

  VehicleParams inertia_nan;
  inertia_nan.inertia_body_kgm2(1, 1) = nan;
  const std::string inertia_message = rejection_of(inertia_nan);
  EXPECT_TRUE(contains(inertia_message, "vehicle.inertia_body_kgm2"));
  EXPECT_TRUE(contains(inertia_message, "nan"));
}

TEST(VehicleParams, RejectsInfiniteGravity) {
  VehicleParams params;
  params.gravity_mps2 = std::numeric_limits<double>::infinity();
  const std::string message = rejection_of(params);
  EXPECT_TRUE(contains(message, "vehicle.gravity_mps2"));
  EXPECT_TRUE(contains(message, "inf"));
}

TEST(VehicleParams, RejectsNonPositiveDefiniteInertia) {
  VehicleParams params;
  params.inertia_body_kgm2 = Vec3(3.4e-3, -3.4e-3, 4.7e-3).asDiagonal();
  const std::string message = rejection_of(params);
  EXPECT_TRUE(contains(message, "vehicle.inertia_body_kgm2 principal moments"));
  EXPECT_TRUE(contains(message, "-0.0034"));
}

TEST(VehicleParams, RejectsSingularInertia) {
  VehicleParams params;
  params.inertia_body_kgm2 = Vec3(3.4e-3, 3.4e-3, 0.0).asDiagonal();
  EXPECT_TRUE(contains(rejection_of(params), "vehicle.inertia_body_kgm2 principal moments"));
}

TEST(VehicleParams, RejectsTriangleInequalityViolation) {
  // Positive definite, but no rigid body has I_z > I_x + I_y.
  VehicleParams params;
  params.inertia_body_kgm2 = Vec3(1.0e-3, 2.0e-3, 3.5e-3).asDiagonal();
  const std::string message = rejection_of(params);
  EXPECT_TRUE(contains(message, "vehicle.inertia_body_kgm2 triangle excess"));
  EXPECT_TRUE(contains(message, "-0.0005"));
}

TEST(VehicleParams, AcceptsFlatBodyOnTheTriangleBoundary) {
  // A planar lamina has I_z = I_x + I_y exactly.
  VehicleParams params;
  params.inertia_body_kgm2 = Vec3(1.0e-3, 2.0e-3, 3.0e-3).asDiagonal();
  EXPECT_EQ(rejection_of(params), "");
}

TEST(VehicleParams, RejectsAsymmetricInertia) {
  VehicleParams params;
  params.inertia_body_kgm2(0, 1) = 1.0e-4;
  EXPECT_TRUE(contains(rejection_of(params), "vehicle.inertia_body_kgm2 asymmetry"));
}

TEST(VehicleParams, RejectsNonPositiveRotorConstants) {
  VehicleParams params;
  params.arm_length_m = -0.21;
  EXPECT_TRUE(contains(rejection_of(params), "vehicle.arm_length_m = -0.21"));
  params = VehicleParams{};
  params.drag_coeff_Nms2 = 0.0;
  EXPECT_TRUE(contains(rejection_of(params), "vehicle.drag_coeff_Nms2 = 0"));
}

}  // namespace
}  // namespace aerowrench::control
