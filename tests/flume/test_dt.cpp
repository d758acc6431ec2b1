// Time-step control: a fixed dt above a term's stability limit is refused, with the limit in the
// message; the adaptive dt starts at dt_initial, grows by at most dt_growth, and keeps the
// Courant number, computed here from the face velocities, apertures and cell sizes, at or below the
// case's cfl (measured: exactly cfl, 0.5 to all printed digits, on the steps the Courant limit sets;
// bound cfl (1 + 1e-12), and equality to 1e-12 on those steps; a scan that halved the y-faces'
// Courant number let 0.57-0.61 through).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <utility>
#include <vector>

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

namespace {
// The Courant number of a step from the face velocities the step starts from (the ones the VOF
// sweep moves F with), the face apertures and the cell sizes: on every open face, the area the
// face's flux |u| A h dt sweeps out, over the open area Vc dx dy of the smaller adjacent cell:
// |u| A dt / (Vc dx) along x, |v| A dt / (Vc dy) along y. A cut cell's open fraction counts at
// 0.2 at least (README, "Known limits": the limit floors it so that a sliver does not stop the run).
// Two maxima: over the faces with water on a side, and over the faces between two cells of air
// (F < 1e-6 on both sides, from the F the step starts from), which flume.time.cfl_air holds.
struct StepCourant {
  double water = 0, air = 0;
};
StepCourant courant_of_step(const Flume& fl, const std::vector<double>& u, const std::vector<double>& v,
                            const std::vector<double>& F, double dt) {
  const Grid& g = fl.grid();
  const Apertures& ap = fl.apertures();
  auto open = [&](int i, int j) { return std::max(ap.Vc[g.c(i, j)], 0.2); };
  StepCourant co;
  auto face = [&](double speed, double A, std::initializer_list<std::pair<int, double>> sides) {
    bool air = true;
    double c = 0;
    for (auto [cell, h] : sides) {
      if (cell < 0) continue;
      air = air && F[std::size_t(cell)] < 1e-6;
      c = std::max(c, speed * A * dt / (open(cell % g.nx, cell / g.nx) * h));
    }
    (air ? co.air : co.water) = std::max(air ? co.air : co.water, c);
  };
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i <= g.nx; ++i) {
      const int f = g.fx(i, j);
      if (ap.Ax[f] == 0) continue;
      face(std::abs(u[f]), ap.Ax[f],
           {{i > 0 ? g.c(i - 1, j) : -1, i > 0 ? g.dx[i - 1] : 0.0},
            {i < g.nx ? g.c(i, j) : -1, i < g.nx ? g.dx[i] : 0.0}});
    }
  for (int j = 0; j <= g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const int f = g.fy(i, j);
      if (ap.Ay[f] == 0) continue;
      face(std::abs(v[f]), ap.Ay[f],
           {{j > 0 ? g.c(i, j - 1) : -1, j > 0 ? g.dy[j - 1] : 0.0},
            {j < g.ny ? g.c(i, j) : -1, j < g.ny ? g.dy[j] : 0.0}});
    }
  return co;
}

// Runs `steps` steps of a case and checks every step's Courant numbers, computed from the
// velocities before the step, against the case's cfl (faces with water) and cfl_air (faces
// between two cells of air); on the steps the Courant limit set, one of the two must equal its
// limit (the step as long as allowed). Returns the number of those steps; `air_set` counts the
// ones the air faces set.
int check_courant(const Config& cfg, int steps, int* air_set = nullptr) {
  Flume fl(cfg);
  const Flume& cf = fl;  // read through the const accessors: they leave the solver's state alone
  const double cfl = cfg.numerics.cfl, cfl_air = cfg.numerics.cfl_air;
  int limited = 0, by_air = 0;
  double largest = 0, largest_air = 0;
  for (int n = 0; n < steps; ++n) {
    const std::vector<double> u = cf.fields().u, v = cf.fields().v, F = cf.fields().F;
    fl.step();
    const StepLog& s = cf.last();
    const StepCourant co = courant_of_step(cf, u, v, F, s.dt);
    largest = std::max(largest, co.water);
    largest_air = std::max(largest_air, co.air);
    EXPECT_LE(co.water, cfl * (1 + 1e-12)) << "step " << s.step << ", t = " << s.t;
    EXPECT_LE(co.air, cfl_air * (1 + 1e-12)) << "step " << s.step << ", t = " << s.t;
    if (cf.limit_names()[std::size_t(s.limit)] == "cfl") {
      ++limited;
      const bool air = co.air / cfl_air > co.water / cfl;
      by_air += air;
      EXPECT_NEAR(std::max(co.water / cfl, co.air / cfl_air), 1.0, 1e-12)
          << "step " << s.step << ": the Courant limit set dt";
    }
  }
  std::printf(
      "%d steps to t = %.4f s: largest Courant number %.15f with water (cfl %.3g), %.15f in air (cfl_air "
      "%.3g), %d steps set by the Courant limit, %d of them by air faces\n",
      steps, cf.time(), largest, cfl, largest_air, cfl_air, limited, by_air);
  if (air_set) *air_set = by_air;
  return limited;
}
}  // namespace

// The dt growth cap (each step at most dt_growth times the last), the first step dt_initial.
TEST(TimeStep, AdaptiveDtStartsAtTheInitialStepAndGrowsAtMostByTheCap) {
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
    prev = s.dt;
  }
}

// The Courant number |u| A dt / (Vc dx) <= cfl, computed here from the solver's face velocities,
// apertures and cell sizes (not its log, which is the limit times dt): in the rectangular tank,
// and over the sloping bed and obstacle of dambreak_bed.toml, where faces are cut and cells open
// in part. The collapsing column reaches the limit: the test needs steps that it set.
TEST(TimeStep, CourantNumberFromTheVelocitiesStaysAtOrBelowCfl) {
  EXPECT_GT(check_courant(test::case_config("cases/verification/dambreak.toml", {"flume.grid.refine=1"}), 150), 10);
  EXPECT_GT(check_courant(test::case_config("cases/verification/dambreak_bed.toml"), 150), 10);
}

// flume.time.cfl_air: the faces between two cells of air are held to their own limit, the faces
// with water to cfl. In the dam break the air beside the falling column and above the front
// moves a little faster than the water: at cfl 0.4 and cfl_air 0.35 the air faces set 80 of the
// 258 steps the Courant limit sets (measured), the faces with water the others, each face at or
// below its own limit (at cfl 0.2 and cfl_air 0.5 the water sets them all).
TEST(TimeStep, AirFacesHaveTheirOwnCourantLimit) {
  int by_air = 0;
  const int limited =
      check_courant(test::case_config("cases/verification/dambreak.toml",
                                      {"flume.grid.refine=1", "flume.time.cfl=0.4", "flume.time.cfl_air=0.35"}),
                    300, &by_air);
  EXPECT_GT(limited, 10);
  EXPECT_GT(by_air, 10);
  EXPECT_LT(by_air, limited);  // the water set the others
}

// flume.time.dt_hold (flume.cpp, Flume::held_step): the step held at the lower envelope of its
// limits over the window. A 6 m tank against a wall (standing_wave.toml shortened, airy H 0.01 m,
// T 1.5 s), 15 s: the standing wave stands from ~7 s, and the air above it swings the Courant step
// at twice the wave's frequency. Checked: every step at or below every stability limit of its
// start (the hold only shortens steps); the hold sets steps (its name in the log); over 10-15 s the
// step's swing at 2 omega (a least-squares fit, the steps cut to land on output times left out)
// held is at most half of what it is free (measured 2.8 % against 13.6 %; in the 12 m tank 0.4
// against 17 %: README, the time step and standing waves).
TEST(TimeStep, HeldStepStaysBelowItsLimitsAndSwingsLess) {
  auto swing = [](double hold, int* held_steps) {
    Config cfg = test::case_config("cases/verification/standing_wave.toml",
                                   {"flume.grid.x=[[0.0, 6.0, 0.02]]", "flume.probe=[{x = 1.0}]"});
    cfg.numerics.dt_hold = hold;
    Flume fl(cfg);
    const Flume& cf = fl;
    std::vector<double> ts, dts;
    int by_hold = 0;
    while (cf.time() < 15.0 - 1e-9) {
      const std::vector<double> lim = cf.stability_limits();
      fl.step();
      const StepLog& s = cf.last();
      for (std::size_t k = 0; k < lim.size(); ++k)
        EXPECT_LE(s.dt, lim[k] * (1 + 1e-12)) << cf.limit_names()[k] << " at t = " << s.t;
      const std::string& by = cf.limit_names()[std::size_t(s.limit)];
      by_hold += by == "hold";
      if (s.t > 10.0 && by != "output time") ts.push_back(s.t), dts.push_back(s.dt);
    }
    // dt ~ c0 + c1 cos(2 w t) + c2 sin(2 w t): normal equations
    const double w2 = 2 * (2 * M_PI / 1.5);
    double A[3][3] = {}, b[3] = {};
    for (std::size_t k = 0; k < ts.size(); ++k) {
      const double r[3] = {1.0, std::cos(w2 * ts[k]), std::sin(w2 * ts[k])};
      for (int i = 0; i < 3; ++i) {
        b[i] += r[i] * dts[k];
        for (int j = 0; j < 3; ++j) A[i][j] += r[i] * r[j];
      }
    }
    for (int i = 0; i < 3; ++i)  // Gauss elimination (A is well conditioned over 7 periods)
      for (int r = i + 1; r < 3; ++r) {
        const double f = A[r][i] / A[i][i];
        for (int j = i; j < 3; ++j) A[r][j] -= f * A[i][j];
        b[r] -= f * b[i];
      }
    double c[3];
    for (int i = 2; i >= 0; --i) {
      c[i] = b[i];
      for (int j = i + 1; j < 3; ++j) c[i] -= A[i][j] * c[j];
      c[i] /= A[i][i];
    }
    const double rel = std::hypot(c[1], c[2]) / c[0];
    *held_steps = by_hold;
    std::printf(
        "dt_hold %.2g s: %zu steps over 10-15 s, dt mean %.5f s, swing at 2 omega %.1f %%, %d steps set by "
        "the hold\n",
        hold, ts.size(), c[0], 100 * rel, by_hold);
    return rel;
  };
  int held = 0, free_held = 0;
  const double s_held = swing(1.5, &held), s_free = swing(0.0, &free_held);
  EXPECT_GT(held, 50);
  EXPECT_EQ(free_held, 0);
  EXPECT_LT(s_held, 0.5 * s_free);
}
