// The caisson on the rigid mound (cases/verification/sliding_block.toml) under prescribed
// horizontal forces, against the Coulomb sliding block integrated here, independently of the
// DEM (REFERENCES 4.3; Newmark 1965, Geotechnique 15(2)): m x'' = P(t) - R sign(x'), sticking
// while |P| <= R, R = mu W, m = W/g (no water, no added mass). The DEM caisson is free to rotate;
// its springs are Table 1 x10^4, so the elastic head start is below 0.1 % of the slide.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "cosim/h5.hpp"
#include "coulomb_block.hpp"
#include "dem_cli.hpp"

namespace {

using namespace dem_cli;

constexpr double kMass = 280.0, kG = 9.81, kMu = 0.5, kR = kMu * kMass * kG;  // the case's caisson
constexpr double kDt = 2e-5;                                                  // the case's dem.dt

/// A piecewise-linear force history P(t) (N), zero outside its table: the case's force_history.
struct History {
  std::vector<double> t, P;
  double at(double time) const {
    if (t.empty() || time < t.front() || time > t.back()) return 0.0;
    const auto k = std::size_t(std::upper_bound(t.begin(), t.end(), time) - t.begin());
    if (k >= t.size()) return P.back();
    const double w = (time - t[k - 1]) / (t[k] - t[k - 1]);
    return (1 - w) * P[k - 1] + w * P[k];
  }
  /// As the case's key: [[t, Fx, 0, 0], ...].
  std::string toml() const {
    std::string s = "[";
    for (std::size_t k = 0; k < t.size(); ++k) s += (k ? ", [" : "[") + fmt(t[k]) + ", " + fmt(P[k]) + ", 0, 0]";
    return s + "]";
  }
  static std::string fmt(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    std::string s = b;
    return s.find_first_of(".e") == std::string::npos ? s + ".0" : s;
  }
};

/// The Coulomb block under h with the constant resistance R = mu W.
dem_test::BlockPath coulomb_block(const History& h, double t_end) {
  return dem_test::coulomb_block([&](double t) { return h.at(t); }, [](double) { return kR; }, kMass, h.t.front(),
                                 t_end);
}

struct Record {
  std::vector<double> t, x, y, theta, fx, fy, m;
};

Record run_block(const std::string& out, const History& h, double end_time = 1.5) {
  const Result r = sh(
      dem_run("sliding_block.toml", out,
              "--set run.end_time=" + History::fmt(end_time) + " --set 'dem.body[0].force_history=" + h.toml() + "'"));
  EXPECT_EQ(r.code, 0) << r.output;
  Record run;
  const std::string f = kOut + "/" + out;
  run.t = cosim::h5::read(f, "/caisson/time", nullptr);
  const auto pos = cosim::h5::read(f, "/caisson/position", nullptr);
  const auto force = cosim::h5::read(f, "/caisson/force", nullptr);
  for (std::size_t k = 0; k < run.t.size(); ++k) {
    run.x.push_back(pos[3 * k]), run.y.push_back(pos[3 * k + 1]), run.theta.push_back(pos[3 * k + 2]);
    run.fx.push_back(force[3 * k]), run.fy.push_back(force[3 * k + 1]), run.m.push_back(force[3 * k + 2]);
  }
  return run;
}

/// The slide: the displacement at the end minus the one when the force starts (the settling).
double slide(const Record& r, double t0) {
  const auto k = std::size_t(std::lower_bound(r.t.begin(), r.t.end(), t0 - 1e-9) - r.t.begin());
  return r.x.back() - r.x[k];
}

/// /caisson is written every 1 ms and its force is the force applied: a row at t holds the
/// force of the step that ended at t, P(t - dt), to round-off; no vertical force, no moment.
void check_force_rows(const Record& r, const History& h) {
  ASSERT_GT(r.t.size(), 1000u);
  for (std::size_t k = 1; k < r.t.size(); ++k) {
    EXPECT_LE(r.t[k] - r.t[k - 1], 1e-3 + 1e-12);
    EXPECT_NEAR(r.fx[k], h.at(r.t[k] - kDt), 1e-9 * kR) << "row " << k;
    EXPECT_EQ(r.fy[k], 0.0);
    EXPECT_EQ(r.m[k], 0.0);
  }
}

History triangle(double t0, double peak, double tau) { return {{t0, t0 + 0.5 * tau, t0 + tau}, {0.0, peak, 0.0}}; }

// The case's triangular pulse: closed form 0.06828 m (REFERENCES 4.3, r = 0.6867); the block here
// 0.06828 m. Measured: DEM +1.1e-4 of it (elastic head start and the mound's tilt); bound 0.5 %.
TEST(SlidingBlock, TriangularPulseSlidesAsTheCoulombBlock) {
  const History h = triangle(0.3, 2000.0, 0.8);
  const Record r = run_block("tri/dem.h5", h);
  const dem_test::BlockPath b = coulomb_block(h, r.t.back());
  const double A = 2000.0 / kMass, q = 1 - kR / 2000.0;
  const double closed = (1 + std::numbers::sqrt2) * (1 + std::numbers::sqrt2) * q * q * q * A * 0.64 / 12;
  const double s = slide(r, 0.3);
  std::printf("triangle: DEM %.6f m, Coulomb block %.6f m, closed form %.6f m, DEM %+.2e\n", s, b.final_x, closed,
              s / b.final_x - 1);
  EXPECT_NEAR(b.final_x, closed, 1e-5 * closed);  // the integration here against the closed form
  EXPECT_NEAR(s, b.final_x, 5e-3 * b.final_x);
  check_force_rows(r, h);
  check_layout("tri/dem.h5");
}

// A sine train at T = 0.5 s, push 2000 N and pull 1600 N (both above R: the block slides
// shoreward and back), three periods ending at zero force. Measured: final 0.054072 m against
// 0.054057 m (+2.7e-4), largest excursion +3.3e-4; bound 0.5 % of each.
TEST(SlidingBlock, SineTrainSlidesAsTheCoulombBlock) {
  History h;
  const double t0 = 0.2, T = 0.5;
  const int per_half = 50;
  for (int k = 0; k <= 6 * per_half; ++k) {
    const double phase = std::numbers::pi * k / per_half, s = std::sin(phase);
    h.t.push_back(t0 + 0.5 * T * k / per_half);
    h.P.push_back(k % per_half == 0 ? 0.0 : (s > 0 ? 2000.0 : 1600.0) * s);
  }
  const Record r = run_block("sine/dem.h5", h, 2.0);
  const dem_test::BlockPath b = coulomb_block(h, r.t.back());
  const double s = slide(r, t0);
  double dem_max = -1e9;
  for (double x : r.x) dem_max = std::max(dem_max, x);
  std::printf("sine train: DEM %.6f m (largest %.6f), Coulomb block %.6f m (largest %.6f): %+.2e, %+.2e\n", s, dem_max,
              b.final_x, b.max_x, s / b.final_x - 1, dem_max / b.max_x - 1);
  EXPECT_GT(b.final_x, 0.01);
  EXPECT_NEAR(s, b.final_x, 5e-3 * b.final_x);
  EXPECT_NEAR(dem_max, b.max_x, 5e-3 * b.max_x);
  check_force_rows(r, h);
}

// Below the friction threshold (peak 0.95 R) the Coulomb block does not move; the DEM caisson
// moves only elastically and comes back: measured 4.9e-7 m at most, 1.5e-7 m at the end; bounds
// 1e-5 m and 1e-6 m (the slide above is 0.068 m).
TEST(SlidingBlock, NoSlidingBelowTheFrictionThreshold) {
  const History h = triangle(0.3, 0.95 * kR, 0.8);
  const Record r = run_block("stick/dem.h5", h);
  EXPECT_EQ(coulomb_block(h, r.t.back()).max_x, 0.0);
  double worst = 0;
  const auto k0 = std::size_t(std::lower_bound(r.t.begin(), r.t.end(), 0.3) - r.t.begin());
  for (std::size_t k = k0; k < r.t.size(); ++k) worst = std::max(worst, std::abs(r.x[k] - r.x[k0]));
  std::printf("below the threshold: largest excursion %.3e m, at the end %.3e m\n", worst, slide(r, 0.3));
  EXPECT_LT(worst, 1e-5);
  EXPECT_LT(std::abs(slide(r, 0.3)), 1e-6);
}

// With Table 1's springs themselves the free caisson rocks on its soft base and slides +27 % too
// far (measured): outside the 0.5 % bound, so the bound above can fail; x10^4 makes the case a
// check of the sliding law.
TEST(SlidingBlock, SoftSpringsMissTheBound) {
  const History h = triangle(0.3, 2000.0, 0.8);
  const Result res = sh(dem_run("sliding_block.toml", "soft/dem.h5", "--set 'dem.pair[0].stiffen=1'"));
  ASSERT_EQ(res.code, 0) << res.output;
  Record r;
  r.t = cosim::h5::read(kOut + "/soft/dem.h5", "/caisson/time", nullptr);
  const auto pos = cosim::h5::read(kOut + "/soft/dem.h5", "/caisson/position", nullptr);
  for (std::size_t k = 0; k < r.t.size(); ++k) r.x.push_back(pos[3 * k]);
  const double s = slide(r, 0.3), b = coulomb_block(h, r.t.back()).final_x;
  std::printf("Table 1 springs: DEM %.6f m against %.6f m: %+.2e\n", s, b, s / b - 1);
  EXPECT_GT(std::abs(s / b - 1), 5e-3);
}

// The caisson lifts off the rigid mound and tilts on it. Lift: an upward force at the centre of
// gravity ramped from 0 at 0.3 s to 1.5 W at 0.4 s, then held to 0.6 s: the contacts let go
// quasi-statically when it reaches W (at 0.3 + 0.1/1.5 s), then m y'' = F(t) - W: over the rest
// of the ramp (s1 = 0.1/3 s) a grows linearly to 0.5 g, y1 = 0.5 g s1^2 / 6, v1 = 0.5 g s1 / 2;
// then y = y1 + v1 s2 + 0.25 g s2^2 for s2 = 0.2 s; plus the static overlap W / (39 k_n) it
// recovers. Measured +3.2e-6; bound 1e-4 relative (a step to 1.5 W instead releases the springs'
// energy as a kick: +1.2e-3). Tilt: a moment of 50 N m (ramped over 0.2 s, held) with Table 1's
// springs (k_n 6.2e4 per contact, 39 base members 0.01 m apart): theta = M / (k_n sum x_k^2 -
// W h), sum x_k^2 = 0.494 m^2, h = 0.2 m: 1.6623e-3 rad (as test_dem_rigid_body on the seabed);
// measured +5.8e-4; bound 2 %.
TEST(SlidingBlock, LiftsAndTiltsOnTheRigidMound) {
  const double W = kMass * kG, F = 1.5 * W;
  Result r = sh(dem_run("sliding_block.toml", "lift/dem.h5",
                        "--set run.end_time=0.6 --set 'dem.body[0].force_history=[[0.3, 0, 0, 0], [0.4, 0, " +
                            History::fmt(F) + ", 0], [0.6, 0, " + History::fmt(F) + ", 0]]'"));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto t = cosim::h5::read(kOut + "/lift/dem.h5", "/caisson/time", nullptr);
  const auto p = cosim::h5::read(kOut + "/lift/dem.h5", "/caisson/position", nullptr);
  const auto k0 = std::size_t(std::lower_bound(t.begin(), t.end(), 0.3 - 1e-9) - t.begin());
  const double s1 = 0.1 / 3, s2 = 0.2, y1 = 0.5 * kG * s1 * s1 / 6, v1 = 0.5 * kG * s1 / 2;
  const double lift = p[p.size() - 2] - p[3 * k0 + 1];
  const double expected = W / (39 * 6.2e8) + y1 + v1 * s2 + 0.25 * kG * s2 * s2;
  std::printf("lift: %.7f m against %.7f m (%+.2e)\n", lift, expected, lift / expected - 1);
  EXPECT_NEAR(lift, expected, 1e-4 * expected);
  r = sh(dem_run("sliding_block.toml", "tilt/dem.h5",
                 "--set run.end_time=1.5 --set dem.pair[0].stiffen=1 "
                 "--set 'dem.body[0].force_history=[[0.3, 0, 0, 0], [0.5, 0, 0, 50.0], [1.5, 0, 0, 50.0]]'"));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto q = cosim::h5::read(kOut + "/tilt/dem.h5", "/caisson/position", nullptr);
  double sum_x2 = 0;
  for (int k = 0; k <= 38; ++k) sum_x2 += std::pow(0.01 * (k - 19), 2);
  const double theta = 50.0 / (6.2e4 * sum_x2 - W * 0.2);
  std::printf("tilt: %.5e rad against %.5e rad (%+.2e)\n", q.back(), theta, q.back() / theta - 1);
  EXPECT_NEAR(q.back(), theta, 2e-2 * theta);
}

}  // namespace
