// The pressure solve: a variable-coefficient 5-point problem with a density ratio of 1000 (water
// under air), closed (singular) and with a fixed-pressure side; the three solvers agree and the
// multigrid preconditioner keeps CG at a few iterations. Measured (96 x 48): relative residuals
// 3e-11 .. 9.4e-11 for the requested 1e-10, bound 2e-10 (each solver stops on its own estimate);
// MG-CG 7 iterations (Jacobi-CG ~390, IC-CG ~180), bound 12; the solutions agree to 8e-12 of the
// largest |p|, bound 5e-11.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "flume/poisson.hpp"
#include "poisson_scenes.hpp"

using namespace flume;
using flume::test::water_under_air;

namespace {
double residual(const Stencil& A, const std::vector<double>& b, const std::vector<double>& p) {
  std::vector<double> q(p.size());
  A.apply(p.data(), q.data());
  double r = 0, n = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    r += (b[k] - q[k]) * (b[k] - q[k]);
    n += b[k] * b[k];
  }
  return std::sqrt(r / n);
}
}  // namespace

class PoissonCase : public ::testing::TestWithParam<bool> {};

TEST_P(PoissonCase, SolversAgreeAndConverge) {
  const bool open_top = GetParam();
  const int nx = 96, ny = 48;  // not powers of two below 3 levels
  Stencil A = water_under_air(nx, ny, open_top);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> b0(nx * ny);
  for (auto& x : b0) x = U(rng);
  std::vector<std::vector<double>> sol;
  for (const char* kind : {"mg-cg", "jacobi-cg", "eigen-ic-cg", "mg-cg-double"}) {
    PoissonSolver s(kind);
    std::vector<double> b = b0, p(nx * ny, 0.0);
    const SolveStats st = s.solve(A, b, p, 1e-10, 5000);
    std::printf("%s, %s: %d iterations, residual %.2e\n", open_top ? "open top" : "closed", kind, st.iterations,
                residual(A, b, p));
    EXPECT_LE(residual(A, b, p), 2e-10) << kind;
    if (std::string(kind).rfind("mg-cg", 0) == 0) {
      EXPECT_LE(st.iterations, 12) << "multigrid-preconditioned CG";
    }
    if (A.singular) {  // compare up to the constant
      double m = 0;
      for (double x : p) m += x;
      for (double& x : p) x -= m / p.size();
    }
    sol.push_back(p);
  }
  double scale = 0;
  for (double x : sol[0]) scale = std::max(scale, std::abs(x));
  double d1 = 0, d2 = 0, d3 = 0;
  for (std::size_t k = 0; k < sol[0].size(); ++k) {
    d1 = std::max(d1, std::abs(sol[1][k] - sol[0][k]));
    d2 = std::max(d2, std::abs(sol[2][k] - sol[0][k]));
    d3 = std::max(d3, std::abs(sol[3][k] - sol[0][k]));
  }
  std::printf(
      "largest difference from mg-cg: jacobi-cg %.2e, eigen-ic-cg %.2e, mg-cg-double %.2e (of the largest |p|)\n",
      d1 / scale, d2 / scale, d3 / scale);
  for (std::size_t k = 0; k < sol[0].size(); ++k) {
    EXPECT_NEAR(sol[1][k], sol[0][k], 5e-11 * scale);
    EXPECT_NEAR(sol[2][k], sol[0][k], 5e-11 * scale);
    EXPECT_NEAR(sol[3][k], sol[0][k], 5e-11 * scale);
  }
}

INSTANTIATE_TEST_SUITE_P(ClosedAndOpen, PoissonCase, ::testing::Values(false, true));

// The V-cycle in single precision (mg-cg) against the same V-cycle in double (mg-cg-double): CG
// stays in double, so both reach the tolerance and their solutions agree within it; the float
// preconditioner differs from the double one by rounding, which costs CG iterations only where
// the tolerance nears what a float V-cycle resolves. Measured (iterations double / single):
// the 96 x 48 water under air, closed and open, 6/6 at 1e-8 and 8/9, 8/8 at 1e-12; the 128 x 96
// tank with twenty air pockets 27/28 at 1e-8, 30/34 at 1e-10, 33/44 at 1e-12 (on the paper's
// aerated one-way system at 30.36 s: 61/63 at 1e-8, 76/80 at 1e-10). Bounds: at 1e-8, the
// paper's tolerance, at most 1.1x + 1 the double's; at 1e-12 at most 1.5x; solutions within 1e-10
// of the largest |p| at 1e-12.
TEST(Poisson, SinglePrecisionVCycleReachesWhatTheDoubleOneReaches) {
  struct Scene {
    const char* name;
    Stencil A;
  };
  std::vector<Scene> scenes;
  scenes.push_back({"water under air, closed", water_under_air(96, 48, false)});
  scenes.push_back({"water under air, open top", water_under_air(96, 48, true)});
  scenes.push_back({"twenty air pockets", test::bubbly_water(128, 96, 20, 3)});
  for (const Scene& sc : scenes)
    for (const double tol : {1e-8, 1e-10, 1e-12}) {
      const int N = sc.A.nx * sc.A.ny;
      std::mt19937 rng(11);
      std::uniform_real_distribution<double> U(-1, 1);
      std::vector<double> b0(N);
      for (auto& x : b0) x = U(rng);
      std::vector<double> p[2];
      int iterations[2] = {0, 0};
      const char* kinds[2] = {"mg-cg-double", "mg-cg"};
      for (int k = 0; k < 2; ++k) {
        PoissonSolver s(kinds[k]);
        std::vector<double> b = b0;
        p[k].assign(N, 0.0);
        const SolveStats st = s.solve(sc.A, b, p[k], tol, 500);
        iterations[k] = st.iterations;
        EXPECT_LE(residual(sc.A, b, p[k]), 2 * tol) << sc.name << ", " << kinds[k];
        if (sc.A.singular) {
          double m = 0;
          for (double x : p[k]) m += x;
          for (double& x : p[k]) x -= m / N;
        }
      }
      double scale = 0, diff = 0;
      for (int c = 0; c < N; ++c)
        scale = std::max(scale, std::abs(p[0][c])), diff = std::max(diff, std::abs(p[1][c] - p[0][c]));
      std::printf("%s, %.0e: double V-cycle %d iterations, single %d; solutions %.2e apart (of the largest |p|)\n",
                  sc.name, tol, iterations[0], iterations[1], diff / scale);
      if (tol == 1e-8) {
        EXPECT_LE(iterations[1], 1.1 * iterations[0] + 1) << sc.name;
      }
      if (tol == 1e-12) {
        EXPECT_LE(iterations[1], 1.5 * iterations[0]) << sc.name;
        EXPECT_LE(diff, 1e-10 * scale) << sc.name;
      }
    }
}

TEST(Poisson, UnknownSolverIsRefused) { EXPECT_THROW(PoissonSolver("sor"), std::invalid_argument); }

TEST(Poisson, AirPocketsUnderWaterSlowTheSolveButDoNotStopIt) {
  // Twenty air pockets in the water of a 128 x 96 tank (test::bubbly_water): each is a block of
  // cells coupled a thousand times more strongly to each other than to the water around it, a
  // mode that no smoother or geometric aggregate reaches. MG-CG needs 7 iterations for 1e-8
  // without the pockets and 23 to 28 with them (measured, seeds 1..4; 8 and 26-32 with 2 smoothing sweeps), with the
  // residual standing still for 10 and more iterations on the way: that must not be taken for a stall (it stopped the
  // paper's one-way run at 30.36 s). Checked: b - A p against the tolerance (2x: the solve stops on CG's own estimate).
  const int nx = 128, ny = 96;
  int most = 0;
  for (unsigned seed : {1u, 2u, 3u, 4u}) {
    const Stencil A = test::bubbly_water(nx, ny, 20, seed);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(-1, 1);
    std::vector<double> b(nx * ny), p(nx * ny, 0.0);
    for (auto& x : b) x = U(rng);
    PoissonSolver mg("mg-cg");
    const SolveStats st = mg.solve(A, b, p, 1e-8, 500);
    std::printf("seed %u: %d iterations, %d restarts, residual %.2e\n", seed, st.iterations, st.restarts,
                residual(A, b, p));
    most = std::max(most, st.iterations);
    EXPECT_LE(residual(A, b, p), 2e-8);
    // Jacobi-CG on the same tank: its residual stands still for hundreds of iterations (the
    // stall check looks after 200 without a halving). The rule before (restart, fail unless the
    // restart halved the residual) stopped every seed at 456-755 iterations, at 0.03-0.22;
    // going on, it converges in 1,536-1,681 (measured).
    std::vector<double> bj(nx * ny), pj(nx * ny, 0.0);
    std::mt19937 rj(seed);
    for (auto& x : bj) x = U(rj);
    PoissonSolver jacobi("jacobi-cg");
    const SolveStats sj = jacobi.solve(A, bj, pj, 1e-8, 5000);
    std::printf("        jacobi-cg: %d iterations, %d restarts, residual %.2e\n", sj.iterations, sj.restarts,
                residual(A, bj, pj));
    EXPECT_LE(residual(A, bj, pj), 2e-8);
    EXPECT_GT(sj.iterations, 1000);  // slow enough to have passed the stall check
  }
  EXPECT_GT(most, 20);  // the pockets do slow it: the scene tests what it says
  // the same tank without pockets
  const Stencil A = test::bubbly_water(nx, ny, 0, 1);
  std::vector<double> b(nx * ny, 0.0), p(nx * ny, 0.0);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-1, 1);
  for (auto& x : b) x = U(rng);
  PoissonSolver mg("mg-cg");
  const SolveStats st = mg.solve(A, b, p, 1e-8, 500);
  std::printf("no pockets: %d iterations\n", st.iterations);
  EXPECT_LE(st.iterations, 12);
}
