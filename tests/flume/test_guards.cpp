// Guards of the flume:
// - the pressure solve on a tolerance that doubles cannot reach stops at the round-off floor
//   eps || |A| |p| + |b| || (Higham, Accuracy and Stability of Numerical Algorithms, 2002, ch. 7:
//   no residual computed in floating point falls below it) and says so, instead of failing;
// - a NaN or Inf in b, p or the state is found at once, not after max_iterations, and the run
//   stops naming the cell, the step and the time; `flume run` writes no non-finite value and
//   leaves flume.h5 readable.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "../common/h5_checks.hpp"
#include "../common/run_command.hpp"
#include "cosim/errors.hpp"
#include "cosim/h5.hpp"
#include "flume/poisson.hpp"
#include "poisson_scenes.hpp"
#include "scenes.hpp"

namespace {

using namespace flume;

const std::string kSrc = COSIM_SOURCE_DIR, kBin = COSIM_BIN_DIR;
const std::string kOut = std::filesystem::temp_directory_path() / ("flume_guards_" + std::to_string(getpid()));

#ifndef FLUME_FINE_GRID

/// Water under air in a closed box (singular).
Stencil closed_two_phase(int nx, int ny) { return test::water_under_air(nx, ny, false); }

std::vector<double> random_rhs(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> b(n);
  for (auto& x : b) x = U(rng);
  return b;
}

TEST(FlumeGuards, ToleranceBelowRoundOffStopsAtTheFloor) {
  // 1e-20: CG's recursive residual would go on below it, but b - A p computed in doubles cannot
  // fall below the floor (1.7e-12 here: p ~ 1000 b with water's 1/rho). The solve stops where it
  // stalls, reports b - A p and says it is at the floor; the answer is the converged one.
  const int nx = 128, ny = 64;
  const Stencil A = closed_two_phase(nx, ny);
  std::vector<double> b = random_rhs(nx * ny, 3), p(nx * ny, 0.0);
  PoissonSolver s("mg-cg");
  const SolveStats st = s.solve(A, b, p, 1e-20, 500);
  std::printf("tolerance 1e-20: residual %.3g after %d iterations, floor %.3g, %d restarts\n", st.residual,
              st.iterations, st.floor, st.restarts);
  EXPECT_TRUE(st.at_floor);
  EXPECT_GT(st.floor, 5e-13);
  EXPECT_LT(st.floor, 5e-12);
  EXPECT_LE(st.residual, PoissonSolver::kFloorFactor * st.floor);
  EXPECT_GT(st.residual, 1e-14);  // b - A p, not the recursive residual
  EXPECT_LT(st.iterations, 60);
  std::vector<double> b2 = random_rhs(nx * ny, 3), p2(nx * ny, 0.0);
  s.solve(A, b2, p2, 1e-12, 500);
  double m = 0, m2 = 0, scale = 0;
  for (int k = 0; k < nx * ny; ++k) m += p[k], m2 += p2[k], scale = std::max(scale, std::abs(p2[k]));
  for (int k = 0; k < nx * ny; ++k) ASSERT_NEAR(p[k] - m / (nx * ny), p2[k] - m2 / (nx * ny), 1e-9 * scale);
}

TEST(FlumeGuards, TooFewIterationsFailNamingTheKeys) {
  const Stencil A = closed_two_phase(64, 32);
  std::vector<double> b = random_rhs(64 * 32, 5), p(64 * 32, 0.0);
  PoissonSolver s("mg-cg");
  try {
    s.solve(A, b, p, 1e-10, 2);
    FAIL() << "two iterations cannot reach 1e-10";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("did not converge in 2 iterations"), std::string::npos) << m;
    EXPECT_NE(m.find("flume.solver.max_iterations"), std::string::npos) << m;
    EXPECT_NE(m.find("flume.solver.tolerance = 1e-10"), std::string::npos) << m;
  }
}

TEST(FlumeGuards, NonFiniteRightHandSideReturnsAtOnce) {
  const Stencil A = closed_two_phase(64, 32);
  std::vector<double> b = random_rhs(64 * 32, 5), p(64 * 32, 0.0);
  b[100] = std::nan("");
  PoissonSolver s("mg-cg");
  const SolveStats st = s.solve(A, b, p, 1e-10, 500);
  EXPECT_FALSE(st.finite);
  EXPECT_EQ(st.iterations, 0);
}

TEST(FlumeGuards, AnOpenTopLetsInAirNotWater) {
  // The dam-break column reaching the top of the tank (y = 0.4672 m) under an open top: as it
  // falls, the top faces above it draw in. What comes in must be air. With the top row's own F
  // taken as the inflow's (the default of a side), the falling column poured water in from the
  // atmosphere: +3.2 m^2 per m in the paper's one-way run after 26 s. The tank's other sides are
  // walls, so the water volume must stay the initial one to round-off while air flows in.
  Flume fl(test::case_config("cases/verification/dambreak.toml",
                             {"flume.grid.refine=1", "flume.boundary.top=open", "flume.initial_box[0].y1=0.4672"}));
  const double v0 = fl.water_volume();
  double drawn_in = 0;  // air volume drawn in through the top: the top faces' inflow
  const Grid& g = fl.grid();
  for (int k = 0; k < 40; ++k) {
    fl.step();
    for (int i = 0; i < g.nx; ++i) drawn_in += std::max(0.0, -fl.fields().v[g.fy(i, g.ny)]) * g.dx[i] * fl.last().dt;
  }
  std::printf("after %.3f s: water volume %.12g m^2 (initial %.12g), inflow %.3g m^2, air drawn in %.3g m^2\n",
              fl.time(), fl.water_volume(), v0, fl.inflow_total(), drawn_in);
  EXPECT_GT(drawn_in, 1e-4);  // the column has fallen: the top did draw in
  EXPECT_NEAR(fl.inflow_total(), 0.0, 1e-12);
  EXPECT_NEAR(fl.water_volume(), v0, 1e-9 * v0);
}

TEST(FlumeGuards, NaNInTheStateStopsTheStepNamingTheCell) {
  Flume fl(test::case_config("cases/verification/dambreak.toml", {"flume.grid.refine=1"}));
  for (int k = 0; k < 5; ++k) fl.step();
  EXPECT_TRUE(fl.state_is_finite());
  EXPECT_EQ(fl.first_non_finite(), "");
  const Grid& g = fl.grid();
  fl.fields().p[g.c(7, 3)] = INFINITY;
  EXPECT_FALSE(fl.state_is_finite());
  const std::string expected = "p = inf in the cell i 7, j 3";
  EXPECT_EQ(fl.first_non_finite().rfind(expected, 0), 0u) << fl.first_non_finite();
  try {
    fl.step();
    FAIL() << "a step from an infinite pressure must stop";
  } catch (const cosim::RunError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("step 6"), std::string::npos) << m;
    EXPECT_NE(m.find("t = "), std::string::npos) << m;
    EXPECT_NE(m.find(expected), std::string::npos) << m;
  }
}

TEST(FlumeGuards, RunStopsBeforeWritingNaN) {
  // COSIM_POISON_STEP=N puts a NaN into one face velocity after step N (flume/run.cpp)
  const std::string out = kOut + "/poisoned/flume.h5";
  const auto r = cosim::test::run_command("COSIM_POISON_STEP=30 " + kBin + "/flume run " + kSrc +
                                          "/cases/verification/dambreak.toml --quiet --out " + out);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("step 31"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not finite"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" in the cell i "), std::string::npos) << r.output;
  cosim::test::expect_finite_datasets(out, {"/fields/F", "/fields/u", "/fields/v", "/fields/p", "/diagnostics/volume",
                                            "/diagnostics/poisson_residual", "/probes/eta"});

  std::vector<std::uint64_t> dims;
  EXPECT_EQ(cosim::h5::read(out, "/diagnostics/volume", &dims).size(), 30u);  // every step before the NaN
  std::filesystem::remove_all(kOut);
}

#else  // FLUME_FINE_GRID: the dam break at a/640, 8.4 million cells, 2 steps (26 s, 3.6 GB)

TEST(FlumeGuards, FineGridRunsToTheRoundOffFloor) {
  // It stopped at the first step with "did not converge in 500 iterations": CG's residual stalls
  // at 5.2e-10 against the tolerance 1e-10, b - A p is 1.2e-9, the round-off floor 2.9e-9.
  const std::string out = kOut + "/fine/flume.h5";
  const auto r = cosim::test::run_command(kBin + "/flume run " + kSrc +
                                          "/cases/verification/dambreak.toml --set flume.grid.refine=64 --set "
                                          "run.end_time=0.0002 --out " +
                                          out);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("stopped at the round-off floor"), std::string::npos) << r.output;
  std::vector<std::uint64_t> dims;
  const auto it = cosim::h5::read(out, "/diagnostics/poisson_iterations", &dims);
  const auto res = cosim::h5::read(out, "/diagnostics/poisson_residual", &dims);
  ASSERT_EQ(res.size(), 2u);
  for (std::size_t k = 0; k < res.size(); ++k) {
    std::printf("step %zu: %g iterations, relative residual %.3g\n", k + 1, it[k], res[k]);
    EXPECT_LE(it[k], 40);
    EXPECT_LE(res[k], 3e-9);  // the floor measured at the first step
  }
  std::filesystem::remove_all(kOut);
}

#endif

}  // namespace
