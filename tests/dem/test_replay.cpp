// `dem run CASE --replay FILE.h5` (dem/replay.hpp) on the caisson of sliding_block.toml (the
// rigid mound), with records written by tests/dem/make_interface.py (h5py; its own cutting of
// the panels): hydrostatic pressures against the analytic force and moment, a pressure pulse
// against the same force prescribed, a coupled run's windows with their sub-steps through
// run.h5's external links, and the records that must be refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "cosim/h5.hpp"
#include "dem_cli.hpp"

namespace {

using namespace dem_cli;

const std::string kMake = "/usr/bin/python3 " + kSrc + "/tests/dem/make_interface.py ";
const std::string kRect = " --rect 0 0 0.4 0.4";  // the case's caisson: x0, y0, width, height

std::vector<double> rows(const std::string& file, const std::string& set) {
  return cosim::h5::read(kOut + "/" + file, set, nullptr);
}

// Still water at y = 0.3 m in front of the caisson and 0.1 m behind it (0.4 m x 0.4 m on the
// crest at y = 0, centre of gravity at its centre), the base pressure linear in between (a
// seepage profile): per metre, with rho g = 9810 N/m^3, d1 = 0.3, d2 = 0.1, B = 0.4,
//   Fx = rho g (d1^2 - d2^2) / 2,  Fy = rho g B (d1 + d2) / 2,
//   M  = -rho g (d1^3/6 - yg d1^2/2) + rho g (d2^3/6 - yg d2^2/2)
//        + rho g [d1 (B^2/2 - xg B) + (d2 - d1)/B (B^3/3 - xg B^2/2)]      (about the centre)
// The panels carry one pressure each, at their centre (as a flume cell face does): their sum
// is the midpoint rule, exact for the force of a linear pressure; its moment differs from the
// exact one by -p' l^3/12 per wet panel times the arm's sign (p' the pressure gradient along
// the face: -rho g on the faces, rho g (d2 - d1)/B on the base), which is added here (for this
// profile the three parts cancel: -d1/l + d2/l + (d1 - d2)/l wet panels' worth). The first step's
// force is at the initial pose. Measured: equal to the last digit printed; bound 1e-13 relative.
TEST(Replay, HydrostaticPressureGivesTheAnalyticForceAndMoment) {
  ASSERT_EQ(sh(kMake + kOut + "/hs" + kRect + " --hydrostatic 0.3 0.1 --times 0 1").code, 0);
  const Result r = sh(dem_run("sliding_block.toml", "hs_run/dem.h5",
                              "--replay " + kOut +
                                  "/hs/flume.h5 --set dem.output.series_interval=0 "
                                  "--set run.end_time=0.001 --set 'dem.body[0].force_history=[[0.0, 0, 0, 0]]'"));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::vector<double> f = rows("hs_run/dem.h5", "/caisson/force");
  const double rg = 1000 * 9.81, d1 = 0.3, d2 = 0.1, B = 0.4, xg = 0.2, yg = 0.2, l = 0.02;
  const double Fx = rg * (d1 * d1 - d2 * d2) / 2, Fy = rg * B * (d1 + d2) / 2;
  const double M_exact = -rg * (d1 * d1 * d1 / 6 - yg * d1 * d1 / 2) + rg * (d2 * d2 * d2 / 6 - yg * d2 * d2 / 2) +
                         rg * (d1 * (B * B / 2 - xg * B) + (d2 - d1) / B * (B * B * B / 3 - xg * B * B / 2));
  const double wet_front = d1 / l, wet_back = d2 / l, base = B / l;
  const double M_panels = M_exact - wet_front * rg * l * l * l / 12 + wet_back * rg * l * l * l / 12 -
                          base * rg * (d2 - d1) / B * l * l * l / 12;
  std::printf("hydrostatic: Fx %.15g (%.15g), Fy %.15g (%.15g), M %.15g (panels %.15g, exact %.15g)\n", f[3], Fx, f[4],
              Fy, f[5], M_panels, M_exact);
  EXPECT_NEAR(f[3], Fx, 1e-13 * Fx);
  EXPECT_NEAR(f[4], Fy, 1e-13 * Fy);
  EXPECT_NEAR(f[5], M_panels, 1e-13 * std::abs(M_exact));
}

/// A pressure pulse on the front face, as make_interface.py --front takes it, and the force
/// history it makes: 0.4 m x p, at the face's middle, level with the centre of gravity.
const std::string kPulse = " --front 0:0 0.3:0 0.7:5000 1.1:0 1.5:0";
const std::string kForce = "[[0.0, 0, 0, 0], [0.3, 0, 0, 0], [0.7, 2000.0, 0, 0], [1.1, 0, 0, 0], [1.5, 0, 0, 0]]";

// The replay interpolates the pressure linearly between the rows and sums the panels; the same
// force prescribed as a table is interpolated the same way. With the rotation locked the panels
// keep their direction and the two runs agree to round-off (measured 0 .. 1e-17 m, bound 1e-12 m);
// free to rotate, the panels tilt with the caisson (~1e-6 rad) and the positions differ by at
// most 2.8e-7 m, 4e-6 of the slide (bound 1e-4 of it).
TEST(Replay, PressurePulseSlidesAsThePrescribedForce) {
  ASSERT_EQ(sh(kMake + kOut + "/pulse" + kRect + kPulse).code, 0);
  for (const std::string lock : {"true", "false"}) {
    const std::string sets = " --set dem.body[0].lock_rotation=" + lock;
    Result r =
        sh(dem_run("sliding_block.toml", "pulse_" + lock + "/replay.h5",
                   "--replay " + kOut + "/pulse/flume.h5 --set 'dem.body[0].force_history=[[0.0, 0, 0, 0]]'" + sets));
    ASSERT_EQ(r.code, 0) << r.output;
    r = sh(dem_run("sliding_block.toml", "pulse_" + lock + "/force.h5",
                   "--set 'dem.body[0].force_history=" + kForce + "'" + sets));
    ASSERT_EQ(r.code, 0) << r.output;
    const auto a = rows("pulse_" + lock + "/replay.h5", "/caisson/position");
    const auto b = rows("pulse_" + lock + "/force.h5", "/caisson/position");
    ASSERT_EQ(a.size(), b.size());
    double worst = 0;
    for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
    const double slide = b[b.size() - 3];
    std::printf("rotation locked %s: slide %.6f m, largest difference replay - force %.2e m\n", lock.c_str(), slide,
                worst);
    EXPECT_GT(slide, 0.05);
    EXPECT_LT(worst, lock == "true" ? 1e-12 : 1e-4 * slide);
  }
}

// A coupled run's record (run.h5 linking flume.h5's /interface and coupling.h5's /windows):
// windows of 0.01 s in 500 sub-steps of 2e-5 s and of 0.007 s in 250 sub-steps of 2.8e-5 s (the case's stable step with
// the rotation locked: 3.49e-5 s), the pressure held over each. Each step's force is its window's row (rows every step;
// the rotation locked so that the front panels keep their direction), the steps are the recorded ones (times at the
// window ends to 1e-12 s). A sub-step above the case's stable step is refused.
TEST(Replay, CoupledWindowsAreReplayedWithTheirSubsteps) {
  ASSERT_EQ(sh(kMake + kOut + "/coupled" + kRect +
               " --front 0.01:1000 0.017:3000 0.027:2000 --windows 0.01:500 0.007:250 0.01:500")
                .code,
            0);
  const Result r = sh(dem_run("sliding_block.toml", "coupled_run/dem.h5",
                              "--replay " + kOut +
                                  "/coupled/run.h5 --set dem.output.series_interval=0 "
                                  "--set run.end_time=0.027 --set 'dem.body[0].force_history=[[0.0, 0, 0, 0]]' "
                                  "--set dem.body[0].lock_rotation=true"));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto t = rows("coupled_run/dem.h5", "/caisson/time");
  const auto f = rows("coupled_run/dem.h5", "/caisson/force");
  ASSERT_EQ(t.size(), 1u + 500 + 250 + 500);  // the initial row, then one per step
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double expected = k <= 500 ? 400.0 : k <= 750 ? 1200.0 : 800.0;  // 0.4 m x the window's pressure
    ASSERT_NEAR(f[3 * k], expected, 1e-9) << "step " << k << " at t = " << t[k];
  }
  EXPECT_NEAR(t[500], 0.01, 1e-12);
  EXPECT_NEAR(t[501] - t[500], 2.8e-5, 1e-12);
  EXPECT_NEAR(t[750], 0.017, 1e-12);
  EXPECT_NEAR(t[751] - t[750], 2e-5, 1e-12);
  EXPECT_NEAR(t.back(), 0.027, 1e-12);
  // without coupling.h5 beside run.h5 the /windows link does not resolve: refused, not replayed
  // as a record without windows
  std::filesystem::create_directories(kOut + "/nolink");
  std::filesystem::copy_file(kOut + "/coupled/flume.h5", kOut + "/nolink/flume.h5");
  std::filesystem::copy_file(kOut + "/coupled/run.h5", kOut + "/nolink/run.h5");
  const Result n = sh(dem_run("sliding_block.toml", "nolink_run/dem.h5", "--replay " + kOut + "/nolink/run.h5"));
  EXPECT_EQ(n.code, 2) << n.output;
  EXPECT_NE(n.output.find("/windows has no time: a link whose target is missing"), std::string::npos) << n.output;
  // 7 sub-steps of 1e-3 s: above 0.2 x the critical step 1.17e-4 s of Table 1 x10^4 (39 base members in parallel)
  ASSERT_EQ(sh(kMake + kOut + "/unstable" + kRect + " --front 0.01:1000 0.017:3000 --windows 0.01:500 0.007:7").code,
            0);
  const Result u = sh(dem_run("sliding_block.toml", "unstable_run/dem.h5",
                              "--replay " + kOut + "/unstable/run.h5 --set run.end_time=0.017"));
  EXPECT_EQ(u.code, 2) << u.output;
  EXPECT_NE(u.output.find("a recorded sub-step of 0.001 s is above dem.dt_safety x the critical step of this case, "
                          "2.336e-05 s"),
            std::string::npos)
      << u.output;
}

// The record must be the case's caisson: panels moved by more than a cell, a different cut
// (count) or faces in another order are refused (exit 2) saying what differs; a shift within a
// cell is the flume's rounding to its faces and is accepted.
TEST(Replay, PanelsThatAreNotTheCaissonsAreRefused) {
  struct Bad {
    std::string name, args, says;
  };
  const std::vector<Bad> bad = {
      {"shifted", " --shift 0.03 0", "panel 0: at (0.03, 0.39) in the file, (0, 0.39) from the case: 0.03 m apart"},
      {"coarse", " --dx 0.04 --dy 0.04", "the file has 40 panels, the case's caisson 80"},
      {"order", " --edges 1 0 2 3", "panel 0: normal (0, -1) in the file, (-1, 0) from the case"},
      {"no_top", " --edges 0 1 2", "the file has 60 panels, the case's caisson 80"}};
  for (const Bad& b : bad) {
    ASSERT_EQ(sh(kMake + kOut + "/" + b.name + kRect + kPulse + b.args).code, 0);
    const Result r =
        sh(dem_run("sliding_block.toml", b.name + "_run/dem.h5", "--replay " + kOut + "/" + b.name + "/flume.h5"));
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("its panels are not the case's caisson panels"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(b.says), std::string::npos) << b.name << ": " << r.output;
  }
  ASSERT_EQ(sh(kMake + kOut + "/within" + kRect + kPulse + " --shift 0.009 -0.004").code, 0);
  EXPECT_EQ(sh(dem_run("sliding_block.toml", "within_run/dem.h5", "--replay " + kOut + "/within/flume.h5")).code, 0);
  // a case whose top face is dry (dem.panels.edges without the top): then the 60-panel file is the caisson's
  EXPECT_EQ(sh(dem_run("sliding_block.toml", "no_top_run/dem.h5",
                       "--replay " + kOut + "/no_top/flume.h5 --set 'dem.panels.edges=[0, 1, 2]'"))
                .code,
            0);
}

// Outside the record: refused unless dem.replay.outside = "hold", which holds the first and last
// rows (never zero): here 0.4 m x 2500 Pa = 1000 N after the record's end at 0.5 s.
TEST(Replay, OutsideTheRecordIsRefusedOrHeld) {
  ASSERT_EQ(sh(kMake + kOut + "/short" + kRect + " --front 0.1:0 0.5:2500").code, 0);
  Result r = sh(dem_run("sliding_block.toml", "short_run/dem.h5", "--replay " + kOut + "/short/flume.h5"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("dem.replay.outside"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the run spans 0 .. 1.5 s (run.end_time) and the record of"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" 0.1 .. 0.5 s"), std::string::npos) << r.output;
  r = sh(dem_run("sliding_block.toml", "short_run/dem.h5",
                 "--replay " + kOut +
                     "/short/flume.h5 --set dem.replay.outside=hold --set run.end_time=0.8 "
                     "--set 'dem.body[0].force_history=[[0.0, 0, 0, 0]]'"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;  // a zero history is no force
  // the case's own pulse would be added to the pressures: said even with --quiet
  const Result added = sh(dem_run("sliding_block.toml", "short_added/dem.h5",
                                  "--replay " + kOut +
                                      "/short/flume.h5 --set dem.replay.outside=hold "
                                      "--set run.end_time=0.01"));
  EXPECT_EQ(added.code, 0) << added.output;
  EXPECT_NE(added.output.find("warning: the case's prescribed force on the caisson"), std::string::npos)
      << added.output;
  const auto t = rows("short_run/dem.h5", "/caisson/time");
  const auto f = rows("short_run/dem.h5", "/caisson/force");
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double p = t[k] - 2e-5 <= 0.1 ? 0.0 : t[k] - 2e-5 >= 0.5 ? 2500.0 : 2500.0 * (t[k] - 2e-5 - 0.1) / 0.4;
    ASSERT_NEAR(f[3 * k], 0.4 * p, 1e-9) << t[k];
  }
}

}  // namespace
