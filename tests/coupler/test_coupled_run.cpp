// `coupler run` end to end on cases/verification/coupled_caisson.toml (the paper's caisson on a
// rigid crest in a 6 m tank under small regular waves): the exchange in both directions, the
// window bookkeeping of coupling.h5 against DESIGN.md section 2, the DEM's fluid force against the
// flume's panel force, the replay of a one-way run (DESIGN.md section 4), a handshake mismatch and
// a killed side. The runs are short (1 s of waves); the physics of the coupled caisson (the
// paper's Fig. 7) is the paper case's, not this test's.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "cosim/cli.hpp"
#include "cosim/cpus.hpp"
#include "cosim/h5.hpp"
#include "dem_cli.hpp"

namespace {

using namespace dem_cli;

const std::string kCase = kSrc + "/cases/verification/coupled_caisson.toml";
constexpr double kEnd = 1.0, kMaxWindow = 0.001, kDemDt = 2e-5;

std::string coupler_run(const std::string& out, const std::string& sets = "") {
  return kBin + "/coupler run " + kCase + " --quiet --out " + kOut + "/" + out +
         " --set run.end_time=" + std::to_string(kEnd) + " " + sets;
}

std::vector<double> rows(const std::string& file, const std::string& set, std::vector<std::uint64_t>* shape = nullptr) {
  return cosim::h5::read(kOut + "/" + file, set, shape);
}

/// Segments of runs started by the coupler `pid` still in /dev/shm.
int leftover_segments(const std::string& pid) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator("/dev/shm"))
    n += e.path().filename().string().rfind("cosim-" + pid + "-", 0) == 0;
  return n;
}

struct Runs : ::testing::Test {
  static void SetUpTestSuite() {
    for (const char* mode : {"two-way", "one-way"}) {
      // a /caisson row every DEM step: every window's end among them
      const Result r =
          sh(coupler_run(mode, std::string("--set coupling.mode=") + mode + " --set dem.output.series_interval=0"));
      ASSERT_EQ(r.code, 0) << r.output;
    }
  }
};

// DESIGN.md section 2: window = min(flume's stable step, coupling.max_window), contiguous from 0
// to run.end_time; the DEM sub-cycles ceil(window / dem.dt) equal steps. One /interface row per
// window at the window's end (section 4).
TEST_F(Runs, WindowsTileTheRunAndTheDemSubCycles) {
  const auto t = rows("two-way/coupling.h5", "/windows/time"), dt = rows("two-way/coupling.h5", "/windows/dt");
  const auto sub = rows("two-way/coupling.h5", "/windows/substeps");
  const auto it = rows("two-way/flume.h5", "/interface/time");
  ASSERT_GE(t.size(), std::size_t(kEnd / kMaxWindow));
  ASSERT_EQ(it.size(), t.size());
  double prev = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(t[k] - dt[k], prev, 1e-12) << "window " << k;
    EXPECT_LE(dt[k], kMaxWindow * (1 + 1e-12)) << "window " << k;
    EXPECT_EQ(sub[k], std::ceil(dt[k] / kDemDt - 1e-9)) << "window " << k;
    EXPECT_NEAR(it[k], t[k], 1e-12) << "window " << k;
    prev = t[k];
  }
  EXPECT_NEAR(t.back(), kEnd, 1e-12);
  check_layout("two-way");
}

// The DEM's fluid force on the caisson at a window's end is the flume's /interface/force of that
// window: the same pressures on the same panels (both sides cut them from the case), summed by the
// DEM at the caisson's present pose. The difference is the rotation: |dF| <= |theta| |F| + round-off.
TEST_F(Runs, DemForceIsTheFlumePanelForceOfTheWindow) {
  const auto wt = rows("two-way/flume.h5", "/interface/time"), wf = rows("two-way/flume.h5", "/interface/force");
  const auto ct = rows("two-way/dem.h5", "/caisson/time"), cf = rows("two-way/dem.h5", "/caisson/force");
  const auto cp = rows("two-way/dem.h5", "/caisson/position");
  std::size_t matched = 0;
  double worst = 0;
  for (std::size_t r = 1; r < ct.size(); ++r) {
    const auto k = std::size_t(std::lower_bound(wt.begin(), wt.end(), ct[r] - 1e-12) - wt.begin());
    if (k >= wt.size() || std::abs(wt[k] - ct[r]) > 1e-12) continue;
    ++matched;
    const double F = std::hypot(wf[3 * k], wf[3 * k + 1]), theta = std::abs(cp[3 * r + 2]);
    for (int c = 0; c < 2; ++c) {
      const double d = std::abs(cf[3 * r + c] - wf[3 * k + c]);
      worst = std::max(worst, d / F);
      EXPECT_LE(d, (theta + 1e-12) * F * 1.01 + 1e-9) << "t " << ct[r] << " component " << c;
    }
  }
  std::printf("DEM force against the flume's at %zu window ends: largest difference %.3g of |F|\n", matched, worst);
  EXPECT_GE(matched, std::size_t(kEnd / kMaxWindow));
}

// Both directions work: pressures reach the DEM (its caisson feels the buoyancy and the waves:
// the fluid force is the flume's, above), and in two-way the DEM's motion reaches the flume
// (its moving walls are volume sources, so the pressures differ from one-way's, where the
// caisson stays still and the flume's sources add no water).
TEST_F(Runs, TwoWayFeedsTheCaissonMotionBackOneWayDoesNot) {
  const auto s2 = rows("two-way/flume.h5", "/diagnostics/source"), s1 = rows("one-way/flume.h5", "/diagnostics/source");
  double moved2 = 0, moved1 = 0;
  for (double v : s2) moved2 += std::abs(v);
  for (double v : s1) moved1 += std::abs(v);
  EXPECT_GT(moved2, 0.0);
  EXPECT_EQ(moved1, 0.0);
  // The windows differ (the flows differ), so the one-way force is taken linearly between its rows.
  const auto t2 = rows("two-way/flume.h5", "/interface/time"), f2 = rows("two-way/flume.h5", "/interface/force");
  const auto t1 = rows("one-way/flume.h5", "/interface/time"), f1 = rows("one-way/flume.h5", "/interface/force");
  double diff = 0, mean = 0;
  for (std::size_t k = 0; k < t2.size(); ++k) {
    const auto j = std::size_t(std::lower_bound(t1.begin(), t1.end(), t2[k]) - t1.begin());
    if (j == 0 || j >= t1.size()) continue;
    const double w = (t2[k] - t1[j - 1]) / (t1[j] - t1[j - 1]);
    const double fy1 = (1 - w) * f1[3 * (j - 1) + 1] + w * f1[3 * j + 1];
    diff = std::max(diff, std::abs(f2[3 * k + 1] - fy1)), mean += fy1 / double(t2.size());
  }
  std::printf(
      "vertical panel force, two-way against one-way: largest difference %.4g N/m (mean %.4g N/m); water "
      "the moving walls moved %.3g m^2\n",
      diff, mean, moved2);
  EXPECT_GT(diff, 0.01 * std::abs(mean));
}

// The two-way exchange is stable here: once the caisson has settled into its springs (0.5 s on,
// before the first wave arrives at about 1.5 s) the vertical fluid force is the still-water
// buoyancy rho g B d = 1000 x 9.81 x 0.4 x 0.3 = 1177.2 N/m (Archimedes; the 0.65 mm of
// settlement changes it by 0.2 %). Measured: 1117..1221 N/m; bound 10 %. The explicit exchange
// without the added mass blows up within 0.01 s, and with 0.01 s windows cycles at -11..+6 kN/m.
TEST_F(Runs, TwoWaySettlesToTheBuoyancy) {
  const auto t = rows("two-way/flume.h5", "/interface/time"), f = rows("two-way/flume.h5", "/interface/force");
  double lo = 1e300, hi = -1e300;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= 0.5) lo = std::min(lo, f[3 * k + 1]), hi = std::max(hi, f[3 * k + 1]);
  std::printf("two-way vertical force over 0.5..1 s: %.5g .. %.5g N/m (buoyancy 1177.2)\n", lo, hi);
  EXPECT_NEAR(lo, 1177.2, 0.1 * 1177.2);
  EXPECT_NEAR(hi, 1177.2, 0.1 * 1177.2);
}

// DESIGN.md section 4: `dem run --replay RUN/run.h5` of a one-way run applies the recorded
// pressures window by window with the recorded sub-steps: the same caisson trajectory, at the
// same instants, to 1e-9 m (the arithmetic is the same: it repeats to the last bit).
TEST_F(Runs, ReplayOfAOneWayRunGivesTheSameTrajectory) {
  const Result r =
      sh(kBin + "/dem run " + kCase + " --quiet --set run.end_time=" + std::to_string(kEnd) +
         " --set dem.output.series_interval=0 --replay " + kOut + "/one-way/run.h5 --out " + kOut + "/replay/dem.h5");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto t1 = rows("one-way/dem.h5", "/caisson/time"), t2 = rows("replay/dem.h5", "/caisson/time");
  const auto x1 = rows("one-way/dem.h5", "/caisson/position"), x2 = rows("replay/dem.h5", "/caisson/position");
  ASSERT_EQ(t1.size(), t2.size());
  double worst = 0, moved = 0;
  for (std::size_t k = 0; k < t1.size(); ++k) {
    EXPECT_EQ(t1[k], t2[k]) << "row " << k;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(x1[3 * k + c] - x2[3 * k + c]));
    moved = std::max(moved, std::hypot(x1[3 * k], x1[3 * k + 1]));
  }
  std::printf("replay: %zu rows, largest difference %.3g (m, rad); the caisson moved up to %.3g m\n", t1.size(), worst,
              moved);
  EXPECT_LE(worst, 1e-9);
  EXPECT_GT(moved, 1e-6);  // it moved: the comparison is not of two resting caissons
}

// The serial scheme (flume first): the DEM gets the pressures of the window's own end, so the
// /interface row of a window is the flume's pressure at that window's end; bookkeeping as above.
TEST(Serial, RunsAndRecordsEveryWindow) {
  const Result r = sh(coupler_run("serial", "--set coupling.scheme=serial --set run.end_time=0.3"));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto t = rows("serial/coupling.h5", "/windows/time"), it = rows("serial/flume.h5", "/interface/time");
  ASSERT_EQ(t.size(), it.size());
  EXPECT_NEAR(t.back(), 0.3, 1e-12);
}

// coupling.one_way_added_mass: in one-way the caisson carries the water's added mass as inertia
// alone. The still flume's pressures are the same with and without it (the flume does not see the
// DEM in one-way), so the caisson's vertical ringing on its contact springs after release has the
// period 2 pi sqrt((m + m_a) / k): with m_a = 3 m = 840 kg/m twice the period without (measured:
// half-periods 0.0346 and 0.0680 s, ratio 1.965; bound 2 +- 3 %). In two-way the key is refused.
TEST(OneWay, AddedMassSlowsTheCaissonsRingingBySqrtOfTheMassRatio) {
  std::vector<double> half;
  for (const char* m : {"0", "840"}) {
    const std::string name = std::string("one-way-added-") + m;
    const Result r =
        sh(coupler_run(name, std::string("--set coupling.mode=one-way --set run.end_time=0.3 --set "
                                         "dem.output.series_interval=0 --set coupling.one_way_added_mass=[0,") +
                                 m + ",0]"));
    ASSERT_EQ(r.code, 0) << r.output;
    const auto t = rows(name + "/dem.h5", "/caisson/time"), v = rows(name + "/dem.h5", "/caisson/velocity");
    std::vector<double> turns;  // where the vertical velocity changes sign, after the first row
    for (std::size_t k = 2; k < t.size(); ++k)
      if ((v[3 * k + 1] > 0) != (v[3 * (k - 1) + 1] > 0)) turns.push_back(t[k]);
    ASSERT_GE(turns.size(), 4u) << "no ringing to measure";
    half.push_back((turns[3] - turns[0]) / 3);
  }
  std::printf("half-periods of the vertical ringing: %.4g s without, %.4g s with 3 m of added mass: ratio %.4g\n",
              half[0], half[1], half[1] / half[0]);
  EXPECT_NEAR(half[1] / half[0], 2.0, 0.06);
  const Result r =
      sh(coupler_run("two-way-added", "--set run.end_time=0.01 --set coupling.one_way_added_mass=[0,840,0]"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("coupling.one_way_added_mass"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("is for coupling.mode = \"one-way\""), std::string::npos) << r.output;
}

// The implicit scheme (DESIGN.md section 2): with no added mass, which makes the explicit
// exchange run away (below), the passes over each window converge and the caisson settles to the
// still-water buoyancy rho g B d = 1177.2 N/m (Archimedes, as above; bound 10 % as for the
// explicit run with the added mass; measured 1151..1214 N/m over 0.5..1 s). Every window is
// recorded with its passes and its residual below coupling.tolerance x |g| x window, and the rows
// of the repeated passes are not written: one /interface row and one /caisson row per instant.
TEST(Implicit, SettlesToTheBuoyancyWithoutAddedMass) {
  const Result r = sh(coupler_run("implicit", "--set coupling.scheme=implicit --set coupling.added_mass=[0,0,0]"));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto t = rows("implicit/coupling.h5", "/windows/time"), dt = rows("implicit/coupling.h5", "/windows/dt");
  const auto passes = rows("implicit/coupling.h5", "/windows/iterations");
  const auto residual = rows("implicit/coupling.h5", "/windows/residual");
  const auto it = rows("implicit/flume.h5", "/interface/time"), f = rows("implicit/flume.h5", "/interface/force");
  const auto ct = rows("implicit/dem.h5", "/caisson/time"), ft = rows("implicit/flume.h5", "/diagnostics/time");
  ASSERT_EQ(it.size(), t.size());
  double repeated = 0, worst = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(it[k], t[k], 1e-12) << "window " << k;
    EXPECT_GE(passes[k], 1.0);
    repeated += passes[k] > 1;
    worst = std::max(worst, residual[k] / (1e-3 * 9.81 * dt[k]));  // coupling.tolerance's default
  }
  EXPECT_LE(worst, 1.0) << "a window accepted above the tolerance";
  EXPECT_GT(repeated, 0.1 * double(t.size())) << "the added mass of the water makes windows repeat";
  for (const auto* series : {&ct, &ft})
    for (std::size_t k = 1; k < series->size(); ++k) ASSERT_GT((*series)[k], (*series)[k - 1]) << "row " << k;
  double lo = 1e300, hi = -1e300;
  for (std::size_t k = 0; k < it.size(); ++k)
    if (it[k] >= 0.5) lo = std::min(lo, f[3 * k + 1]), hi = std::max(hi, f[3 * k + 1]);
  std::printf(
      "implicit, no added mass: %zu windows, %.0f repeated, largest residual %.2f of the tolerance; vertical "
      "force over 0.5..1 s %.5g .. %.5g N/m (buoyancy 1177.2)\n",
      t.size(), repeated, worst, lo, hi);
  EXPECT_NEAR(lo, 1177.2, 0.1 * 1177.2);
  EXPECT_NEAR(hi, 1177.2, 0.1 * 1177.2);
  check_layout("implicit");
  // dem.h5 holds the accepted passes only: a replay of the recorded (accepted) pressures window by
  // window gives its trajectory to the last bit (no added mass: the pressures are all the force)
  const Result replay = sh(kBin + "/dem run " + kCase + " --quiet --set run.end_time=" + std::to_string(kEnd) +
                           " --replay " + kOut + "/implicit/run.h5 --out " + kOut + "/implicit_replay/dem.h5");
  ASSERT_EQ(replay.code, 0) << replay.output;
  const auto x1 = rows("implicit/dem.h5", "/caisson/position"),
             x2 = rows("implicit_replay/dem.h5", "/caisson/position");
  ASSERT_EQ(x1.size(), x2.size());
  double diff = 0;
  for (std::size_t k = 0; k < x1.size(); ++k) diff = std::max(diff, std::abs(x1[k] - x2[k]));
  EXPECT_EQ(diff, 0.0) << "dem.h5 is not the trajectory of the accepted passes";
}

// The explicit exchange without the added mass runs away (the vertical force about doubles every
// window pair from the first window, README): the coupler's watch stops it within milliseconds,
// before the flume's dt collapses (at 7 ms), with exit 1 and a message that names the growth and
// says to use the implicit scheme.
TEST(Explicit, RunawayWithoutAddedMassIsStoppedSayingUseImplicit) {
  const Result r = sh(coupler_run("runaway", "--set coupling.added_mass=[0,0,0] --set run.end_time=0.1"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("the coupling is unstable: the change of the caisson's velocity between windows grew from"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("in 6 windows in a row (parallel scheme, coupling.added_mass = [0, 0, 0])"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("use coupling.scheme = \"implicit\", or raise coupling.added_mass"), std::string::npos)
      << r.output;
  const auto t = rows("runaway/coupling.h5", "/windows/time");
  ASSERT_GT(t.size(), 0u);
  EXPECT_LT(t.back(), 0.005);
}

// A DEM that cuts its caisson differently (dem.panels.dx = 0.04 m: 10 panels a face where the
// flume has 20) fails the handshake, which names both sides' values; exit 1, no segment left.
TEST(Faults, PanelMismatchStopsTheRunNamingBothSides) {
  const Result r = sh("(" + coupler_run("mismatch", "--set dem.panels.dx=0.04 --set dem.panels.dy=0.04") +
                      " & pid=$!; wait $pid; echo exit=$? pid=$pid)");
  EXPECT_NE(r.output.find("exit=1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("panels: the flume has 80"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the dem 40"), std::string::npos) << r.output;
  const std::string pid = r.output.substr(
      r.output.find("pid=") + 4, r.output.find_first_of("\n", r.output.find("pid=")) - r.output.find("pid=") - 4);
  EXPECT_EQ(leftover_segments(pid), 0);
}

// DESIGN.md section 5: the flume keeps the caisson in its cells, so it checks the DEM's
// displacement against the smallest cell beside it: the caisson settles 0.65 mm into its springs,
// past 0.01 of a 0.02 m cell (0.2 mm) within the first 0.02 s; with stop_on_displacement the run
// stops there, naming the flume and the check.
TEST(Guards, DisplacementPastTheLimitStopsTheRun) {
  const Result r = sh(coupler_run("moved",
                                  "--set run.end_time=0.2 --set flume.caisson.max_displacement=0.01 "
                                  "--set flume.caisson.stop_on_displacement=true"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("flume failed: t = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the DEM's caisson has moved"), std::string::npos) << r.output;
}

/// Start a 30 s coupled run `name`, wait until its first windows are on disk, do `action` (a shell
/// command; $pid is the coupler's), wait for the coupler. Output ends with "exit=CODE pid=PID".
struct Fault {
  std::string output, pid;
  double seconds;
};
Fault fault_run(const std::string& name, const std::string& sets, const std::string& action,
                const std::string& launcher = "") {
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = sh("(" + launcher + coupler_run(name, "--set run.end_time=30 " + sets) +
                      " & pid=$!; for i in $(seq 100); do sleep 0.2; [ -s " + kOut + "/" + name +
                      "/coupling.h5 ] && break; done; sleep 1; " + action + "; wait $pid; echo exit=$? pid=$pid)");
  const std::size_t at = r.output.find("pid=");
  const std::string pid = at == std::string::npos ? "" : r.output.substr(at + 4, r.output.find('\n', at) - at - 4);
  return {r.output, pid, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
}

// DESIGN.md section 2, faults: a side killed mid-run -> the other stops and flushes, the segment
// is removed, the coupler exits 1 naming the side; what was written stays readable.
TEST(Faults, KilledSideStopsTheRunCleanly) {
  for (const std::string side : {"dem", "flume"}) {
    const Fault f = fault_run("killed_" + side, "", "kill -9 $(pgrep -P $pid -x " + side + ")");
    EXPECT_NE(f.output.find("exit=1"), std::string::npos) << f.output;
    EXPECT_NE(f.output.find(side + " failed: the process ended"), std::string::npos) << f.output;
    EXPECT_NE(f.output.find("(killed by signal 9: Killed)"), std::string::npos) << f.output;  // how it ended
    EXPECT_EQ(leftover_segments(f.pid), 0);
    const std::string other = side == "dem" ? "flume.h5" : "dem.h5";
    const auto t = rows("killed_" + side + "/" + other, side == "dem" ? "/interface/time" : "/caisson/time");
    EXPECT_GT(t.size(), 0u);
    EXPECT_LT(t.back(), 30.0);
  }
}

// A hung DEM (SIGSTOP: its loop beats no more) is declared after coupling.heartbeat_timeout; the
// run ends as for a dead one: exit 1 naming the DEM and the silence, no segment left.
TEST(Faults, HungDemIsDeclaredAfterTheHeartbeatTimeout) {
  const Fault f = fault_run("hung", "--set coupling.heartbeat_timeout=2", "kill -STOP $(pgrep -P $pid -x dem)");
  EXPECT_NE(f.output.find("exit=1"), std::string::npos) << f.output;
  EXPECT_NE(f.output.find("dem failed: no heartbeat for 2 s"), std::string::npos) << f.output;
  EXPECT_EQ(leftover_segments(f.pid), 0);
  EXPECT_LT(f.seconds, 20.0);  // the 10 s SIGKILL grace is not needed: the stopped side is resumed to stop
}

// SIGTERM to the coupler: both sides stop with their files flushed, exit 143, no segment left.
TEST(Faults, SigtermStopsTheRunWith143) {
  const Fault f = fault_run("term", "", "kill -TERM $pid");
  EXPECT_NE(f.output.find("exit=143"), std::string::npos) << f.output;
  EXPECT_EQ(leftover_segments(f.pid), 0);
  EXPECT_GT(rows("term/dem.h5", "/caisson/time").size(), 0u);
  EXPECT_GT(rows("term/flume.h5", "/interface/time").size(), 0u);
  EXPECT_GT(rows("term/coupling.h5", "/windows/time").size(), 0u);
}

// Ctrl-C (DESIGN.md section 2): SIGINT to the coupler alone, and to its whole process group as a
// terminal sends it (the coupler in a session of its own, so that the group is the run's three
// processes): exit 130, both sides' files flushed and readable, no segment left.
TEST(Faults, CtrlCStopsTheRunWith130) {
  struct Way {
    std::string name, action, launcher;
  };
  for (const Way& w : {Way{"int", "kill -INT $pid", ""}, Way{"int_group", "kill -INT -$pid", "setsid "}}) {
    const Fault f = fault_run(w.name, "", w.action, w.launcher);
    EXPECT_NE(f.output.find("exit=130"), std::string::npos) << w.name << ": " << f.output;
    EXPECT_EQ(leftover_segments(f.pid), 0) << w.name;
    EXPECT_LT(f.seconds, 25.0) << w.name;  // stopped, not run to its end (30 s of waves) nor SIGKILLed
    const auto caisson = rows(w.name + "/dem.h5", "/caisson/time");
    const auto interface = rows(w.name + "/flume.h5", "/interface/time");
    const auto windows = rows(w.name + "/coupling.h5", "/windows/time");
    ASSERT_GT(caisson.size(), 0u) << w.name;
    ASSERT_GT(interface.size(), 0u) << w.name;
    ASSERT_GT(windows.size(), 0u) << w.name;
    EXPECT_LT(windows.back(), 30.0) << w.name;
    // every window the coupler recorded was flushed by the flume too (a row at its end)
    EXPECT_GE(interface.size() + 1, windows.size()) << w.name;
    EXPECT_TRUE(std::filesystem::exists(kOut + "/" + w.name + "/run.h5")) << w.name;
  }
}

}  // namespace

namespace {

// coupling.pin_cores: each solver takes CPUs of its own before its threads start, and says so in
// its start-up log ("threads 1 on CPU 0"); the coupler sits beside the DEM. Measured on the paper's
// case (the stretch 39.1-40 s, 1,222 windows): the time between the two solvers' windows 450 us a
// window on average unpinned (median 119, 99th percentile 4.3 ms: a woken side queued behind a busy
// core until its tick), 108 us pinned (median 98, 99th percentile 238 us).
std::string log_line_with(const std::string& out, const std::string& what) {
  const std::size_t at = out.find(what);
  if (at == std::string::npos) return "";
  const std::size_t end = out.find('\n', at);
  return out.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

TEST(Cores, EachSolverGetsCpusOfItsOwn) {
  const std::vector<int> cpus = cosim::allowed_cpus();
  auto run = [&](const std::string& name, const std::string& env, const std::string& sets) {
    std::filesystem::remove_all(kOut + "/" + name);
    return sh(env + kBin + "/coupler run " + kCase + " --out " + kOut + "/" + name + " --set run.end_time=0.01 " +
              sets);
  };
  const Result pinned = run("cores_pinned", "", "");
  ASSERT_EQ(pinned.code, 0) << pinned.output;
  const std::string flume = log_line_with(pinned.output, "; threads 1 on CPU "),
                    dem = log_line_with(pinned.output, "[dem] threads 1 on CPU ");
  std::printf("%s\n%s\n", flume.c_str(), dem.c_str());
  if (cpus.size() >= 2) {
    EXPECT_NE(pinned.output.find("the flume on CPU " + std::to_string(cpus[0]) + ", the DEM and the coupler on CPU " +
                                 std::to_string(cpus[1])),
              std::string::npos)
        << pinned.output;
    EXPECT_NE(pinned.output.find("threads 1 on CPU " + std::to_string(cpus[0]) + ";"), std::string::npos) << flume;
    EXPECT_NE(pinned.output.find("[dem] threads 1 on CPU " + std::to_string(cpus[1]) + "\n"), std::string::npos) << dem;
  } else {
    EXPECT_NE(pinned.output.find("cores: not pinned (1 allowed CPU"), std::string::npos) << pinned.output;
  }
  // off: both on every allowed CPU
  const std::string all = cosim::cpu_list(cpus);
  const Result off = run("cores_off", "", "--set coupling.pin_cores=false");
  ASSERT_EQ(off.code, 0) << off.output;
  EXPECT_NE(off.output.find("cores: not pinned (coupling.pin_cores = false)"), std::string::npos) << off.output;
  EXPECT_NE(off.output.find("threads 1 on CPU " + all + ";"), std::string::npos) << off.output;
  EXPECT_NE(off.output.find("[dem] threads 1 on CPU " + all + "\n"), std::string::npos) << off.output;
  // a study running coupled jobs side by side: not pinned
  const Result study = run("cores_study", "COSIM_NO_PIN=1 ", "");
  ASSERT_EQ(study.code, 0) << study.output;
  EXPECT_NE(study.output.find("cores: not pinned (jobs side by side)"), std::string::npos) << study.output;
}

TEST(Cores, CpuListsReadBackWhatTheyWrite) {
  EXPECT_EQ(cosim::cpu_list({0}), "0");
  EXPECT_EQ(cosim::cpu_list({0, 1}), "0,1");
  EXPECT_EQ(cosim::cpu_list({0, 1, 2, 3, 6, 8, 9}), "0-3,6,8,9");
  for (const std::vector<int>& v : {std::vector<int>{0}, {0, 1}, {0, 1, 2, 3, 6, 8, 9}, {5, 7, 8, 9, 10}})
    EXPECT_EQ(cosim::parse_cpu_list(cosim::cpu_list(v)), v);
  EXPECT_TRUE(cosim::parse_cpu_list("1,x").empty());
  EXPECT_TRUE(cosim::parse_cpu_list("3-").empty());
}

}  // namespace
