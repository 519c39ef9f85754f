#include "runtime/faults/rotor_thrust_loss.hpp"

#include <gtest/gtest.h>

namespace aerowrench::runtime {
namespace {

TEST(RotorThrustLoss, ItsRotorKeepsTheRemainingFractionOverTheWindowOnly) {
  RotorThrustLoss f;
  f.rotor = 2;
  f.remaining_fraction = 0.25;
  f.start_s = 1.0;
  f.end_s = 2.0;
  const std::unique_ptr<FaultEffect> effect = f.start(FaultRun{});
  EXPECT_TRUE(effect->acts_on_rotors());
  EXPECT_FALSE(effect->acts_on_servos());
  EXPECT_EQ(effect->rotor_efficiency(1.5, 1), 0.25);  // rotor 2 is index 1
  EXPECT_EQ(effect->rotor_efficiency(1.5, 0), 1.0);
  EXPECT_EQ(effect->rotor_efficiency(1.0 - 1e-9, 1), 0.25);  // from start_s − 1 ns
  EXPECT_EQ(effect->rotor_efficiency(0.99, 1), 1.0);
  EXPECT_EQ(effect->rotor_efficiency(2.0 - 1e-9, 1), 1.0);  // until end_s − 1 ns
}

TEST(RotorThrustLoss, ARotorBeyondTheVehiclesIsAnErrorNamingTheVehicleFile) {
  RotorThrustLoss f;
  f.rotor = 5;
  f.remaining_fraction = 0.5;
  EXPECT_NO_THROW(f.validate("faults[1]"));
  try {
    f.check_vehicle(FaultVehicle{4, {}, "quad.yaml"}, "faults[1]");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "faults[1].rotor = 5: expected 1..4 (the rotors of quad.yaml)");
  }
  f.rotor = 4;
  EXPECT_NO_THROW(f.check_vehicle(FaultVehicle{4, {}, "quad.yaml"}, "faults[1]"));
  EXPECT_EQ(f.target(), "rotor 4");
  EXPECT_EQ(f.kind(), "rotor_thrust_loss");
}

}  // namespace
}  // namespace aerowrench::runtime
