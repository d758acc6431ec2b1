// The DEM verification cases run from the command line, as a user runs them, and check
// themselves with their scripts (tools/dem_restitution.py, tools/dem_incline.py: analytic
// restitution and contact duration, slope accelerations, REFERENCES 6.1-6.2, each within the
// bound stated at its test); dem.h5 is checked against the layout of DESIGN.md section 4; a time
// step above the stability limit is refused with both numbers, or limited when the case says so.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cosim/h5.hpp"
#include "dem_cli.hpp"

namespace {

using namespace dem_cli;

// Restitution: measured within 1.1e-3 of the analytic e (the impact's phase within the step, README
// "Known limits") and 7.2e-4 of t_c (from the series every 1e-4 s: one interval is 1.7e-3 of the
// paper divider's t_c, 2.3e-3 of the clamp's); bound 3e-3.
TEST(DemCases, RestitutionPaperDivider) {
  const std::string report =
      run_and_check("restitution.toml", "rest/dem.h5", "dem_restitution.py", "", "--check --tol 3e-3");
  EXPECT_NE(report.find("divider paper"), std::string::npos);
  // Table 1's soft springs: the peak overlap (17 % of the diameter) is reported, even with --quiet
  const Result run = sh(dem_run("restitution.toml", "rest/dem.h5"));
  EXPECT_NE(run.output.find("warning: overlap"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("largest overlap 17."), std::string::npos) << run.output;
  EXPECT_TRUE(std::filesystem::exists(kOut + "/rest/dem.xmf"));
  check_layout("rest/dem.h5");
}

TEST(DemCases, RestitutionClamp) {
  const std::string report =
      run_and_check("restitution.toml", "rest_clamp/dem.h5", "dem_restitution.py",
                    "--set 'dem.pair[0].divider=clamp' --set 'dem.pair[1].divider=clamp'", "--check --tol 3e-3");
  EXPECT_NE(report.find("divider clamp"), std::string::npos);
}

// Incline: measured within 3.1e-9 (the free disc rolling) and 1e-11 (sliding) of the analytic
// accelerations; bound 3e-8 (the script's default, 0.5 %, would let a friction coefficient 0.2 % off through).
TEST(DemCases, Incline) {
  const std::string report =
      run_and_check("incline.toml", "incline/dem.h5", "dem_incline.py", "", "--check --tol 3e-8");
  EXPECT_NE(report.find("clump20"), std::string::npos);
  check_layout("incline/dem.h5");
}

TEST(DemCases, RestartFromDemH5ContinuesTheRun) {
  // 0.15 s in one run, or 0.03 s (disc 0 mid-impact) then 0.12 s from that run's dem.h5: the
  // same final state (positions, half-step velocities and flags are restored; these impacts are
  // head-on, so no tangential spring is lost).
  ASSERT_EQ(sh(dem_run("restitution.toml", "whole/dem.h5")).code, 0);
  ASSERT_EQ(sh(dem_run("restitution.toml", "first/dem.h5", "--set run.end_time=0.03")).code, 0);
  std::ifstream in(kSrc + "/cases/verification/restitution.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string c = text.str();
  c = c.substr(0, c.find("# disc 0:"));  // materials, pairs, wall; no discs
  c += "[dem.particles]\nfile = \"" + kOut + "/first/dem.h5\"\n";
  c.replace(c.find("end_time = 0.15"), 15, "end_time = 0.12");
  std::ofstream(kOut + "/second.toml") << c;
  const Result r = sh(kBin + "/dem run " + kOut + "/second.toml --quiet --out " + kOut + "/second/dem.h5");
  ASSERT_EQ(r.code, 0) << r.output;
  std::vector<std::uint64_t> a_dims, b_dims;
  const auto a = cosim::h5::read(kOut + "/whole/dem.h5", "/particles/state", &a_dims);
  const auto b = cosim::h5::read(kOut + "/second/dem.h5", "/particles/state", &b_dims);
  ASSERT_EQ(a_dims[1], b_dims[1]);
  const std::size_t n = 3 * a_dims[1], la = a.size() - n, lb = b.size() - n;
  double worst = 0;
  for (std::size_t k = 0; k < n; ++k) worst = std::max(worst, std::abs(a[la + k] - b[lb + k]));
  std::printf("restart mid-impact: largest difference from the straight run %.1e\n", worst);
  // measured: identical to the bit; bound 1e-15 (m, m/s)
  for (std::size_t k = 0; k < n; ++k) EXPECT_NEAR(a[la + k], b[lb + k], 1e-15) << k;
}

TEST(DemCases, RestartOfAPileKeepsItsTangentialSprings) {
  // 1,000 discs of the packing benchmark: 0.4 s in one run, or 0.3 s then 0.1 s from that run's
  // dem.h5. Positions, velocities and the tangential springs are restored and the contact list
  // is kept in (i, j) order, so the two agree to round-off although the pile is chaotic.
  ASSERT_EQ(sh("/usr/bin/python3 " + kSrc + "/tools/dem_gen_box.py 1000 " + kOut + "/box1000.csv").code, 0);
  const std::string box = " --set dem.particles.file=" + kOut + "/box1000.csv" +
                          " --set 'dem.wall[0].points=[-1.0, 0.0, 4.044056, 0.0]'" +
                          " --set 'dem.wall[2].points=[4.044056, -1.0, 4.044056, 10.0]'";
  auto pack = [&](const std::string& out, const std::string& sets) {
    return sh(kBin + "/dem run " + kSrc + "/cases/bench/packing.toml --quiet --out " + kOut + "/" + out + sets);
  };
  ASSERT_EQ(pack("pile_whole.h5", box).code, 0);
  ASSERT_EQ(pack("pile_first.h5", box + " --set run.end_time=0.3").code, 0);
  const Result r =
      pack("pile_second.h5", " --set dem.particles.file=" + kOut + "/pile_first.h5 --set run.end_time=0.1" +
                                 " --set 'dem.wall[0].points=[-1.0, 0.0, 4.044056, 0.0]'" +
                                 " --set 'dem.wall[2].points=[4.044056, -1.0, 4.044056, 10.0]'");
  ASSERT_EQ(r.code, 0) << r.output;
  std::vector<std::uint64_t> dims;
  EXPECT_GT(cosim::h5::read(kOut + "/pile_first.h5", "/restart/contacts", &dims).size(), 3000u);  // springs saved
  const auto a = cosim::h5::read(kOut + "/pile_whole.h5", "/particles/state", &dims);
  const auto b = cosim::h5::read(kOut + "/pile_second.h5", "/particles/state", nullptr);
  const std::size_t n = 3 * dims[1];
  double worst = 0;
  for (std::size_t k = 0; k < n; ++k) worst = std::max(worst, std::abs(a[a.size() - n + k] - b[b.size() - n + k]));
  std::printf("restart of the pile: largest difference from the straight run %.1e\n", worst);
  EXPECT_LT(worst, 1e-15);  // measured: identical to the bit
}

TEST(DemCases, SuperquadricShapesAreWrittenAndReadBack) {
  // The heap's stones (a CSV id,x,y,theta,a,b,n) run 0.1 s; dem.h5 holds /particles/shape = a, b, n
  // as the CSV gives them; a run started from that dem.h5 has the same shapes and starts where
  // the first ended (positions and angles to the bit, as written).
  const std::string sets = "--set run.end_time=0.1";
  ASSERT_EQ(sh(dem_run("superquadric_heap.toml", "sq_first.h5", sets)).code, 0);
  check_layout("sq_first.h5");
  std::vector<std::uint64_t> dims;
  const std::vector<double> shape = cosim::h5::read(kOut + "/sq_first.h5", "/particles/shape", &dims);
  ASSERT_EQ(dims[0], 360u);
  std::ifstream csv(kSrc + "/cases/verification/superquadric_heap_stones.csv");
  std::string line;
  std::size_t row = 0;
  while (std::getline(csv, line))
    if (!line.empty() && std::isdigit(static_cast<unsigned char>(line[0]))) {
      double v[7];
      std::replace(line.begin(), line.end(), ',', ' ');
      std::istringstream(line) >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5] >> v[6];
      EXPECT_EQ(shape[3 * row], v[4]);
      EXPECT_EQ(shape[3 * row + 1], v[5]);
      EXPECT_EQ(shape[3 * row + 2], v[6]);
      ++row;
    }
  EXPECT_EQ(row, 360u);
  const Result r = sh(dem_run("superquadric_heap.toml", "sq_second.h5",
                              "--set run.end_time=0.01 --set dem.particles.file=" + kOut + "/sq_first.h5"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(cosim::h5::read(kOut + "/sq_second.h5", "/particles/shape", nullptr), shape);
  const std::vector<double> end = cosim::h5::read(kOut + "/sq_first.h5", "/particles/state", &dims);
  const std::vector<double> start = cosim::h5::read(kOut + "/sq_second.h5", "/particles/state", nullptr);
  const std::size_t last = (dims[0] - 1) * 360 * 3;
  for (std::size_t k = 0; k < 360 * 3; ++k) ASSERT_EQ(start[k], end[last + k]) << k;
}

TEST(DemCases, SuperquadricHeapStandsSteeperThanDiscs) {
  // Verification (COSIM_VERIFICATION=1, ctest label verification; about 15 s): 360 angular stones
  // (n = 4, b/a 0.7) and 360 discs of the same areas poured from the same hopper; the stones' heap
  // stands steeper than the discs' by more than 3 degrees (tools/dem_heap.py). Measured: stones
  // 20.7 deg (flanks 18.0, 23.5), discs 5.4 deg (6.7, 4.2; 88 discs rolled away from the heap).
  if (!std::getenv("COSIM_VERIFICATION")) GTEST_SKIP() << "verification: set COSIM_VERIFICATION=1";
  ASSERT_EQ(sh(dem_run("superquadric_heap.toml", "heap_stones.h5")).code, 0);
  ASSERT_EQ(
      sh(dem_run("superquadric_heap.toml", "heap_discs.h5", "--set dem.particles.file=superquadric_heap_discs.csv"))
          .code,
      0);
  const Result r = sh("/usr/bin/python3 " + kSrc + "/tools/dem_heap.py " + kOut + "/heap_stones.h5 " + kOut +
                      "/heap_discs.h5 --check");
  std::printf("%s", r.output.c_str());
  EXPECT_EQ(r.code, 0) << r.output;
}

TEST(DemCases, TimeStepAboveTheLimitIsRefusedOrLimited) {
  // restitution.toml: critical step 9.42e-3 s (rubble-rubble, tangential mode), dt_safety 0.2
  Result r = sh(dem_run("restitution.toml", "refused.h5", "--set dem.dt=0.005"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("dem.dt"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0.009418"), std::string::npos) << r.output;  // the critical step
  EXPECT_NE(r.output.find("0.001884"), std::string::npos) << r.output;  // the allowed step
  r = sh(dem_run("restitution.toml", "limited.h5",
                 "--set dem.dt=0.005 --set dem.dt_policy=limit --set run.end_time=0.05"));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("dem.dt limited to 0.001884"), std::string::npos) << r.output;
}

TEST(DemCases, BadInputNamesTheKey) {
  const Result r = sh(dem_run("restitution.toml", "bad.h5", "--set 'dem.disc[0].material=granite'"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("granite"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rubble"), std::string::npos) << r.output;  // the defined materials
}

}  // namespace
