// Time-step control: a fixed dt above a term's stability limit is refused, with the limit in the
// message; the adaptive dt starts at dt_initial, grows by at most dt_growth, and keeps the
// Courant number at or below the case's cfl.
#include <gtest/gtest.h>

#include "cosim/errors.hpp"
#include "scenes.hpp"

using namespace flume;

TEST(TimeStep, FixedDtAboveGravityWaveLimitIsRefused) {
  Config cfg = test::case_config("cases/verification/dambreak.toml", {"flume.grid.refine=1"});
  cfg.numerics.dt_fixed = 0.05;  // the gravity-wave limit at dx = 0.0146 m is 0.022 s
  try {
    Flume fl(cfg);
    FAIL() << "accepted";
  } catch (const cosim::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("gravity waves"), std::string::npos) << m;
    EXPECT_NE(m.find("0.02"), std::string::npos) << m;
  }
}

TEST(TimeStep, FixedDtAboveCflIsRefusedWhenTheFlowGetsFast) {
  Config cfg = test::case_config("cases/verification/dambreak.toml", {"flume.grid.refine=1"});
  cfg.numerics.dt_fixed = 0.01;  // fine at rest, above the CFL limit once the column collapses
  Flume fl(cfg);
  try {
    for (int n = 0; n < 100; ++n) fl.step();
    FAIL() << "ran on";
  } catch (const cosim::RunError& e) {
    EXPECT_NE(std::string(e.what()).find("cfl"), std::string::npos) << e.what();
  }
}

TEST(TimeStep, AdaptiveDtGrowsAtMostByTheCapAndKeepsTheCourantNumber) {
  Config cfg = test::case_config("cases/verification/dambreak.toml", {"flume.grid.refine=1"});
  Flume fl(cfg);
  double prev = 0;
  for (int n = 0; n < 150; ++n) {
    fl.step();
    const StepLog& s = fl.last();
    if (n == 0) {
      EXPECT_DOUBLE_EQ(s.dt, cfg.numerics.dt_initial);
    }
    if (n > 0) {
      EXPECT_LE(s.dt, cfg.numerics.dt_growth * prev * (1 + 1e-12));
    }
    EXPECT_LE(s.max_courant, cfg.numerics.cfl * (1 + 1e-9));
    prev = s.dt;
  }
}
