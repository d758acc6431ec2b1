// Case files -> flume::Config: the committed verification cases load, and bad input names its key.
#include <gtest/gtest.h>

#include <cmath>

#include "cosim/errors.hpp"
#include "scenes.hpp"

using namespace flume;

TEST(FlumeCase, DamBreakCaseLoads) {
  const Config c = test::case_config("cases/verification/dambreak.toml");
  EXPECT_EQ(c.grid.refine, 2);
  ASSERT_EQ(c.water_init.boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(c.water_init.boxes[0][1], 0.146);
  EXPECT_EQ(c.boundary[kTop], BoundaryKind::NoSlip);
  EXPECT_DOUBLE_EQ(c.numerics.cfl, 0.5);
  const Grid g = make_grid(c.grid);
  EXPECT_EQ(g.nx, 128);
  EXPECT_EQ(g.ny, 64);
}

TEST(FlumeCase, BadGridBlockNamesTheKey) {
  try {
    test::case_config("cases/verification/dambreak.toml", {"flume.grid.x=[[0.0, 0.9344, 0.03]]"});
    FAIL();
  } catch (const cosim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("flume.grid.x"), std::string::npos) << e.what();
  }
}

TEST(FlumeCase, CflAboveOneHalfIsRefused) {
  EXPECT_THROW(test::case_config("cases/verification/dambreak.toml", {"flume.time.cfl=0.8"}), cosim::InputError);
}

// A damping zone given in wavelengths: x0 = x1 - n L on the right, x1 + n L on the left, L the
// linear wavelength of [flume.wave]'s period at the depth at x1. Reference: Newton on the
// dispersion relation omega^2 = g k tanh(kh) here (T 1.5 s, h 0.4 m: L = 2.6157 m, kh 0.961,
// as REFERENCES.md 2.1 gives the peers' wave).
TEST(FlumeCase, DampingZoneInWavelengths) {
  const double T = 1.5, h = 0.4, g = 9.81, w = 2 * M_PI / T;
  double k = w * w / g;
  for (int it = 0; it < 50; ++it) {
    const double f = g * k * std::tanh(k * h) - w * w;
    const double df = g * std::tanh(k * h) + g * k * h / std::pow(std::cosh(k * h), 2);
    k -= f / df;
  }
  const double L = 2 * M_PI / k;
  EXPECT_NEAR(L, 2.6157, 5e-4);
  const Config c = test::case_config("cases/verification/regular_waves.toml",
                                     {"flume.damping=[{x1 = 9.0, wavelengths = 1.5}, {x1 = 0.0, wavelengths = 0.5}]"});
  ASSERT_EQ(c.damping.size(), 2u);
  EXPECT_NEAR(c.damping[0].x0, 9.0 - 1.5 * L, 1e-9);
  EXPECT_NEAR(c.damping[1].x0, 0.5 * L, 1e-9);
  EXPECT_DOUBLE_EQ(c.damping[0].strength, 10.0);
}
