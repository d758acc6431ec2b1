// Case files -> flume::Config: the committed verification cases load, and bad input names its key.
#include <gtest/gtest.h>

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
