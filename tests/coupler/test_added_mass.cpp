// The start-up estimate of the caisson's horizontal added mass (coupler/added_mass.hpp) against
// REFERENCES.md 4.2: M_a = 28 zeta(3) / pi^3 rho h'^2 per metre, h' the wetted height of the
// faces, for the shipped cases' geometry.
#include "added_mass.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace {

const std::string kCases = std::string(COSIM_SOURCE_DIR) + "/cases/";

std::optional<coupler::AddedMass> estimate(const std::string& file, const std::vector<std::string>& sets = {}) {
  return coupler::estimate_added_mass(cosim::load_case(kCases + file, sets));
}

}  // namespace

// The coefficient: 2 faces x (16 / pi^3) sum (2m - 1)^-3 = 28 zeta(3) / pi^3 (REFERENCES.md 4.2,
// 1.08551); the series summed here to 1e-12.
TEST(AddedMass, CoefficientIsTwiceTheImpulsiveWallSum) {
  double sum = 0;
  for (int m = 1; m < 200000; ++m) sum += std::pow(2.0 * m - 1, -3);
  const double c = 2 * 16 / std::pow(std::numbers::pi, 3) * sum;
  std::printf("2 (16 / pi^3) sum (2m - 1)^-3 = %.8f, the code's %.4f\n", c, coupler::kAddedMassCoefficient);
  EXPECT_NEAR(coupler::kAddedMassCoefficient, c, 5e-5);  // the four digits REFERENCES gives
}

// The small coupled case: caisson base 0.1 m, still level 0.4 m, h' = 0.3 m: M_a = 97.7 kg/m
// (REFERENCES.md 4.2 gives 97.7 kg/m for the paper's h' = 0.3 m), m = 280 kg/m: 0.349.
TEST(AddedMass, SmallCoupledCaisson) {
  const auto a = estimate("verification/coupled_caisson.toml");
  ASSERT_TRUE(a);
  EXPECT_DOUBLE_EQ(a->wet_height, 0.3);
  EXPECT_NEAR(a->added, 97.7, 0.05);
  EXPECT_DOUBLE_EQ(a->mass, 280.0);
  EXPECT_NEAR(a->ratio(), 97.7 / 280, 2e-4);
  const std::string line = coupler::describe(*a, "parallel", 0.0);
  EXPECT_NE(line.find("M_a / m = 0.349, below 1"), std::string::npos) << line;
  // the light caisson of the stability suite: 50 kg/m, 1.95, above 1, the threshold (M_a - m) / 2
  const auto l = estimate("stability/light_caisson.toml");
  ASSERT_TRUE(l);
  EXPECT_NEAR(l->ratio(), 97.695 / 50, 1e-3);
  const std::string light = coupler::describe(*l, "parallel", 0.0);
  EXPECT_NE(light.find("M_a / m = 1.95, above 1"), std::string::npos) << light;
  EXPECT_NE(light.find("(M_a - m) / 2 = 23.8 kg/m"), std::string::npos) << light;
  EXPECT_NE(coupler::describe(*l, "implicit", 0.0).find("not limited"), std::string::npos);
}

// The mass is per dem.thickness; a caisson under water is wet to its top; a dry caisson, a case
// without a caisson or without a DEM gives no estimate.
TEST(AddedMass, ThicknessSubmergedAndNone) {
  const auto wide = estimate("verification/coupled_caisson.toml", {"dem.thickness=2.0"});
  ASSERT_TRUE(wide);
  EXPECT_DOUBLE_EQ(wide->mass, 140.0);
  const auto deep = estimate("verification/coupled_caisson.toml", {"flume.still_level=0.7"});
  ASSERT_TRUE(deep);
  EXPECT_DOUBLE_EQ(deep->wet_height, 0.4);  // the caisson's 0.1-0.5 m, all of it under water
  EXPECT_FALSE(estimate("verification/coupled_caisson.toml", {"flume.still_level=0.05"}));
  EXPECT_FALSE(estimate("verification/hydrostatic.toml"));
  EXPECT_FALSE(estimate("verification/sliding_block.toml"));
}
