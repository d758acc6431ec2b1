// The explicit schemes' instability watch (coupler/relaxation.hpp, GrowthWatch) fed with caisson
// velocities window by window: the fast runaway (x1.3 and more a window) is test_implicit's; here
// the slow one, which the paper's breaking crest showed under the serial scheme without sideways
// added mass (x1.07 a window, the flume force from 1.4e4 to 1.3e11 N/m in 0.05 s), against the
// pushes a caisson really feels, which must pass: the onset of sliding (an acceleration rising
// linearly from zero, or as t^2), an impact that rises steeply for 15 windows and decays, and
// the packed mound's jitter. Windows of 2 ms, g = 9.81 m/s^2, the watch's default 6 windows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <random>
#include <string>

#include "relaxation.hpp"

using namespace coupler;

namespace {

constexpr double kDt = 0.002, kG = 9.81, kL = 0.4;

/// Feeds `windows` windows whose velocity change along x is change(k) (m/s, window k = 1, 2, ...);
/// returns the window of the finding (0: none) and the finding.
std::pair<int, std::string> watch(int windows, const std::function<double(int)>& change) {
  GrowthWatch w(6, kL, kG);
  Motion u{0, 0, 0};
  for (int k = 1; k <= windows; ++k) {
    u[0] += change(k);
    if (const auto f = w.feed(k * kDt, kDt, u)) return {k, *f};
  }
  return {0, ""};
}

}  // namespace

TEST(GrowthWatch, ASlowSteadyRunawayIsStopped) {
  // x1.07 a window from a change of 0.02 g dt: counted once above 0.1 g dt (window 25), then
  // 24 windows of growth in a row
  const auto [at, finding] = watch(400, [](int k) { return 0.02 * kG * kDt * std::pow(1.07, k); });
  std::printf("x1.07 a window: stopped at window %d: %s\n", at, finding.c_str());
  ASSERT_GT(at, 0) << "the slow runaway was not stopped";
  EXPECT_LE(at, 25 + 24 + 2);
  EXPECT_NE(finding.find("x1.07 a window, in 24 windows in a row"), std::string::npos) << finding;
}

TEST(GrowthWatch, TheOnsetOfSlidingIsNotARunaway) {
  // the caisson's acceleration rising from zero to 3 g over 0.6 s, linearly and as t^2: its change
  // per window grows by x1.05 and more over many windows at the start, but not at a steady rate
  const int n = 300;
  const auto linear = watch(n, [&](int k) { return 3 * kG * (double(k) / n) * kDt; });
  const auto square = watch(n, [&](int k) { return 3 * kG * std::pow(double(k) / n, 2) * kDt; });
  const auto cube = watch(n, [&](int k) { return 3 * kG * std::pow(double(k) / n, 3) * kDt; });
  // and a push that steps from 0.05 g to 0.1 g in the 10th window and grows as t^2 from there
  // (1.8 g at the 42nd, held from there): x1.05 and more for 32 windows in a row, let pass by the
  // steady test alone (the second half of its run grows 0.37 to 0.41 as much as the first, in
  // logarithms). From zero, as t^2 from 0.001 g, it would trip the x1.3 watch at its 8th window.
  const auto early =
      watch(n, [&](int k) { return k < 10 ? 0.05 * kG * kDt : 0.1 * kG * std::pow(std::min(k, 42) / 10.0, 2) * kDt; });
  EXPECT_EQ(early.first, 0) << early.second;
  EXPECT_EQ(linear.first, 0) << linear.second;
  EXPECT_EQ(square.first, 0) << square.second;
  EXPECT_EQ(cube.first, 0) << cube.second;
}

TEST(GrowthWatch, AnImpactIsNotARunaway) {
  // x1.25 a window for 15 windows (a breaking crest's push: 0.1 g dt to 2.8 g dt; x1.3 and more
  // is the fast watch's), then a decay
  const auto [at, finding] = watch(200, [](int k) {
    const double peak = 0.1 * kG * kDt * std::pow(1.25, 15);
    return k <= 15 ? 0.1 * kG * kDt * std::pow(1.25, k) : peak * std::exp(-(k - 15) / 5.0);
  });
  EXPECT_EQ(at, 0) << finding;
}

TEST(GrowthWatch, TheMoundsJitterIsNotARunaway) {
  // the packed mound's stones: changes of 7e-7 to 7.6e-6 m/s a 2 ms window (measured), random sign
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(7e-7, 7.6e-6);
  std::bernoulli_distribution sign(0.5);
  const auto [at, finding] = watch(5000, [&](int) { return (sign(rng) ? 1 : -1) * U(rng); });
  EXPECT_EQ(at, 0) << finding;
}
