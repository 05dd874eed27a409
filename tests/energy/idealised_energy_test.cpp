#include "energy/idealised_energy.hpp"

#include <gtest/gtest.h>

namespace firetrack::energy {
namespace {

TEST(IdealisedEnergyTest, ClassifiesStepsAsInTableOne) {
  const IdealisedEnergyParams p;
  EXPECT_EQ(StepEnergy_j(p, core::Vec3(0, 0, 0)), 138.24);
  EXPECT_EQ(StepEnergy_j(p, core::Vec3(0.0009, 0.0, 0.0009)), 138.24);  // below 1 mm
  EXPECT_EQ(StepEnergy_j(p, core::Vec3(3, 4, 0)), 109.44);
  EXPECT_EQ(StepEnergy_j(p, core::Vec3(3, 4, 0.002)), 164.16);          // altitude wins
  EXPECT_EQ(StepEnergy_j(p, core::Vec3(0, 0, -2)), 164.16);
}

}  // namespace
}  // namespace firetrack::energy
