// Superquadric stones (Amamori et al. eqs. 21-32): mass properties against REFERENCES 6.4, the
// contact-point search against brute-force dense sampling of the same definition (eqs. 23-25),
// and the dynamics: at rest on a wall and in a pile, energy in damped and undamped collisions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "neighbor_list.hpp"
#include "scenes.hpp"
#include "simulation.hpp"
#include "superquadric.hpp"

namespace dem {
namespace {

constexpr double kPi = std::numbers::pi;

/// Two n = 4 stones (half-axes 5-15 mm, b/a 0.6-1, any angles), j at (xj, yj) from i at the
/// origin, 0.9-1.2 times a_i + a_j away: a random pair of the mound's stones, touching or near.
struct Pair4 {
  sq::Shape A, B;
  double ti, tj, xj, yj;
};
Pair4 random_n4_pair(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double a_i = 0.005 + 0.01 * U(rng), a_j = 0.005 + 0.01 * U(rng);
  const sq::Shape A{a_i, a_i * (0.6 + 0.4 * U(rng)), 4.0}, B{a_j, a_j * (0.6 + 0.4 * U(rng)), 4.0};
  const double ti = 2 * kPi * U(rng), tj = 2 * kPi * U(rng), dir = 2 * kPi * U(rng);
  const double d = (0.9 + 0.3 * U(rng)) * (a_i + a_j);
  return {A, B, ti, tj, d * std::cos(dir), d * std::sin(dir)};
}

TEST(Superquadric, AreaAndInertiaMatchReferences) {
  // REFERENCES 6.4: n = 2: A = pi a b, I_xx = pi a b^3 / 4; n = 4: cA = A/(ab) = 3.708149,
  // cI = I_xx/(a b^3) = 1.110721 (tabulated, checked by quadrature there).
  const double a = 0.02, b = 0.012;
  EXPECT_NEAR(sq::area(a, b, 2.0), kPi * a * b, 1e-15);
  EXPECT_NEAR(sq::polar_moment(a, b, 2.0), kPi * a * b * (a * a + b * b) / 4.0, 1e-20);
  EXPECT_NEAR(sq::area(a, b, 4.0) / (a * b), 3.708149, 5e-7);
  EXPECT_NEAR(sq::polar_moment(a, b, 4.0) / (a * b * b * b + a * a * a * b), 1.110721, 5e-7);
  // large n tends to the rectangle: A -> 4ab, J -> (4/3)(a b^3 + a^3 b)
  EXPECT_NEAR(sq::area(a, b, 20.0) / (4 * a * b), 1.0, 0.05);
  // the scene: mass rho A t and inertia rho J t
  Scene s = two_material_scene(table1_rubble_rubble(), 2e-5, 0, 0);
  const std::size_t i = s.add_superquadric(0, 0, 0.3, a, b, 4.0, 0);
  EXPECT_NEAR(s.particles.mass[i], 2650 * 3.708149 * a * b, 2650 * 5e-7 * a * b);
  EXPECT_NEAR(1.0 / s.particles.inv_inertia[i], 2650 * sq::polar_moment(a, b, 4.0), 1e-18);
  // bounding circle: the corner of n = 4 reaches (a^-4 + b^-4)^(-1/4) (1, 1)/... ; check that
  // no surface point lies outside it and one lies on it
  double r_max = 0;
  for (int k = 0; k < 100000; ++k) {
    double x, y;
    const double t = 2 * kPi * k / 100000;
    sq::surface<0>({a, b, 4.0}, std::cos(t), std::sin(t), x, y);
    r_max = std::max(r_max, std::hypot(x, y));
  }
  EXPECT_GE(s.particles.radius[i], r_max);
  EXPECT_NEAR(s.particles.radius[i], r_max, 1e-9 * a);
  EXPECT_NEAR(sq::bounding_radius(a, a, 4.0), std::pow(2.0, 0.25) * a, 1e-11 * a);  // a square's corner
  EXPECT_NEAR(sq::bounding_radius(a, b, 2.0), a, 1e-11 * a);                        // an ellipse: max(a, b)
  // the closed form against dense sampling over the exponents and aspects accepted from input
  for (double n : {2.0, 2.05, 2.5, 3.3, 4.0, 8.0, 20.0})
    for (double q : {1.0, 0.7, 0.3, 0.1}) {
      const double A = 0.01, B = q * A;
      double r = 0;
      for (int k = 0; k <= 200000; ++k) {
        double x, y;
        const double t = 0.5 * kPi * k / 200000;
        sq::surface<0>({A, B, n}, std::cos(t), std::sin(t), x, y);
        r = std::max(r, std::hypot(x, y));
      }
      const double rb = sq::bounding_radius(A, B, n);
      EXPECT_GE(rb, r) << "n " << n << ", b/a " << q;
      EXPECT_NEAR(rb, r, 1e-9 * A) << "n " << n << ", b/a " << q;
    }
}

TEST(Superquadric, SupportPointIsOnTheSurfaceWithThatNormal) {
  for (double n : {2.0, 3.3, 4.0, 8.0})
    for (double t = 0.05; t < 2 * kPi; t += 0.37) {
      const sq::Shape s{0.02, 0.011, n};
      double x, y, nx, ny;
      sq::support<0>(s, std::cos(t), std::sin(t), x, y);
      EXPECT_NEAR(sq::potential<0>(s, x, y), 0.0, 1e-12);
      sq::normal_and_radius<0>(s, x, y, nx, ny);
      EXPECT_NEAR(nx, std::cos(t), 1e-9);
      EXPECT_NEAR(ny, std::sin(t), 1e-9);
    }
}

template <int Ni, int Nj>
void check_derivatives(const sq::Shape& A, const sq::Shape& B) {
  // dg/dphi and d2g/dphi2 of depth_derivatives against central differences of depth_at (h 1e-5:
  // truncation 1e-10 relative, round-off 1e-16 / h^2 = 1e-6 for the second): 1e-6 and 1e-4.
  const sq::Frame f =
      sq::relative_frame(0, 0, std::cos(0.4), std::sin(0.4), 0.025, 0.004, std::cos(1.1), std::sin(1.1));
  const double h = 1e-5;
  for (double t = 0.1; t < 2 * kPi; t += 0.29) {
    double g1, g2;
    const double g = sq::depth_derivatives<Ni, Nj>(A, B, f, std::cos(t), std::sin(t), g1, g2);
    const double gp = sq::depth_at<Ni, Nj>(A, B, f, std::cos(t + h), std::sin(t + h));
    const double gm = sq::depth_at<Ni, Nj>(A, B, f, std::cos(t - h), std::sin(t - h));
    const double g_plain = sq::depth_at<Ni, Nj>(A, B, f, std::cos(t), std::sin(t));
    EXPECT_NEAR(g, g_plain, 1e-14 * (1 + std::abs(g)));
    EXPECT_NEAR(g1, (gp - gm) / (2 * h), 1e-6 * (1 + std::abs(g1))) << "t " << t << " n " << A.n << ", " << B.n;
    EXPECT_NEAR(g2, (gp - 2 * g + gm) / (h * h), 1e-4 * (1 + std::abs(g2))) << "t " << t << " n " << A.n;
  }
}

TEST(Superquadric, SearchDerivativesMatchFiniteDifferences) {
  check_derivatives<0, 0>({0.015, 0.01, 3.3}, {0.012, 0.009, 6.0});
  check_derivatives<2, 4>({0.015, 0.01, 2.0}, {0.012, 0.009, 4.0});
  check_derivatives<4, 2>({0.015, 0.01, 4.0}, {0.012, 0.009, 2.0});
}

/// The reference contact of eqs. (23)-(29) by dense sampling: M polar angles of each surface.
sq::ContactGeometry brute_force(const sq::Shape& si, double xi, double yi, double ti, const sq::Shape& sj, double xj,
                                double yj, double tj, double& gmin_i, int M = 300000) {
  auto deepest = [&](const sq::Shape& A, double xa, double ya, double ta, const sq::Shape& B, double xb, double yb,
                     double tb, double& g_best) {
    const sq::Frame f = sq::relative_frame(xa, ya, std::cos(ta), std::sin(ta), xb, yb, std::cos(tb), std::sin(tb));
    double best = 0;
    g_best = 1e300;
    for (int k = 0; k < M; ++k) {
      const double t = 2 * kPi * k / M, g = sq::depth_at<0, 0>(A, B, f, std::cos(t), std::sin(t));
      if (g < g_best) g_best = g, best = t;
    }
    return best;
  };
  double gj;
  const double pi_ = deepest(si, xi, yi, ti, sj, xj, yj, tj, gmin_i);
  const double pj = deepest(sj, xj, yj, tj, si, xi, yi, ti, gj);
  // the circles from the sampled points, as contact_sq_sq builds them
  sq::ContactGeometry g{};
  double phi_i = pi_, phi_j = pj;
  // one Newton-free evaluation: contact_sq_sq with warm starts at the sampled optimum would
  // refine them, so build the circles here
  auto circle = [](const sq::Shape& s, double x0, double y0, double th, double phi, double& px, double& py, double& cx,
                   double& cy) {
    double lx, ly, nx, ny;
    sq::surface<0>(s, std::cos(phi), std::sin(phi), lx, ly);
    const double rho = sq::normal_and_radius<0>(s, lx, ly, nx, ny), c = std::cos(th), sn = std::sin(th);
    px = x0 + c * lx - sn * ly, py = y0 + sn * lx + c * ly;
    cx = px - rho * (c * nx - sn * ny), cy = py - rho * (sn * nx + c * ny);
    return rho;
  };
  double cix, ciy, cjx, cjy;
  g.rho_i = circle(si, xi, yi, ti, phi_i, g.pix, g.piy, cix, ciy);
  g.rho_j = circle(sj, xj, yj, tj, phi_j, g.pjx, g.pjy, cjx, cjy);
  g.delta = g.rho_i + g.rho_j - std::hypot(cjx - cix, cjy - ciy);
  return g;
}

TEST(Superquadric, ContactPointAndOverlapMatchDenseSampling) {
  // Random pairs of shapes (n 2..8, aspect 1..2, any angles) placed overlapping by 0.5-3 % of
  // the sum of their support distances along the line of centres. Reference: 300,000 samples of
  // each surface (resolution 2.1e-5 rad). Bound: 1 % of the overlap for the overlap and for both
  // contact points.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double ns[] = {2.0, 2.5, 3.3, 4.0, 6.0, 8.0};
  int tested = 0, circles_apart = 0;
  double worst_delta = 0, worst_point = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const double a_i = 0.01 + 0.01 * U(rng), a_j = 0.01 + 0.01 * U(rng);
    const double b_i = a_i * (0.5 + 0.5 * U(rng)), b_j = a_j * (0.5 + 0.5 * U(rng));
    const sq::Shape A{a_i, b_i, ns[trial % 6]}, B{a_j, b_j, ns[(trial / 6) % 6]};
    const double ti = 2 * kPi * U(rng), tj = 2 * kPi * U(rng), dir = 2 * kPi * U(rng);
    const double ux = std::cos(dir), uy = std::sin(dir);
    auto h = [](const sq::Shape& s, double th, double vx, double vy) {
      const double lx = std::cos(th) * vx + std::sin(th) * vy, ly = -std::sin(th) * vx + std::cos(th) * vy;
      double x, y;
      sq::support<0>(s, lx, ly, x, y);
      return lx * x + ly * y;
    };
    const double reach = h(A, ti, ux, uy) + h(B, tj, -ux, -uy);
    const double d = reach * (1.0 - 0.005 - 0.025 * U(rng));
    const double xj = d * ux, yj = d * uy;
    double g_ref;
    const sq::ContactGeometry ref = brute_force(A, 0, 0, ti, B, xj, yj, tj, g_ref);
    if (!(g_ref < 0)) continue;
    if (!(ref.delta > 0)) {  // the circles do not overlap although the shapes do (see README)
      ++circles_apart;
      continue;
    }
    sq::WarmStart phi_i, phi_j;
    sq::ContactGeometry g{};
    const bool closed = sq::contact_sq_sq<0, 0>(A, 0, 0, std::cos(ti), std::sin(ti), B, xj, yj, std::cos(tj),
                                                std::sin(tj), phi_i, phi_j, g);
    ASSERT_TRUE(closed);
    ++tested;
    const double e_delta = std::abs(g.delta - ref.delta) / ref.delta;
    const double e_point =
        std::max(std::hypot(g.pix - ref.pix, g.piy - ref.piy), std::hypot(g.pjx - ref.pjx, g.pjy - ref.pjy)) /
        ref.delta;
    worst_delta = std::max(worst_delta, e_delta), worst_point = std::max(worst_point, e_point);
    EXPECT_LT(e_delta, 0.01) << "trial " << trial << " n " << A.n << ", " << B.n;
    EXPECT_LT(e_point, 0.01) << "trial " << trial << " n " << A.n << ", " << B.n;
    // the fast paths give the same answer as std::pow
    if (A.n == 4.0 && B.n == 4.0) {
      sq::WarmStart qi, qj;
      sq::ContactGeometry f{};
      sq::contact_sq_sq<4, 4>(A, 0, 0, std::cos(ti), std::sin(ti), B, xj, yj, std::cos(tj), std::sin(tj), qi, qj, f);
      EXPECT_NEAR(f.delta, g.delta, 1e-9 * ref.delta);
    }
    // warm start from the converged angles after a small move: the same answer as a cold start
    sq::WarmStart wi = phi_i, wj = phi_j, ci, cj;
    sq::ContactGeometry gw{}, gc{};
    const double dx = 1e-3 * d * uy, dy = -1e-3 * d * ux;
    sq::contact_sq_sq<0, 0>(A, 0, 0, std::cos(ti + 0.01), std::sin(ti + 0.01), B, xj + dx, yj + dy, std::cos(tj),
                            std::sin(tj), wi, wj, gw);
    sq::contact_sq_sq<0, 0>(A, 0, 0, std::cos(ti + 0.01), std::sin(ti + 0.01), B, xj + dx, yj + dy, std::cos(tj),
                            std::sin(tj), ci, cj, gc);
    EXPECT_NEAR(gw.delta, gc.delta, 1e-6 * ref.delta);
    // a stale warm start of j's point (the far side of j) is searched again from samples: the
    // same contact as a cold start, not a minimum outside i
    sq::WarmStart si_ok = phi_i, sj_bad{-phi_j.c, -phi_j.s};
    sq::ContactGeometry gs{};
    sq::contact_sq_sq<0, 0>(A, 0, 0, std::cos(ti), std::sin(ti), B, xj, yj, std::cos(tj), std::sin(tj), si_ok, sj_bad,
                            gs);
    EXPECT_NEAR(gs.delta, g.delta, 1e-6 * ref.delta) << "trial " << trial;
  }
  std::printf(
      "pairs %d (and %d with the circles apart): worst overlap error %.3g %%, worst contact-point error %.3g %% of the "
      "overlap\n",
      tested, circles_apart, 100 * worst_delta, 100 * worst_point);
  EXPECT_GE(tested, 25);
}

TEST(Superquadric, IntegerExponentFastPathsMatchStdPow) {
  // n = 2 (eccentric-angle parameter, squares) and n = 4 (integer powers, sqrt and cbrt) against
  // the general path (std::pow, polar angle) on random overlapping pairs: the same overlap to
  // 1e-9 of itself and the same contact points to 1e-8 m (1e-6 of the size: the searches stop
  // within about 1e-8 rad, on different parameters of the curve).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double n = trial % 2 ? 4.0 : 2.0, a = 0.01 + 0.01 * U(rng), b = a * (0.5 + 0.5 * U(rng));
    const sq::Shape A{a, b, n}, B{b, a, n};
    const double ti = 2 * kPi * U(rng), tj = 2 * kPi * U(rng), dir = 2 * kPi * U(rng), d = (1.6 + 0.6 * U(rng)) * a;
    const double xj = d * std::cos(dir), yj = d * std::sin(dir);
    sq::WarmStart wi, wj, vi, vj;
    sq::ContactGeometry g{}, f{};
    const bool general =
        sq::contact_sq_sq<0, 0>(A, 0, 0, std::cos(ti), std::sin(ti), B, xj, yj, std::cos(tj), std::sin(tj), wi, wj, g);
    const bool fast = n == 2.0 ? sq::contact_sq_sq<2, 2>(A, 0, 0, std::cos(ti), std::sin(ti), B, xj, yj, std::cos(tj),
                                                         std::sin(tj), vi, vj, f)
                               : sq::contact_sq_sq<4, 4>(A, 0, 0, std::cos(ti), std::sin(ti), B, xj, yj, std::cos(tj),
                                                         std::sin(tj), vi, vj, f);
    ASSERT_EQ(general, fast) << "trial " << trial;
    if (!general || !(g.delta > 0)) continue;
    ++compared;
    EXPECT_NEAR(f.delta, g.delta, 1e-9 * g.delta) << "trial " << trial << " n " << n;
    EXPECT_LT(std::hypot(f.pix - g.pix, f.piy - g.piy), 1e-8) << "trial " << trial;
    EXPECT_LT(std::hypot(f.pjx - g.pjx, f.pjy - g.pjy), 1e-8) << "trial " << trial;
  }
  EXPECT_GE(compared, 30);
}

/// Two warm starts the same to the bit.
void expect_same(const sq::WarmStart& a, const sq::WarmStart& b, int trial) {
  EXPECT_EQ(a.c, b.c) << "trial " << trial;
  EXPECT_EQ(a.s, b.s) << "trial " << trial;
  EXPECT_EQ(a.r, b.r) << "trial " << trial;
  EXPECT_EQ(a.d, b.d) << "trial " << trial;
}

TEST(Superquadric, PairedWarmSearchIsTheOneAtATimeSearchBitForBit) {
  // n = 4 pairs with both warm starts set take their first Newton evaluations side by side
  // (two lanes of a register) and the root of r from the carried radius; the result must be
  // the one of the two searches run one after the other by deepest() and normal_and_radius(),
  // to the last bit (the same operations in the same order), over random overlapping pairs
  // moved a little from their converged contact (the usual step), and some moved far.
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int compared = 0, paired_moves = 0;
  for (int trial = 0; trial < 800; ++trial) {
    const auto [A, B, ti, tj, xj, yj] = random_n4_pair(rng);
    const double a_i = A.a;
    sq::WarmStart wi, wj;
    sq::ContactGeometry g0{};
    // a step before (from samples), then this one
    const double e = 1e-7 * a_i, ti0 = ti - 1e-6;
    if (!sq::contact_sq_sq<4, 4>(A, 0, 0, std::cos(ti0), std::sin(ti0), B, xj - e, yj, std::cos(tj), std::sin(tj), wi,
                                 wj, g0))
      continue;
    if (!sq::contact_sq_sq<4, 4>(A, 0, 0, std::cos(ti), std::sin(ti), B, xj, yj, std::cos(tj), std::sin(tj), wi, wj,
                                 g0))
      continue;
    // the next step: small (1e-7 of the size, 1e-6 rad) or, one trial in four, large moves
    const double m = trial % 4 ? 1e-7 : 3e-2, dx = m * a_i * (U(rng) - 0.5), dy = m * a_i * (U(rng) - 0.5);
    const double ui = ti + 10 * m * (U(rng) - 0.5), uj = tj + 10 * m * (U(rng) - 0.5);
    const double ci = std::cos(ui), si = std::sin(ui), cj = std::cos(uj), sj = std::sin(uj);
    sq::WarmStart pi = wi, pj = wj, qi = wi, qj = wj;
    sq::ContactGeometry g{};
    const bool closed = sq::contact_sq_sq<4, 4>(A, 0, 0, ci, si, B, xj + dx, yj + dy, cj, sj, pi, pj, g);
    // one at a time
    const sq::Frame fij = sq::relative_frame(0, 0, ci, si, xj + dx, yj + dy, cj, sj);
    const sq::Frame fji = sq::relative_frame(xj + dx, yj + dy, cj, sj, 0, 0, ci, si);
    double P[2], Q[2];
    if (!(sq::deepest<4, 4>(A, B, fij, qi, P) < 0.0)) {
      EXPECT_FALSE(closed) << "trial " << trial;
      continue;
    }
    if (!(sq::deepest<4, 4>(B, A, fji, qj, Q) < 0.0)) qj = sq::WarmStart{}, sq::deepest<4, 4>(B, A, fji, qj, Q);
    ASSERT_TRUE(closed) << "trial " << trial;
    ++compared, paired_moves += trial % 4 != 0;
    double nx, ny;
    EXPECT_EQ(g.rho_i, sq::normal_and_radius<4>(A, P[0], P[1], nx, ny)) << "trial " << trial;
    EXPECT_EQ(g.rho_j, sq::normal_and_radius<4>(B, Q[0], Q[1], nx, ny)) << "trial " << trial;
    EXPECT_EQ(g.pix, ci * P[0] - si * P[1]) << "trial " << trial;
    EXPECT_EQ(g.piy, si * P[0] + ci * P[1]) << "trial " << trial;
    const double Xj = xj + dx, Yj = yj + dy;
    EXPECT_EQ(g.pjx, Xj + cj * Q[0] - sj * Q[1]) << "trial " << trial;
    EXPECT_EQ(g.pjy, Yj + sj * Q[0] + cj * Q[1]) << "trial " << trial;
    expect_same(pi, qi, trial);
    expect_same(pj, qj, trial);
    // i's warm start only (j's dropped, as while i was outside j): i's search is the one at a
    // time, j's the one from samples
    sq::WarmStart oi = wi, oj, vj;
    sq::ContactGeometry h{};
    const bool closed_i = sq::contact_sq_sq<4, 4>(A, 0, 0, ci, si, B, xj + dx, yj + dy, cj, sj, oi, oj, h);
    ASSERT_TRUE(closed_i) << "trial " << trial;
    double V[2];
    sq::deepest<4, 4>(B, A, fji, vj, V);
    EXPECT_EQ(h.pix, g.pix) << "trial " << trial;
    EXPECT_EQ(h.piy, g.piy) << "trial " << trial;
    EXPECT_EQ(h.pjx, Xj + cj * V[0] - sj * V[1]) << "trial " << trial;
    EXPECT_EQ(h.pjy, Yj + sj * V[0] + cj * V[1]) << "trial " << trial;
    expect_same(oi, qi, trial);
    expect_same(oj, vj, trial);
  }
  EXPECT_GE(compared, 200);
  EXPECT_GE(paired_moves, 150);
}

TEST(Superquadric, PredictedWarmStartFollowsASteadyTurnInOneIteration) {
  // A contact point that turns steadily, j spinning by 3e-4 rad a step (three times the default
  // dem.search_tolerance, 1e-4 rad): started from the last contact point itself, each search takes
  // two Newton iterations (the first step is the point's whole change, above the tolerance); the
  // warm start turned on by the last change (WarmStart::d) takes one, its first step being only the
  // change of the change. Either ends where a search from samples ends, within O(tol^2) rad: the
  // depth g to 1e-9 of the overlap's potential and the point to 5e-10 m (5e-8 of the size; the
  // search's error at tol 1e-4 is of order 1e-10 m on a 1 cm stone; measured 5e-11 m).
  const sq::Shape A{0.010, 0.007, 4.0}, B{0.012, 0.008, 4.0};
  const double xj = 0.004, yj = 0.0142;
  long it_pred = 0, it_last = 0, searches = 0;
  double dp = 0;       // the predicted search's point against the one from samples (m)
  sq::WarmStart w, v;  // predicted; the last point itself
  for (int k = 0; k < 200; ++k) {
    const double tj = 0.6 + 3e-4 * k;
    const sq::Frame f = sq::relative_frame(0, 0, 1, 0, xj, yj, std::cos(tj), std::sin(tj));
    double p[2], q[2], o[2];
    sq::SearchCounters cw, cv;
    const double gw = sq::deepest<4, 4>(A, B, f, w, p, &cw), gv = sq::deepest<4, 4>(A, B, f, v, q, &cv);
    const double r = std::hypot(q[0], q[1]);
    v = {q[0] / r, q[1] / r, r, 0.0};  // no prediction
    sq::WarmStart cold;
    const double g = sq::deepest<4, 4>(A, B, f, cold, o);
    ASSERT_LT(g, -1e-3) << "step " << k << ": not overlapping";
    EXPECT_NEAR(gw, g, 1e-9 * std::abs(g)) << "step " << k;
    EXPECT_NEAR(gv, g, 1e-9 * std::abs(g)) << "step " << k;
    dp = std::max(dp, std::hypot(p[0] - o[0], p[1] - o[1]));
    if (k < 10) continue;  // (the first steps learn the turn)
    it_pred += cw.iterations, it_last += cv.iterations, ++searches;
  }
  std::printf("Newton iterations a search: %.3f predicted, %.3f from the last point; point %.3g m from samples'\n",
              double(it_pred) / searches, double(it_last) / searches, dp);
  EXPECT_LT(dp, 5e-10);
  EXPECT_LT(double(it_pred) / searches, 1.05);
  EXPECT_GT(double(it_last) / searches, 1.9);
}

/// The distance between the surfaces of A at the origin (angle ti) and B at (xj, yj) (angle tj):
/// the closest pair of 2,000 samples each, then each side's parameter refined 400-fold over two
/// samples either side of it (off the true distance by far less than 1e-4 of it).
double surface_distance(const sq::Shape& A, double ti, const sq::Shape& B, double tj, double xj, double yj) {
  auto point = [](const sq::Shape& s, double t, double x0, double y0, double phi, double& x, double& y) {
    double u, v;
    sq::surface<0>(s, std::cos(phi), std::sin(phi), u, v);
    x = x0 + std::cos(t) * u - std::sin(t) * v, y = y0 + std::sin(t) * u + std::cos(t) * v;
  };
  const int m = 2000;
  const double h = 2 * kPi / m;
  std::vector<double> px(m), py(m);
  for (int k = 0; k < m; ++k) point(A, ti, 0, 0, k * h, px[k], py[k]);
  double best = std::numeric_limits<double>::infinity(), fa = 0, fb = 0;
  for (int l = 0; l < m; ++l) {
    double qx, qy;
    point(B, tj, xj, yj, l * h, qx, qy);
    for (int k = 0; k < m; ++k)
      if (const double d2 = (qx - px[k]) * (qx - px[k]) + (qy - py[k]) * (qy - py[k]); d2 < best)
        best = d2, fa = k * h, fb = l * h;
  }
  const int r = 400;
  std::vector<double> ax(r + 1), ay(r + 1);
  for (int k = 0; k <= r; ++k) point(A, ti, 0, 0, fa - 2 * h + 4 * h * k / r, ax[k], ay[k]);
  for (int l = 0; l <= r; ++l) {
    double qx, qy;
    point(B, tj, xj, yj, fb - 2 * h + 4 * h * l / r, qx, qy);
    for (int k = 0; k <= r; ++k) best = std::min(best, (qx - ax[k]) * (qx - ax[k]) + (qy - ay[k]) * (qy - ay[k]));
  }
  return std::sqrt(best);
}

TEST(Superquadric, OpenGapIsALowerBoundOfTheDistance) {
  // A pair found open (i's deepest point outside j, potential g >= 0) keeps a separation of at
  // least open_gap = ((1 + g)^(1/n) - 1) min(a_j, b_j) (superquadric.hpp): the kernel skips its
  // search while the stones stay within it of where they were. For two convex shapes apart, F_j on
  // i's surface has one local minimum (its sublevel sets on the curve are arcs), so the search's
  // is the least. Over random pairs of n = 4 and n = 2 stones, near (centres 0.9-1.2 (a_i + a_j)
  // apart) and nearly touching (moved out from touching by 1e-2, 1e-3 and 1e-4 of a_i), against the
  // distance between the surfaces (surface_distance): never above it (the bound with max(a, b)
  // instead of min fails here), and not far below on the whole (measured: 455 open pairs, 360 of them
  // nearly touching; gap / distance 0.32-1, median 0.86).
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int open = 0, near = 0;
  std::vector<double> ratio;
  auto check = [&](const sq::Shape& A, const sq::Shape& B, double ti, double tj, double xj, double yj, int trial) {
    sq::WarmStart wi, wj;
    sq::ContactGeometry g{};
    double depth = -1.0;
    const double ci = std::cos(ti), si = std::sin(ti), cj = std::cos(tj), sj = std::sin(tj);
    const bool closed = A.n == 4.0 ? sq::contact_sq_sq<4, 4>(A, 0, 0, ci, si, B, xj, yj, cj, sj, wi, wj, g, nullptr,
                                                             sq::kSearchTolerance, &depth)
                                   : sq::contact_sq_sq<2, 2>(A, 0, 0, ci, si, B, xj, yj, cj, sj, wi, wj, g, nullptr,
                                                             sq::kSearchTolerance, &depth);
    if (closed) return false;
    EXPECT_GE(depth, 0.0) << "trial " << trial;
    const double gap = A.n == 4.0 ? sq::open_gap<4>(B, depth) : sq::open_gap<2>(B, depth);
    const double d = surface_distance(A, ti, B, tj, xj, yj);
    EXPECT_LE(gap, d) << "trial " << trial << " n " << A.n << " distance " << d;
    EXPECT_GT(gap, 0.0) << "trial " << trial;
    ++open, ratio.push_back(gap / d);
    return true;
  };
  for (int trial = 0; trial < 120; ++trial) {
    auto [A, B, ti, tj, xj, yj] = random_n4_pair(rng);
    A.n = B.n = trial % 3 ? 4.0 : 2.0;
    check(A, B, ti, tj, xj, yj, trial);
    // touching along this direction, by bisection on the centres' distance; then moved out
    double lo = 0.2, hi = 3.0;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      sq::WarmStart wi, wj;
      sq::ContactGeometry g{};
      const bool c = A.n == 4.0 ? sq::contact_sq_sq<4, 4>(A, 0, 0, std::cos(ti), std::sin(ti), B, mid * xj, mid * yj,
                                                          std::cos(tj), std::sin(tj), wi, wj, g)
                                : sq::contact_sq_sq<2, 2>(A, 0, 0, std::cos(ti), std::sin(ti), B, mid * xj, mid * yj,
                                                          std::cos(tj), std::sin(tj), wi, wj, g);
      (c ? lo : hi) = mid;
    }
    const double r = std::hypot(xj, yj);
    for (double e : {1e-2, 1e-3, 1e-4}) {
      const double k = hi + e * A.a / r;
      near += check(A, B, ti, tj, k * xj, k * yj, trial);
    }
  }
  ASSERT_GE(open, 300);
  ASSERT_GE(near, 300);
  std::sort(ratio.begin(), ratio.end());
  std::printf("open pairs %d (%d nearly touching): gap / distance min %.3g, median %.3g, max %.3g\n", open, near,
              ratio.front(), ratio[ratio.size() / 2], ratio.back());
  EXPECT_GT(ratio[ratio.size() / 2], 0.05);
}

TEST(Superquadric, SearchToleranceSetsWhereTheSearchEnds) {
  // dem.search_tolerance: Newton's method converges quadratically, so a search that ends on a
  // step below tol (the step taken) is off the deepest point by O(tol^2) rad. Over
  // random n = 4 pairs moved from their converged contact by a step's worth (1e-3 of the size,
  // 1e-2 rad, the warm start 10-100x further off than a real step leaves it), against the same
  // search to 1e-9 rad: at 1e-4 (the default) the overlap within 1e-9 of itself, at 1e-2 within
  // 0.1 % (measured 3.8e-10 and 2.4e-5: most of the first is the reference's, which stops on a
  // flat g, a predicted decrease below 1e-14, without taking its last step of up to about 1e-7 rad,
  // where the search at 1e-4 takes it); the loose tolerance takes fewer iterations (it fails if
  // the tolerance is not used).
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double tols[] = {1e-2, 1e-3, 1e-4, 1e-9};
  double worst[4] = {0, 0, 0, 0};
  sq::SearchCounters count[4];
  int compared = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const auto [A, B, ti, tj, xj, yj] = random_n4_pair(rng);
    const double a_i = A.a;
    sq::WarmStart wi, wj;
    sq::ContactGeometry g0{};
    if (!sq::contact_sq_sq<4, 4>(A, 0, 0, std::cos(ti), std::sin(ti), B, xj, yj, std::cos(tj), std::sin(tj), wi, wj, g0,
                                 nullptr, 1e-9))
      continue;
    const double dx = 1e-3 * a_i * (U(rng) - 0.5), dy = 1e-3 * a_i * (U(rng) - 0.5);
    const double ui = ti + 1e-2 * (U(rng) - 0.5), uj = tj + 1e-2 * (U(rng) - 0.5);
    sq::ContactGeometry g[4];
    bool closed[4];
    for (int k = 0; k < 4; ++k) {
      sq::WarmStart pi = wi, pj = wj;
      closed[k] = sq::contact_sq_sq<4, 4>(A, 0, 0, std::cos(ui), std::sin(ui), B, xj + dx, yj + dy, std::cos(uj),
                                          std::sin(uj), pi, pj, g[k], &count[k], tols[k]);
    }
    if (!closed[3] || !(g[3].delta > 1e-3 * a_i)) continue;  // too shallow to compare relative errors
    ++compared;
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(closed[k]) << "trial " << trial << " tol " << tols[k];
      worst[k] = std::max(worst[k], std::abs(g[k].delta - g[3].delta) / g[3].delta);
    }
  }
  std::printf(
      "pairs %d; overlap error against tol 1e-9 at 1e-2 / 1e-3 / 1e-4: %.3g / %.3g / %.3g; Newton "
      "iterations a search %.3f / %.3f / %.3f / %.3f (1e-9)\n",
      compared, worst[0], worst[1], worst[2], double(count[0].iterations) / count[0].calls,
      double(count[1].iterations) / count[1].calls, double(count[2].iterations) / count[2].calls,
      double(count[3].iterations) / count[3].calls);
  EXPECT_GE(compared, 100);
  EXPECT_LT(worst[2], 1e-9);
  EXPECT_LT(worst[0], 1e-3);
  EXPECT_LE(worst[2], worst[0]);
  EXPECT_LT(count[0].iterations, count[3].iterations);
}

TEST(Superquadric, RootFromACloseGuessIsTheRoot) {
  // surface_derivatives<4> with a guess r0 of r = S^(-1/4) within 1e-5 of S (e = 1 - r0^4 S):
  // r = r0 (1 + e/4 + 5 e^2 / 32), error below e^3 / 8; against the root itself (sqrt of sqrt)
  // to 4 ulp, its derivatives to 1e-14 and 1e-13 (1/S as r^4: a few ulp apart).
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> half_a(0.01, 0.02), half_b(0.006, 0.01), angle(0.0, 2 * kPi), off(-1e-6, 1e-6);
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const sq::Shape s{half_a(rng), half_b(rng), 4.0};
    const double t = angle(rng), c = std::cos(t), sn = std::sin(t);
    sq::SurfaceJet exact, guessed;
    sq::surface_derivatives<4>(s, c, sn, exact);
    const double r0 = exact.r * (1.0 + off(rng));
    sq::surface_derivatives<4>(s, c, sn, guessed, r0);
    worst = std::max(worst, std::abs(guessed.r - exact.r) / exact.r);
    EXPECT_NEAR(guessed.r1, exact.r1, 1e-14 * (exact.r + std::abs(exact.r1)));
    EXPECT_NEAR(guessed.r2, exact.r2, 1e-13 * (exact.r + std::abs(exact.r2)));
  }
  std::printf("root from a guess within 1e-6: worst relative error %.3g\n", worst);
  EXPECT_LT(worst, 4 * std::numeric_limits<double>::epsilon());
}

TEST(Superquadric, NeighbourListsByShapeKindKeepTheirHistory) {
  // Mixed discs and stones: every pair within reach (bounding circles + skin) is in the list of
  // its kinds, once, i < j; springs and warm starts survive a rebuild. A disc-only scene leaves
  // the superquadric data and lists empty.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(0.0, 0.5), size(0.008, 0.012), ang(0.0, 2 * kPi);
  Scene s = two_material_scene(table1_rubble_rubble(), 2e-5, 0, -9.81);
  for (int k = 0; k < 600; ++k)
    if (k % 3)
      s.add_superquadric(pos(rng), pos(rng), ang(rng), size(rng), 0.7 * size(rng), k % 2 ? 4.0 : 2.0, 0);
    else
      s.add_disc(pos(rng), pos(rng), 2 * size(rng), 0);
  s.add_wall(0, 0, 0.5, 0, 1);
  const Particles& p = s.particles;
  const double skin = 0.002;
  NeighborList nl;
  nl.build(p, s.walls, skin);
  std::size_t want[3] = {0, 0, 0}, walls[2] = {0, 0};
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double reach = p.radius[i] + p.radius[j] + skin;
      if (std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]) < reach) ++want[p.shapes.is_sq(i) + p.shapes.is_sq(j)];
    }
    walls[p.shapes.is_sq(i)] += p.y[i] < p.radius[i] + skin;
  }
  EXPECT_EQ(nl.discs.size(), want[0]);
  EXPECT_EQ(nl.sq_disc.size(), want[1]);
  EXPECT_EQ(nl.sq_sq.size(), want[2]);
  EXPECT_EQ(nl.walls.size(), walls[0]);
  EXPECT_EQ(nl.sq_walls.size(), walls[1]);
  for (std::size_t k = 0; k < nl.sq_sq.size(); ++k) {
    ASSERT_LT(nl.sq_sq.i[k], nl.sq_sq.j[k]);
    ASSERT_TRUE(p.shapes.is_sq(nl.sq_sq.i[k]) && p.shapes.is_sq(nl.sq_sq.j[k]));
    nl.sq_sq.e_s[k] = k, nl.sq_sq.start_i[k] = {0.6, 0.8}, nl.sq_sq.start_j[k] = {double(k), 0.0};
  }
  for (std::size_t k = 0; k < nl.sq_disc.size(); ++k)
    ASSERT_NE(p.shapes.is_sq(nl.sq_disc.i[k]), p.shapes.is_sq(nl.sq_disc.j[k]));
  nl.build(p, s.walls, skin);
  for (std::size_t k = 0; k < nl.sq_sq.size(); ++k) {
    EXPECT_EQ(nl.sq_sq.e_s[k], double(k));
    EXPECT_EQ(nl.sq_sq.start_i[k].c, 0.6);
    EXPECT_EQ(nl.sq_sq.start_j[k].c, double(k));
  }
  Scene d = two_material_scene(table1_rubble_rubble(), 2e-5, 0, -9.81);
  for (int k = 0; k < 100; ++k) d.add_disc(pos(rng), pos(rng), 0.02, 0);
  NeighborList dl;
  dl.build(d.particles, d.walls, skin);
  EXPECT_TRUE(d.particles.shapes.of_particle.empty());
  EXPECT_EQ(dl.sq_sq.size() + dl.sq_disc.size() + dl.sq_walls.size(), 0u);
  EXPECT_GT(dl.discs.size(), 0u);
}

TEST(Superquadric, WarmSearchAgreesWithColdInAHopperPour) {
  // Verification (COSIM_VERIFICATION=1, about 15 s): the stones of superquadric_heap.toml poured
  // from its hopper for 3 s; every 10th step every stone pair whose warm start is set is searched
  // again from samples: the warm search finds the same contacts (none missed, none extra) and the
  // same overlaps (to 1e-3); and every pair the next step skips as apart (its gap,
  // contact_superquadric.cpp, larger than the stones' motion since) is open by a search from samples. Measured
  // (before the gaps): 4.07 million checks, no difference (over 4 s: 5.8 million).
  if (!std::getenv("COSIM_VERIFICATION")) GTEST_SKIP() << "verification: set COSIM_VERIFICATION=1";
  PairLaw law = stiffened(table1_rubble_rubble(), 100);
  Scene s = two_material_scene(law, 4e-5, 0, -9.81);
  const ParticleRows rows =
      read_particle_csv(std::string(COSIM_SOURCE_DIR) + "/cases/verification/superquadric_heap_stones.csv");
  for (const SuperquadricRow& r : rows.superquadrics) s.add_superquadric(r.x, r.y, r.theta, r.a, r.b, r.n, 0);
  s.add_wall(-3, 0, 3, 0, 1);
  s.add_wall(-0.7, 1.65, -0.06, 0.5, 1);
  s.add_wall(0.06, 0.5, 0.7, 1.65, 1);
  Simulation sim(std::move(s));
  long checked = 0, missed = 0, extra = 0, differ = 0, skipped = 0, skipped_closed = 0;
  for (long k = 1; k <= 75000; ++k) {
    sim.step();
    if (k % 10) continue;
    const Particles& p = sim.particles();
    const SuperquadricShapes& S = p.shapes;
    const SqPairs& L = sim.neighbors().sq_sq;
    for (std::size_t q = 0; q < L.size(); ++q) {
      const int i = L.i[q], j = L.j[q];
      const auto a = std::size_t(S.of_particle[i]), b = std::size_t(S.of_particle[j]);
      const sq::Shape si{S.a[a], S.b[a], S.n[a]}, sj{S.a[b], S.b[b], S.n[b]};
      // a pair the next step skips as apart (its gap larger than how far the stones moved since
      // it was found open, the kernel's test): a search from samples must find it open
      const sq::Gap& G = L.gap[q];
      auto moved = [&](int r, double x0, double y0, double t0) {
        return std::abs(p.x[r] - x0) + std::abs(p.y[r] - y0) + std::abs(p.theta[r] - t0) * p.radius[r];
      };
      if (G.g > 0.0 && moved(i, G.xi, G.yi, G.ti) + moved(j, G.xj, G.yj, G.tj) < G.g) {
        sq::WarmStart ci, cj;
        sq::ContactGeometry h{};
        ++skipped;
        skipped_closed +=
            sq::contact_sq_sq<4, 4>(si, p.x[i], p.y[i], std::cos(p.theta[i]), std::sin(p.theta[i]), sj, p.x[j], p.y[j],
                                    std::cos(p.theta[j]), std::sin(p.theta[j]), ci, cj, h);
        continue;
      }
      if (!std::isfinite(L.start_i[q].c)) continue;
      sq::WarmStart wi = L.start_i[q], wj = L.start_j[q], ci, cj;
      sq::ContactGeometry g{}, h{};
      const double c_i = std::cos(p.theta[i]), s_i = std::sin(p.theta[i]);
      const double c_j = std::cos(p.theta[j]), s_j = std::sin(p.theta[j]);
      const bool warm = sq::contact_sq_sq<4, 4>(si, p.x[i], p.y[i], c_i, s_i, sj, p.x[j], p.y[j], c_j, s_j, wi, wj, g);
      const bool cold = sq::contact_sq_sq<4, 4>(si, p.x[i], p.y[i], c_i, s_i, sj, p.x[j], p.y[j], c_j, s_j, ci, cj, h);
      ++checked;
      missed += cold && !warm, extra += warm && !cold;
      differ += warm && cold && std::abs(g.delta - h.delta) > 1e-3 * std::max(1e-6, std::abs(h.delta));
    }
  }
  std::printf(
      "hopper pour: %ld warm searches checked, %ld missed, %ld extra, %ld overlaps differ; %ld pairs skipped as apart, "
      "%ld of them closed\n",
      checked, missed, extra, differ, skipped, skipped_closed);
  EXPECT_GT(checked, 1000000);
  EXPECT_GT(skipped, 100000);
  EXPECT_EQ(skipped_closed, 0);
  EXPECT_EQ(missed, 0);
  EXPECT_EQ(extra, 0);
  EXPECT_EQ(differ, 0);
}

/// Kinetic energy of particle i (J per thickness) from its half-step velocities.
double kinetic(const Simulation& sim, std::size_t i) {
  const Particles& p = sim.particles();
  return 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) + 0.5 * p.omega[i] * p.omega[i] / p.inv_inertia[i];
}

TEST(Superquadric, RestsOnAWall) {
  // n = 4, a 15 mm, b 10 mm, on its long side and (turned 90 degrees) on its short side, and an
  // ellipse; placed at the static overlap m g / k_n, with Table 1's rubble springs: after 1 s the
  // speed stays below 1e-12 m/s and the overlap is m g / k_n (the support point is exact).
  for (double n : {4.0, 2.0, 3.3})
    for (double th : {0.0, kPi / 2}) {
      Scene s = two_material_scene(table1_rubble_rubble(), 2e-5, 0, -9.81);
      // turned 90 degrees as a = 10 mm, b = 15 mm at theta = 0 (cos(pi/2) is not 0 in doubles)
      const double a = th == 0.0 ? 0.015 : 0.01, b = th == 0.0 ? 0.01 : 0.015;
      const double m = 2650 * sq::area(a, b, n), delta = m * 9.81 / 6.2e3;
      s.add_superquadric(0.0, b - delta, 0.0, a, b, n, 0);
      s.add_wall(-1, 0, 1, 0, 1);
      Simulation sim(std::move(s));
      sim.advance(50000);
      const Particles& p = sim.particles();
      EXPECT_LT(std::hypot(p.vx[0], p.vy[0]), 1e-12) << "n " << n << " theta " << th;
      EXPECT_LT(std::abs(p.omega[0]), 1e-10) << "n " << n << " theta " << th;
      EXPECT_NEAR(p.y[0], b - delta, 1e-12) << "n " << n << " theta " << th;
      EXPECT_NEAR(p.x[0], 0.0, 1e-12);
    }
}

TEST(Superquadric, SubmergedStoneRestsOnItsSubmergedWeight) {
  // Below still water a stone weighs (rho_s - rho_w) g A t with A its exact area (not pi R^2 of
  // its bounding circle): resting on the floor its overlap is that over k_n, to 1e-12 m.
  const double a = 0.015, b = 0.01, n = 4.0, A = sq::area(a, b, n);
  const double delta = (2650.0 - 1000.0) * 9.81 * A / 6.2e3;
  Scene s = two_material_scene(table1_rubble_rubble(), 2e-5, 0, -9.81);
  s.settings.still_water_level = 1.0;
  s.add_superquadric(0.0, b - delta, 0.0, a, b, n, 0);
  s.add_wall(-1, 0, 1, 0, 1);
  Simulation sim(std::move(s));
  sim.advance(50000);
  EXPECT_NEAR(sim.particles().y[0], b - delta, 1e-12);
  EXPECT_LT(std::abs(sim.particles().vy[0]), 1e-12);
}

TEST(Superquadric, SmallPileStaysAtRest) {
  // Three n = 4 stones side by side on the floor and two on top of them in the gaps (a pile of
  // 5, friction 0.5, Table 1's rubble law): settled for 1 s from a small gap, the pile then moves
  // by less than 1 um in the next 1 s and its speeds stay below 1e-5 m/s.
  Scene s = two_material_scene(table1_rubble_rubble(), 2e-5, 0, -9.81);
  const double a = 0.015, b = 0.01, n = 4.0;
  for (int k = 0; k < 3; ++k) s.add_superquadric(2.05 * a * k, b + 1e-4, 0.0, a, b, n, 0);
  for (int k = 0; k < 2; ++k) s.add_superquadric(2.05 * a * k + 1.025 * a, 3 * b + 3e-4, 0.0, a, b, n, 0);
  s.add_wall(-1, 0, 1, 0, 1);
  Simulation sim(std::move(s));
  sim.advance(50000);
  const std::vector<double> x0 = sim.particles().x, y0 = sim.particles().y;
  double v_max = 0;
  for (int k = 0; k < 50; ++k) {
    sim.advance(1000);
    const Particles& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) v_max = std::max(v_max, std::hypot(p.vx[i], p.vy[i]));
  }
  const Particles& p = sim.particles();
  double moved = 0;
  for (std::size_t i = 0; i < p.size(); ++i) moved = std::max(moved, std::hypot(p.x[i] - x0[i], p.y[i] - y0[i]));
  std::printf("pile of 5: moved %.3g m in 1 s after settling, speed below %.3g m/s, %ld contacts\n", moved, v_max,
              sim.contacts().contacts);
  EXPECT_LT(moved, 1e-6);
  EXPECT_LT(v_max, 1e-5);
  EXPECT_GE(sim.contacts().contacts, 7);  // 3 on the floor, 4 between the layers (and the pushed-out stones)
}

TEST(Superquadric, RestsOnADiscAndOnASlope) {
  // An n = 4 stone on top of a fixed disc (R 15 mm, the stone's face centre on the disc's top)
  // stays there with the overlap m g / k_n (the stone's point nearest the disc's centre lies on
  // the centres' line, so the circles' overlap is the geometric one); on a 20 degree slope with
  // friction 0.5 it sticks (tan 20 = 0.36 < 0.5): once its tangential spring has taken the load
  // (1 s: the spring's damped oscillation, zeta_s 0.46, decays by e^-18), it moves less than 1e-9 m
  // in the next second.
  const double a = 0.015, b = 0.01, n = 4.0;
  const double m = 2650 * sq::area(a, b, n), delta = m * 9.81 / 6.2e3;
  {
    Scene s = two_material_scene(table1_rubble_rubble(), 2e-5, 0, -9.81);
    s.add_disc(0.0, 0.0, 0.03, 0, kFixed);
    s.add_superquadric(0.0, 0.015 + b - delta, 0.0, a, b, n, 0);
    Simulation sim(std::move(s));
    sim.advance(50000);
    const Particles& p = sim.particles();
    EXPECT_NEAR(p.y[1], 0.015 + b - delta, 1e-12);
    EXPECT_LT(std::hypot(p.vx[1], p.vy[1]), 1e-9);  // round-off rocks it by 7e-11 rad
    EXPECT_LT(std::abs(p.theta[1]), 1e-9);
  }
  {
    const double th = 20.0 * kPi / 180;
    Scene s = two_material_scene(table1_rubble_rubble(), 2e-5, 0, -9.81);
    s.add_wall(-std::cos(th), std::sin(th), std::cos(th), -std::sin(th), 1);  // down to the right
    // the stone's long face on the slope, at the static overlap
    const double d = b - m * 9.81 * std::cos(th) / 6.2e3;
    s.add_superquadric(d * std::sin(-th), d * std::cos(th), -th, a, b, n, 0);
    Simulation sim(std::move(s));
    sim.advance(50000);  // the tangential spring takes the load
    const double x0 = sim.particles().x[0], y0 = sim.particles().y[0];
    sim.advance(50000);
    const Particles& p = sim.particles();
    std::printf("stone on a 20 degree slope: moved %.3g m in 1 s\n", std::hypot(p.x[0] - x0, p.y[0] - y0));
    EXPECT_LT(std::hypot(p.x[0] - x0, p.y[0] - y0), 1e-9);
  }
}

TEST(Superquadric, StoneAndDiscCollisionKeepsEnergy) {
  // c_n = 0, no tangential law: an n = 4 stone (and an n = 3.3 one) hits a free disc of 24 mm
  // head-on and off-centre (5 mm) while spinning at 10 rad/s: kinetic energy kept within 0.5 %
  // (head-on) and 2 % (oblique); momentum exactly (one force on both).
  for (double n : {4.0, 3.3})
    for (double offset : {0.0, 0.005}) {
      PairLaw law = table1_rubble_rubble();
      law.c_n = 0, law.tangential = TangentialModel::None;
      Scene s = two_material_scene(law, 1e-5, 0, 0);
      s.add_superquadric(0.0, 0.0, 0.2 * offset / 0.005, 0.015, 0.01, n, 0);
      s.add_disc(0.015 + 0.012 + 2e-3, offset, 0.024, 0);
      s.particles.vx[0] = 0.5, s.particles.omega[0] = offset > 0 ? 10.0 : 0.0;
      Simulation sim(std::move(s));
      const double e0 = kinetic(sim, 0) + kinetic(sim, 1);
      const double px0 = sim.particles().mass[0] * 0.5;
      sim.advance(20000);
      const Particles& p = sim.particles();
      const double e1 = kinetic(sim, 0) + kinetic(sim, 1), px1 = p.mass[0] * p.vx[0] + p.mass[1] * p.vx[1];
      std::printf("stone n %.2g on a disc, offset %.3g m: energy change %.3g %%, disc speed %.3g m/s\n", n, offset,
                  100 * (e1 / e0 - 1), std::hypot(p.vx[1], p.vy[1]));
      EXPECT_GT(std::hypot(p.vx[1], p.vy[1]), 0.1);  // they did collide
      EXPECT_LT(std::abs(e1 / e0 - 1), offset > 0 ? 0.02 : 0.005);
      EXPECT_NEAR(px1, px0, 1e-12);
    }
}

/// Two stones colliding (no gravity, no friction): i from the left at v0, j at rest, j's centre
/// offset by `offset` across the line of motion; i spins at omega0. Returns the kinetic energy
/// before and after, and the largest rise of the energy (kinetic + 0.5 k_n delta^2 from the
/// contact's overlap) between samples every 10 steps, as a fraction of the initial energy.
struct Collision {
  double before, after, worst_rise, restitution;  // restitution: -(v_1x - v_0x) after / before
};
Collision collide(double c_n, double offset, double omega0, double n) {
  PairLaw law = table1_rubble_rubble();
  law.c_n = c_n, law.tangential = TangentialModel::None;
  Scene s = two_material_scene(law, 1e-5, 0, 0);
  const double a = 0.015, b = 0.01;
  s.add_superquadric(0.0, 0.0, 0.0, a, b, n, 0);
  s.add_superquadric(2 * a + 1e-3, offset, 0.3 * offset / b, a, b, n, 0);
  s.particles.vx[0] = 0.5, s.particles.omega[0] = omega0;
  Simulation sim(std::move(s));
  const double e0 = kinetic(sim, 0) + kinetic(sim, 1);
  double e_prev = e0, rise = 0;
  for (int k = 0; k < 20000; ++k) {
    sim.advance(10);
    // overlap of the pair from the contact's force: |F| = k_n delta when c_n = 0 is not
    // assumed; the geometry is recomputed from the positions
    const Particles& p = sim.particles();
    double pe = 0;
    {
      sq::WarmStart phi_i, phi_j;
      sq::ContactGeometry g{};
      const sq::Shape A{a, b, n};
      if (sq::contact_sq_sq<0, 0>(A, p.x[0], p.y[0], std::cos(p.theta[0]), std::sin(p.theta[0]), A, p.x[1], p.y[1],
                                  std::cos(p.theta[1]), std::sin(p.theta[1]), phi_i, phi_j, g) &&
          g.delta > 0)
        pe = 0.5 * law.k_n * g.delta * g.delta;
    }
    const double e = kinetic(sim, 0) + kinetic(sim, 1) + pe;
    rise = std::max(rise, (e - e_prev) / e0);
    e_prev = e;
  }
  const Particles& p = sim.particles();
  return {e0, kinetic(sim, 0) + kinetic(sim, 1), rise, (p.vx[1] - p.vx[0]) / 0.5};
}

TEST(Superquadric, DampedCollisionLosesEnergyMonotonically) {
  // Table 1's c_n = 89 N s/m, n = 4, face on face: the energy (kinetic + 0.5 k_n delta^2) never
  // rises between samples (bound 1e-9 of the initial energy), and the restitution is the linear
  // spring-dashpot's, e = exp(-pi zeta / sqrt(1 - zeta^2)) (REFERENCES 6.1; m_eff = m/2),
  // within 3e-3 (the dashpot's impulse in the step the contact starts, c v dt / (m_eff v) = 1.2e-3).
  const Collision head = collide(89.0, 0.0, 0.0, 4.0);
  const double m_eff = 0.5 * 2650 * sq::area(0.015, 0.01, 4.0), zeta = 89.0 / (2 * std::sqrt(m_eff * 6.2e3));
  const double e = std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta));
  std::printf("damped head-on: energy %.6g -> %.6g J, worst rise %.3g, e %.5f (analytic %.5f)\n", head.before,
              head.after, head.worst_rise, head.restitution, e);
  EXPECT_LT(head.worst_rise, 1e-9);
  EXPECT_NEAR(head.restitution, e, 3e-3);
  // Oblique and spinning (offset 6 mm, one stone turned 0.18 rad, 10 rad/s): the energy falls
  // to 58 % overall, but while the contact point slides over the curved part of a face the
  // virtual circles' radii change and delta_n is not a potential of the relative motion at the
  // contact (eqs. 26-29 are not conservative): the energy rises by up to 2.6e-5 of the initial
  // per 0.1 ms near the largest overlap, where the dashpot works little. Bound 5e-5 (README).
  const Collision obl = collide(89.0, 0.006, 10.0, 4.0);
  std::printf("damped oblique spinning: energy %.6g -> %.6g J, worst rise %.3g\n", obl.before, obl.after,
              obl.worst_rise);
  EXPECT_LT(obl.worst_rise, 5e-5);
  EXPECT_LT(obl.after, 0.7 * obl.before);
}

TEST(Superquadric, UndampedFrictionlessCollisionKeepsEnergy) {
  // c_n = 0, no tangential law: head-on (face on face) within 0.5 %; oblique and spinning
  // (offset 6 mm, 10 rad/s) within 2 %.
  for (double n : {4.0, 2.0, 3.3}) {
    const Collision head = collide(0.0, 0.0, 0.0, n), oblique = collide(0.0, 0.006, 10.0, n);
    const double e_head = head.after / head.before - 1, e_obl = oblique.after / oblique.before - 1;
    std::printf("n %.2g: undamped head-on energy change %.3g %%, oblique spinning %.3g %%\n", n, 100 * e_head,
                100 * e_obl);
    EXPECT_LT(std::abs(e_head), 0.005) << "n " << n;
    EXPECT_LT(std::abs(e_obl), 0.02) << "n " << n;
  }
}

}  // namespace
}  // namespace dem
