// Guards of the DEM against input and states it must not run on:
// - two discs at one point: the contact has no centre line; a step must stay finite and push the
//   pair apart with the spring force k_n (R_i + R_j) along a fixed direction (eq. 13, delta = R_i + R_j);
// - overlaps at the start above dem.initial_overlap_limit are found (start_overlap.hpp), except
//   between discs restarted from a dem.h5 (they carry their springs);
// - a non-finite position, velocity or force is found and named, and the `dem` executable stops
//   with exit 1 before it writes one (dem.h5 stays readable and finite);
// - a stone that falls past every support is parked, with a warning (`dem run`).
#include <gtest/gtest.h>

#include "../common/scratch.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "../common/h5_checks.hpp"
#include "../common/run_command.hpp"
#include "cosim/h5.hpp"
#include "scenes.hpp"
#include "simulation.hpp"
#include "start_overlap.hpp"

namespace {

using namespace dem;

const std::string kSrc = COSIM_SOURCE_DIR, kBin = COSIM_BIN_DIR;
const std::string kOut = cosim::test::scratch_dir("dem_guards").string();

PairLaw law() {
  PairLaw L = table1_rubble_rubble();  // k_n 6.2e3 N/m
  return L;
}

TEST(DemGuards, CoincidentDiscsGetAFiniteSpringForceAlongX) {
  Scene s = two_material_scene(law(), 2e-5, 0.0, 0.0);
  const double d = 0.03;
  s.add_disc(1.0, 0.1, d, 0);
  s.add_disc(1.0, 0.1, d, 0);
  Simulation sim(std::move(s));
  sim.step();
  const Particles& p = sim.particles();
  ASSERT_TRUE(sim.state_is_finite()) << sim.first_non_finite();
  // delta = R_i + R_j = d: f_n = k_n d (the dashpot sees no relative velocity), i pushed to -x.
  const double f = law().k_n * d;
  EXPECT_NEAR(p.fx[0], -f, 1e-9 * f);
  EXPECT_NEAR(p.fx[1], f, 1e-9 * f);
  EXPECT_EQ(p.fy[0], 0.0);
  EXPECT_LT(p.x[0], 1.0);
  EXPECT_GT(p.x[1], 1.0);
  EXPECT_EQ(p.vx[0] + p.vx[1], 0.0);  // momentum kept
}

TEST(DemGuards, StartOverlapsAreFoundLargestFirst) {
  Scene s = two_material_scene(law(), 2e-5, 0.0, 0.0);
  s.add_wall(-1.0, 0.0, 3.0, 0.0, 1);
  s.add_disc(0.0, 0.5, 0.02, 0);    // 0 and 1: 20 % of 0.02 m
  s.add_disc(0.016, 0.5, 0.02, 0);  //
  s.add_disc(1.0, 0.5, 0.03, 0);    // 2 and 3: one point, 100 %
  s.add_disc(1.0, 0.5, 0.02, 0);    //
  s.add_disc(2.0, 0.009, 0.02, 0);  // 4 on the wall: 0.001 m = 5 % of 0.02 m
  s.add_disc(2.5, 0.5, 0.02, 0);    // 5 and 6: 1 % of 0.02 m
  s.add_disc(2.5198, 0.5, 0.02, 0);
  const auto all = start_overlaps(s, 0.0, 0);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].i, 2);
  EXPECT_EQ(all[0].j, 3);
  EXPECT_NEAR(all[0].ratio, 1.25, 1e-12);  // (0.015 + 0.01) / 0.02
  EXPECT_NEAR(all[1].ratio, 0.2, 1e-12);
  EXPECT_EQ(all[2].i, 4);
  EXPECT_EQ(all[2].j, -1);
  EXPECT_EQ(all[2].wall, 0);
  EXPECT_NEAR(all[2].ratio, 0.05, 1e-12);
  EXPECT_NEAR(all[3].ratio, 0.01, 1e-9);
  EXPECT_EQ(start_overlaps(s, 0.1, 0).size(), 2u);  // above the limit only
  // discs 0-4 restarted from a dem.h5: their pairs and their wall contacts are not checked,
  // 5-6 (from the case) still are
  const auto restarted = start_overlaps(s, 0.0, 5);
  ASSERT_EQ(restarted.size(), 1u);
  EXPECT_EQ(restarted[0].i, 5);
  // one restarted disc and one from the case: checked
  EXPECT_EQ(start_overlaps(s, 0.0, 3).size(), 3u);
}

TEST(DemGuards, MembersOfOneBodyDoNotCount) {
  Scene s = two_material_scene(law(), 2e-5, 0.0, 0.0);
  // the rectangle body's base row overlaps by half a diameter, by design
  add_rectangle_body(s, "box", 0.0, 1.0, 0.4, 0.4, 0.02, 0, 280.0, 0.2, 1.2, 280.0 * 0.32 / 12);
  EXPECT_TRUE(start_overlaps(s, 0.0, 0).empty());
}

TEST(DemGuards, NonFiniteStateIsNamed) {
  Scene s = two_material_scene(law(), 2e-5, 0.0, -9.81);
  s.add_disc(0.0, 0.5, 0.02, 0);
  s.add_disc(1.0, 0.5, 0.02, 0);
  Simulation sim(std::move(s));
  sim.step();
  EXPECT_TRUE(sim.state_is_finite());
  EXPECT_EQ(sim.first_non_finite(), "");
  sim.scene().particles.vy[1] = std::nan("");
  EXPECT_FALSE(sim.state_is_finite());
  EXPECT_EQ(sim.first_non_finite().rfind("particle 1: vy = ", 0), 0u) << sim.first_non_finite();
  sim.scene().particles.vy[1] = 0.0;
  sim.scene().particles.fx[0] = INFINITY;
  EXPECT_FALSE(sim.state_is_finite());
  EXPECT_EQ(sim.first_non_finite().rfind("particle 0: fx = inf", 0), 0u) << sim.first_non_finite();
}

TEST(DemGuards, ExecutableRefusesCoincidentDiscs) {
  // README's example: the restitution case with disc 2 moved onto the fixed disc 1
  const auto r = cosim::test::run_command(kBin + "/dem run " + kSrc +
                                          "/cases/verification/restitution.toml --quiet --set 'dem.disc[2].y=0.1' "
                                          "--out " +
                                          kOut + "/coincident/dem.h5");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("particle 1 (disc"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("particle 2 (disc"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("100.0 % of the smaller diameter"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dem.initial_overlap_limit"), std::string::npos) << r.output;
  // the limit raised above 100 %: it runs, and the step at zero distance stays finite
  const auto ok = cosim::test::run_command(kBin + "/dem run " + kSrc +
                                           "/cases/verification/restitution.toml --quiet --set 'dem.disc[2].y=0.1' "
                                           "--set dem.initial_overlap_limit=1 --set run.end_time=0.01 --out " +
                                           kOut + "/coincident/dem.h5");
  EXPECT_EQ(ok.code, 0) << ok.output;
  std::vector<std::uint64_t> dims;
  const auto state = cosim::h5::read(kOut + "/coincident/dem.h5", "/particles/state", &dims);
  for (double v : state) ASSERT_TRUE(std::isfinite(v));
}

TEST(DemGuards, ExecutableStopsARunawayBeforeWritingIt) {
  // a force of 1e299 N on the caisson: speeds overflow within 50 steps
  const std::string out = kOut + "/runaway/dem.h5";
  const auto r = cosim::test::run_command(kBin + "/dem run " + kSrc +
                                          "/cases/verification/sliding_block.toml --quiet --set "
                                          "'dem.body[0].force=[1e299,1e299,0]' --set run.end_time=0.01 --out " +
                                          out);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("step "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("t = "), std::string::npos) << r.output;
  cosim::test::expect_finite_datasets(
      out, {"/particles/state", "/caisson/position", "/caisson/velocity", "/diagnostics/kinetic_energy"});
  EXPECT_FALSE(cosim::h5::exists(out, "/restart/velocity"));  // a non-finite state is no restart
}

// A disc beside the end of the only wall has nothing under it: it falls past every support
// and, left alone, would be at y = -4.9 m after 1 s (the paper's case lost stones so: they fell
// to y = -390 m in 11 s, the neighbour grid stretched over the fall and the DEM ran 3x slower).
// dem run parks it 0.1 m below the wall (fixed, at rest), warns once and counts it; the disc on
// the wall is not touched.
TEST(DemGuards, AStoneThatFallsOutOfTheSceneIsParked) {
  std::filesystem::create_directories(kOut + "/fall");
  const std::string toml = kOut + "/fall/case.toml", out = kOut + "/fall/dem.h5";
  std::ofstream(toml) << "[run]\nend_time = 1.0\n[dem]\ndt = 2e-5\n"
                         "[[dem.wall]]\npoints = [0.0, 0.0, 1.0, 0.0]\n"
                         "[[dem.disc]]\nx = 0.5\ny = 0.01\ndiameter = 0.02\n"
                         "[[dem.disc]]\nx = 1.5\ny = 0.01\ndiameter = 0.02\n";
  const auto r = cosim::test::run_command(kBin + "/dem run " + toml + " --quiet --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("particle 1 (x 1.5 m"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("has fallen past every wall and fixed particle (the lowest at y = 0 m)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("1 particle fell out of the scene and was parked below y = 0 m"), std::string::npos)
      << r.output;
  std::vector<std::uint64_t> dims;
  const auto state = cosim::h5::read(out, "/particles/state", &dims);  // (snapshots, N, 3): x, y, theta
  ASSERT_EQ(dims.size(), 3u);
  const std::size_t last = (dims[0] - 1) * dims[1] * 3;
  const double y_on_wall = state[last + 1], y_fallen = state[last + 3 + 1];
  std::printf("at 1 s: the disc on the wall at y = %.6f m, the fallen one parked at y = %.4f m\n", y_on_wall, y_fallen);
  EXPECT_NEAR(y_on_wall, 0.01, 0.002);  // resting on the wall, sunk by its weight
  EXPECT_LT(y_fallen, -0.1);            // below the margin: 10 radii, at least 0.1 m
  EXPECT_GT(y_fallen, -0.15);           // and stopped there, not at -4.9 m
  const auto ke = cosim::h5::read(out, "/diagnostics/kinetic_energy", nullptr);
  ASSERT_FALSE(ke.empty());
  EXPECT_LT(ke.back(), 1e-6);  // both at rest
  const auto flags = cosim::h5::read(out, "/restart/flags", nullptr);
  ASSERT_EQ(flags.size(), 2u);
  EXPECT_EQ(flags[1], 1.0 + 4.0);  // fixed | fallen
}

}  // namespace
