// The paper's forced oscillation (section 3.2) through the coupler: the DEM's caisson prescribes
// u = 0.15 sin(2 pi t / 2) m/s ([[dem.body]] motion = "sine"), the coupler (two-way, serial, 1 ms
// windows) hands that motion to the flume, and the flume's panel force must be the one the flume
// alone computes with the same motion prescribed (flume.caisson.motion = "sine", the same 1 ms
// steps): within 1 % of the force's amplitude, the bound for the coupled forced
// oscillation. The coupled flume gets the DEM's velocity at each window's start and its last mean
// acceleration (a window behind the analytic motion by O(a' dt^2)), and nothing at t = 0: the first
// 20 ms (the first windows, growing to 1 ms) are left out. Measured: 0.12 % over 0.02-3 s
// (0.016 % RMS); with the walls' velocity held over each window instead of carried on by its
// acceleration, 0.33 % and a 19 % spike in a last window of 0.58 ms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cosim/h5.hpp"
#include "dem_cli.hpp"

namespace {

using namespace dem_cli;

const std::string kCase = kSrc + "/cases/verification/forced_oscillation_coupled.toml";

TEST(ForcedOscillationCoupled, PanelForceIsTheFlumeAlonesWithThatMotion) {
  Result r = sh(kBin + "/coupler run " + kCase + " --quiet --out " + kOut + "/coupled");
  ASSERT_EQ(r.code, 0) << r.output;
  r = sh(kBin + "/flume run " + kCase + " --quiet --out " + kOut +
         "/alone.h5 --set flume.caisson.motion=sine --set flume.caisson.u_max=0.15 --set flume.caisson.period=2.0");
  ASSERT_EQ(r.code, 0) << r.output;
  std::vector<std::uint64_t> sa, sc;
  const auto ta = cosim::h5::read(kOut + "/alone.h5", "/interface/time", nullptr);
  const auto fa = cosim::h5::read(kOut + "/alone.h5", "/interface/force", &sa);
  const auto tc = cosim::h5::read(kOut + "/coupled/flume.h5", "/interface/time", nullptr);
  const auto fc = cosim::h5::read(kOut + "/coupled/flume.h5", "/interface/force", &sc);
  ASSERT_EQ(sa.size(), 2u);
  ASSERT_EQ(sc.size(), 2u);
  ASSERT_EQ(sa[1], 3u);
  ASSERT_GT(tc.size(), 2900u);  // a row per window of about 1 ms over 3 s
  // the flume alone's force at the coupled rows' times (its rows are every step of 1 ms: linear between)
  double amp = 0, worst = 0, worst_t = 0;
  for (std::size_t k = 0; k < ta.size(); ++k) amp = std::max(amp, std::abs(fa[3 * k]));
  for (std::size_t k = 0; k < tc.size(); ++k) {
    if (tc[k] < 0.02) continue;
    const auto j = std::size_t(std::lower_bound(ta.begin(), ta.end(), tc[k]) - ta.begin());
    ASSERT_LT(j, ta.size());
    double f = fa[3 * j];
    if (j > 0 && ta[j] > tc[k]) {
      const double w = (tc[k] - ta[j - 1]) / (ta[j] - ta[j - 1]);
      f = (1 - w) * fa[3 * (j - 1)] + w * fa[3 * j];
    }
    if (std::abs(fc[3 * k] - f) > worst) worst = std::abs(fc[3 * k] - f), worst_t = tc[k];
  }
  // the walls' motion radiates: the inertia and wave-making force is about 150 N/m (the paper's Fig. 6)
  EXPECT_GT(amp, 100.0);
  EXPECT_LT(worst, 0.01 * amp) << "largest difference " << worst << " N/m at t = " << worst_t << " s, amplitude " << amp
                               << " N/m";
}

}  // namespace
