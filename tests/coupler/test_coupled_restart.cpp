// Checkpoints and `coupler run CASE --restart RUN/` on cases/verification/coupled_caisson.toml:
// a run stopped outright (SIGKILL of the coupler: the last checkpoint is all there is) or by
// SIGTERM, then continued, gives the caisson motion of the run that was never stopped. The
// requirement is 1e-9 m at every row; the checkpoints hold every evolving value bit for bit and
// both runs take the same steps in the same order (one flume thread), so the test asks for the
// same bits, and prints the largest difference. Also: what a restart refuses (no checkpoint, a
// damaged one, another case), each an input error naming the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "cosim/h5.hpp"
#include "dem_cli.hpp"

namespace {

using namespace dem_cli;

const std::string kCase = kSrc + "/cases/verification/coupled_caisson.toml";
// 0.5 s of settling at 1 ms windows (about 520 windows), a checkpoint every 100 windows; files
// flushed every 0.2 s of wall time, so a stopped run has rows past its checkpoint that the
// restart drops
const std::string kSets =
    " --set run.end_time=0.5 --set coupling.checkpoint_interval=100 --set output.flush_interval=0.2";

std::string run_cmd(const std::string& out, const std::string& sets) {
  return kBin + "/coupler run " + kCase + " --quiet --out " + kOut + "/" + out + kSets + " " + sets;
}
std::string restart_cmd(const std::string& out, const std::string& sets) {
  return kBin + "/coupler run " + kCase + " --quiet --restart " + kOut + "/" + out + kSets + " " + sets;
}

std::vector<double> read(const std::string& file, const std::string& set) {
  return cosim::h5::read(kOut + "/" + file, set, nullptr);
}

/// Start a run in the background, wait until its coupler has committed a checkpoint past
/// `window` and half a second more, then send `signal` to the coupler and wait until the run's
/// processes have ended.
void interrupt_after(const std::string& out, const std::string& sets, int window, const std::string& signal) {
  const std::string dir = kOut + "/" + out;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string pid_file = dir + ".pid";
  ASSERT_EQ(std::system((run_cmd(out, sets) + " > " + dir + ".log 2>&1 & echo $! > " + pid_file).c_str()), 0);
  std::ifstream in(pid_file);
  long pid = 0;
  in >> pid;
  ASSERT_GT(pid, 0);
  const auto start = std::chrono::steady_clock::now();
  auto newest = [&] {
    int best = -1;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir + "/checkpoints", ec)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("coupler-", 0) == 0 && n.size() == 20 && n.substr(17) == ".h5")
        best = std::max(best, std::stoi(n.substr(8, 9)));
    }
    return best;
  };
  while (newest() < window) {
    ASSERT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(300)) << "no checkpoint past " << window;
    ASSERT_EQ(kill(pid_t(pid), 0), 0) << "the run ended before its checkpoint past window " << window;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_EQ(std::system(("kill -" + signal + " " + std::to_string(pid)).c_str()), 0);
  // the solvers see their coupler gone (SIGKILL) or stopping (SIGTERM) and end, flushing their files
  const std::string wait = "for i in $(seq 300); do pgrep -f '" + dir +
                           "/(flume|dem).h5' > /dev/null || exit 0; "
                           "sleep 0.1; done; exit 1";
  EXPECT_EQ(std::system(wait.c_str()), 0) << "the solvers of " << dir << " did not end";
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
}

/// The continued run's rows against the uninterrupted run's: the same count, the same times, and
/// the largest difference of `set` (returned).
double largest_difference(const std::string& ref, const std::string& run, const std::string& file,
                          const std::string& group, const std::string& column) {
  const auto t0 = read(ref + "/" + file, group + "/time"), t1 = read(run + "/" + file, group + "/time");
  const auto a = read(ref + "/" + file, group + "/" + column), b = read(run + "/" + file, group + "/" + column);
  EXPECT_EQ(t0.size(), t1.size()) << file << " " << group;
  EXPECT_EQ(a.size(), b.size()) << file << " " << group << "/" << column;
  if (t0.size() != t1.size() || a.size() != b.size()) return INFINITY;
  double worst = 0;
  for (std::size_t k = 0; k < t0.size(); ++k) worst = std::max(worst, std::abs(t0[k] - t1[k]));
  EXPECT_EQ(worst, 0.0) << file << " " << group << "/time";
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
  return worst;
}

void expect_same_run(const std::string& ref, const std::string& run) {
  const double pos = largest_difference(ref, run, "dem.h5", "/caisson", "position");
  const double vel = largest_difference(ref, run, "dem.h5", "/caisson", "velocity");
  const double p = largest_difference(ref, run, "flume.h5", "/interface", "pressure");
  const double dt = largest_difference(ref, run, "coupling.h5", "/windows", "dt");
  const double F = largest_difference(ref, run, "flume.h5", "/fields", "F");
  std::printf(
      "%s against %s: largest difference /caisson/position %.3g m, velocity %.3g m/s, /interface/pressure "
      "%.3g Pa, /windows/dt %.3g s, /fields/F %.3g\n",
      run.c_str(), ref.c_str(), pos, vel, p, dt, F);
  EXPECT_LE(pos, 1e-9);  // the requirement; aimed at 0 (the same bits)
  EXPECT_EQ(pos, 0.0);
  EXPECT_EQ(vel, 0.0);
  EXPECT_EQ(p, 0.0);
  EXPECT_EQ(dt, 0.0);
  EXPECT_EQ(F, 0.0);
}

struct Restart : ::testing::Test {
  static void SetUpTestSuite() {
    const Result r = sh(run_cmd("ref", ""));
    ASSERT_EQ(r.code, 0) << r.output;
  }
};

TEST_F(Restart, KilledCouplerContinuesToTheSameCaissonMotion) {
  interrupt_after("killed", "", 200, "9");
  const auto kept = cosim::h5::read(kOut + "/killed/coupling.h5", "/windows/time", nullptr);
  const auto rows = cosim::h5::read(kOut + "/killed/dem.h5", "/caisson/time", nullptr);
  const Result r = sh(restart_cmd("killed", ""));
  ASSERT_EQ(r.code, 0) << r.output;
  std::printf("killed with %zu windows in coupling.h5 and /caisson rows to t = %.4g s on disk; continued\n",
              kept.size(), rows.empty() ? 0.0 : rows.back());
  expect_same_run("ref", "killed");
  check_layout("killed");
}

TEST_F(Restart, TerminatedRunContinuesToTheSameCaissonMotion) {
  interrupt_after("terminated", "", 100, "TERM");
  const Result r = sh(restart_cmd("terminated", ""));
  ASSERT_EQ(r.code, 0) << r.output;
  expect_same_run("ref", "terminated");
}

TEST_F(Restart, ImplicitSchemeContinuesToTheSameCaissonMotion) {
  const std::string sets =
      "--set coupling.scheme=implicit --set coupling.added_mass=[0,0,0] --set coupling.max_window=0.01 "
      "--set coupling.checkpoint_interval=10";
  const Result ref = sh(run_cmd("implicit_ref", sets));
  ASSERT_EQ(ref.code, 0) << ref.output;
  interrupt_after("implicit", sets, 20, "9");
  const Result r = sh(restart_cmd("implicit", sets));
  ASSERT_EQ(r.code, 0) << r.output;
  expect_same_run("implicit_ref", "implicit");
}

// The paper's case (superquadric stones, the packed mound, re-cuts on): a run extended from its
// checkpoint (run.end_time raised) against one run straight to the end. Its first restart step
// once crashed the DEM: the checkpoint restored the superquadrics' angle caches but not the
// per-step scratch sized with them.
TEST_F(Restart, ExtendedPaperCaseContinuesToTheSameCaissonMotion) {
  const std::string paper = kSrc + "/cases/takayama2004.toml";
  // one checkpoint, after window 45 (t = 0.031 s at 1 ms windows): before the windows that the first run's end
  // shapes (its last ones are shared out so that none is a sliver), which a longer run does not take
  const std::string sets =
      " --quiet --set coupling.checkpoint_interval=45 --set output.flush_interval=0.2 --set coupling.max_window=0.001";
  auto run = [&](const std::string& out, double end) {
    std::filesystem::remove_all(kOut + "/" + out);
    return sh(kBin + "/coupler run " + paper + " --out " + kOut + "/" + out + sets +
              " --set run.end_time=" + std::to_string(end));
  };
  Result r = run("paper_ref", 0.07);
  ASSERT_EQ(r.code, 0) << r.output;
  r = run("paper_extended", 0.045);  // the rows past the checkpoint are dropped by the restart
  ASSERT_EQ(r.code, 0) << r.output;
  r = sh(kBin + "/coupler run " + paper + " --restart " + kOut + "/paper_extended" + sets + " --set run.end_time=0.07");
  ASSERT_EQ(r.code, 0) << r.output;
  expect_same_run("paper_ref", "paper_extended");
}

// A caisson that has slid by whole cells before the checkpoint: pushed shoreward (1.5 kN/m for
// 0.15 s, more than the friction 0.5 x its 1.6 kN/m submerged weight), it is re-cut by one cell at
// 0.095 s and another at 0.205 s; the checkpoint after window 300 (about 0.29 s) has the flume's
// cells two cells from the drawn outline. The handshake compares the panels as drawn, so the
// restart couples again (it once failed there: the flume handed over its re-cut panels, 0.04 m
// from the DEM's drawn caisson) and continues to the same bits.
TEST_F(Restart, RunContinuesAcrossReCutsToTheSameCaissonMotion) {
  const std::string sets =
      "--set flume.caisson.recut=true --set 'dem.body[0].force_history=[[0,1500,0,0],[0.15,1500,0,0],[0.151,0,0,0]]'";
  Result r = sh(run_cmd("recut_ref", sets));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto offset = read("recut_ref/flume.h5", "/interface/offset");
  ASSERT_GE(offset.size(), 2u);
  EXPECT_NEAR(offset[offset.size() - 2], 0.04, 1e-9) << "the push no longer re-cuts the caisson twice";
  std::filesystem::remove_all(kOut + "/recut");
  r = sh(run_cmd("recut", sets + " --set run.end_time=0.35"));  // the rows past window 300 are dropped
  ASSERT_EQ(r.code, 0) << r.output;
  r = sh(restart_cmd("recut", sets));
  ASSERT_EQ(r.code, 0) << r.output;
  expect_same_run("recut_ref", "recut");
}

// A branch (`--restart RUN/ --out NEW/`) with other coupling numerics: RUN/ is copied and left as
// it was, NEW/ has RUN's rows to the checkpoint bit for bit and then its own windows (0.5 ms instead
// of 1 ms). The settling caisson at 0.5 s moves by less than 1 % of its settlement between the two
// window sizes (the coupling_window study: 0.1 % at 1 ms, README studies).
TEST_F(Restart, BranchTakesOtherNumericsFromTheCheckpointAndLeavesTheRun) {
  const auto ref_windows = read("ref/coupling.h5", "/windows/time");
  std::filesystem::remove_all(kOut + "/branch");
  const Result r = sh(restart_cmd("ref", "--out " + kOut + "/branch --set coupling.max_window=0.0005"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(read("ref/coupling.h5", "/windows/time").size(), ref_windows.size());  // the run is untouched
  const auto t0 = read("ref/dem.h5", "/caisson/time"), t1 = read("branch/dem.h5", "/caisson/time");
  const auto p0 = read("ref/dem.h5", "/caisson/position"), p1 = read("branch/dem.h5", "/caisson/position");
  const auto wt = read("branch/coupling.h5", "/windows/time"), wdt = read("branch/coupling.h5", "/windows/dt");
  ASSERT_FALSE(t0.empty());
  ASSERT_FALSE(t1.empty());
  ASSERT_EQ(p0.size(), 3 * t0.size());
  ASSERT_EQ(p1.size(), 3 * t1.size());
  // the last checkpoint of a 0.5 s run at 1 ms windows is after window 500: rows before t = 0.45 s
  // are the run's own
  std::size_t same = 0;
  for (std::size_t k = 0; k < std::min(t0.size(), t1.size()) && t0[k] < 0.45; ++k, ++same) {
    ASSERT_EQ(t0[k], t1[k]);
    ASSERT_EQ(p0[3 * k + 1], p1[3 * k + 1]) << "t = " << t0[k];
  }
  EXPECT_GT(same, 0u);
  std::size_t fine = 0;
  for (std::size_t k = 0; k < wt.size(); ++k)
    if (wt[k] > 0.46) fine += wdt[k] <= 0.0005 * (1 + 1e-9);
  EXPECT_GT(fine, 0u) << "no 0.5 ms windows after the checkpoint";
  const double y0 = p0[p0.size() - 2], y1 = p1[p1.size() - 2];
  std::printf("settlement at %.4g s: %.6g m at 1 ms windows, %.6g m branched to 0.5 ms at the checkpoint\n", t1.back(),
              y0, y1);
  EXPECT_NEAR(y1, y0, 0.01 * std::abs(y0));
  // a branch into a folder that holds something is refused
  const Result again = sh(restart_cmd("ref", "--out " + kOut + "/branch"));
  EXPECT_EQ(again.code, 2) << again.output;
  EXPECT_NE(again.output.find("is not empty"), std::string::npos) << again.output;
}

TEST_F(Restart, RefusesWhatItCannotContinue) {
  // a folder without checkpoints
  std::filesystem::create_directories(kOut + "/empty");
  Result r = sh(restart_cmd("empty", ""));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("empty/checkpoints: no checkpoint"), std::string::npos) << r.output;
  // another case (only run.end_time may change)
  r = sh(restart_cmd("ref", "--set flume.wave.height=0.07"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("of another case: flume.wave.height = 0.07 (the checkpoint's: "), std::string::npos)
      << r.output;  // the key that differs, with both values
  // a damaged checkpoint, named
  std::filesystem::copy(kOut + "/ref", kOut + "/damaged", std::filesystem::copy_options::recursive);
  std::string newest;
  for (const auto& e : std::filesystem::directory_iterator(kOut + "/damaged/checkpoints"))
    if (e.path().filename().string().rfind("coupler-", 0) == 0) newest = std::max(newest, e.path().string());
  ASSERT_FALSE(newest.empty());
  std::filesystem::resize_file(newest, 100);
  r = sh(restart_cmd("damaged", ""));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(newest), std::string::npos) << r.output;
}

}  // namespace
