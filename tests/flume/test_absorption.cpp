// Active absorption at the generator (cases/verification/wave_absorption.toml): Stokes II waves,
// H 0.08 m, T 1.5 s on h 0.4 m, against a fully reflecting wall 9 m away, no damping zone.
// With absorption the generator lets the reflected waves out, so the right-going wave at the
// gauges stays near the target: its height, split from the left-going one by least squares over
// the gauges 3.01, 3.27, 3.71 m (Mansard & Funke 1980) in the steady window 14-20 s, within 3 % of
// H (the broadband filter reflects up to 4.6 % over kh 0.5-2 in linear theory, flume/waves/
// absorption.hpp: here kh = 0.96; measured directly 4.5 %, test flume_paddle_reflection);
// measured -1.3 % with the case's step held over a period (flume.time.dt_hold = 1.5 s; +1.4 %
// with the step following its limits, which swing with the standing wave's phase and pump it:
// README, the time step and standing waves). This bounds the reflection from below only (the
// re-reflection's phase is unknown), and the split in this steep near-standing wave is biased (the
// left-going wave 5 % above the right-going one with the step held, 11 % without; README): the
// reflection itself is flume_paddle_reflection's. Without absorption the same tank re-reflects and
// resonates: the right-going height comes out 1.39 times the target (0.111 m), which the test
// checks too (above 1.1 H): the absorber is what makes the difference. The surface at the first
// gauge stays bounded: the largest |eta| below 1.5 H (a standing wave's antinode reaches H plus its
// second harmonic; measured 0.091 m = 1.14 H, and 0.111 m = 1.39 H without absorption).
// The piston the same way (flume.boundary.left = "piston", H 0.02 m: H/h 0.05, a first-order
// paddle's limit), its target the progressive wave of Biesel's height in phase with the paddle's
// velocity and the evanescent modes' elevation at the paddle (flume/boundary_piston.cpp): the
// right-going height within 3 % of H (measured -2.5 %); without absorption +42 %
// (the test: above 1.2 H).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gauge_record.hpp"

namespace {

using namespace flume;

constexpr double kH = 0.08, kT = 1.5, kDepth = 0.4;

std::pair<double, double> run(const std::string& absorption, double& eta_max, std::vector<std::string> more = {}) {
  const std::string file = "cases/verification/wave_absorption.toml";
  more.push_back("flume.wave.absorption=" + absorption);
  Flume fl(test::case_config(file, more));
  const test::GaugeRecord r = test::record_gauges(fl, 20.0, test::probe_positions(file), kDepth, 0.5, [] {});
  eta_max = 0;
  for (double e : r.eta[0]) eta_max = std::max(eta_max, std::abs(e));
  return test::split(r, {1, 2, 3}, kT, kDepth, 14.0, 20.0);
}

TEST(Absorption, GeneratorLetsTheWallsWavesOut) {
  double eta_max = 0;
  const auto [Hi, Hr] = run("broadband", eta_max);
  std::printf("broadband absorption: right-going H %.5f m (%+.2f %%), left-going %.5f m, max |eta| at 1.01 m %.4f m\n",
              Hi, 100 * (Hi / kH - 1), Hr, eta_max);
  EXPECT_NEAR(Hi, kH, 0.03 * kH);
  EXPECT_LT(eta_max, 1.5 * kH);
  double eta_none = 0;
  const auto [Hi0, Hr0] = run("none", eta_none);
  std::printf("no absorption:        right-going H %.5f m (%+.2f %%), left-going %.5f m, max |eta| at 1.01 m %.4f m\n",
              Hi0, 100 * (Hi0 / kH - 1), Hr0, eta_none);
  EXPECT_GT(Hi0, 1.1 * kH);  // the tank resonates without it
}

TEST(Absorption, PistonLetsTheWallsWavesOut) {
  constexpr double H = 0.02;
  const std::vector<std::string> piston = {"flume.boundary.left=piston", "flume.wave.height=0.02"};
  double eta_max = 0;
  const auto [Hi, Hr] = run("broadband", eta_max, piston);
  std::printf("piston, broadband absorption: right-going H %.5f m (%+.2f %%), left-going %.5f m\n", Hi,
              100 * (Hi / H - 1), Hr);
  EXPECT_NEAR(Hi, H, 0.03 * H);
  const auto [Hi0, Hr0] = run("none", eta_max, piston);
  std::printf("piston, no absorption:        right-going H %.5f m (%+.2f %%), left-going %.5f m\n", Hi0,
              100 * (Hi0 / H - 1), Hr0);
  EXPECT_GT(Hi0, 1.2 * H);
}

}  // namespace
