// Porous zones (flume/porous.hpp): the open fractions they cut, water at rest in a mound, and the
// Forchheimer law of steady and accelerating flow through a porous column.
//
// The column: a channel filled with stones (n = 0.44, D = 0.0153 m, the paper's mound), full of
// water, open at both ends (p = 0) and driven by a body force G along it (gravity along x), so
// that the pressure gradient is zero and the filter velocity U = n u obeys
//   dU/dt = n s (G - a U - b |U| U),   s = n / (n + (1 - n) C_M)
// (the u-equation of porous.hpp times n). Steady: a U + b U^2 = G, Forchheimer's head loss with
// the law's a and b (REFERENCES.md 8.1: Engelund 1953, van Gent 1995 in waves2Foam's forms).
// Bounds: the steady U within 0.1 % of the root (the issue asks 1 %; measured 4e-6 at 1.5 s, 13
// time constants; the solver's steady state is the implicit law itself), the transient within 1 % of the steady U of an
// RK4 integration of the ODE (the flume's step is backward Euler on the resistance, dt = 1e-4 s, a fifth of a percent
// of the time constant).
#include <gtest/gtest.h>

#include <cmath>

#include "cosim/errors.hpp"
#include "flume/flume.hpp"
#include "flume/porous.hpp"

using namespace flume;

namespace {

PorousZone stones(const std::string& law) {
  PorousZone z;
  z.porosity = 0.44;
  z.diameter = 0.0153;
  z.inertia = 1.2;
  z.law = law;
  z.alpha = law == "engelund" ? 1000 : 500;
  z.beta = law == "engelund" ? 1.1 : 2.0;
  return z;
}

Config column(const PorousZone& z, double G) {
  Config c;
  c.grid.x = {{0.0, 0.4, 0.02}};
  c.grid.y = {{0.0, 0.1, 0.02}};
  c.boundary = {BoundaryKind::Open, BoundaryKind::Open, BoundaryKind::FreeSlip, BoundaryKind::FreeSlip};
  c.gravity = {G, 0.0};
  c.water_init.has_level = true;
  c.water_init.level = 1.0;  // above the top: full of water
  PorousZone zz = z;
  zz.polygon = {{-1.0, -1.0}, {1.4, -1.0}, {1.4, 1.1}, {-1.0, 1.1}};  // beyond the ends: every face in the stones
  c.porous = {zz};
  c.numerics.dt_max = 1e-4;
  return c;
}

double filter_velocity(const Flume& fl, double n) {
  const Grid& g = fl.grid();
  return n * fl.fields().u[std::size_t(g.fx(g.nx / 2, g.ny / 2))];
}

class Column : public ::testing::TestWithParam<const char*> {};

TEST_P(Column, SteadyAndAcceleratingFlowFollowTheForchheimerLaw) {
  const PorousZone z = stones(GetParam());
  const double nu = 1e-6, U_target = 0.05;
  double a, b;
  Porous::coefficients(z, nu, a, b);
  const double G = a * U_target + b * U_target * U_target;
  ASSERT_NEAR(Porous::steady_gradient(z, nu, U_target), G, 1e-12 * G);
  Flume fl(column(z, G));
  const double n = z.porosity, s = n / (n + (1 - n) * z.inertia);
  auto rhs = [&](double U) { return n * s * (G - a * U - b * std::abs(U) * U); };
  double U = 0, t = 0, worst = 0;
  const double h = 1e-5;
  while (fl.time() < 1.5 - 1e-9) {  // 13 time constants
    const double t_next = std::min(1.5, fl.time() + 0.01);
    fl.stop_at(t_next);
    while (fl.time() < t_next - 1e-12) fl.step();
    while (t < fl.time() - 1e-12) {  // RK4 on the ODE to the same time
      const double dt = std::min(h, fl.time() - t);
      const double k1 = rhs(U), k2 = rhs(U + 0.5 * dt * k1), k3 = rhs(U + 0.5 * dt * k2), k4 = rhs(U + dt * k3);
      U += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      t += dt;
    }
    worst = std::max(worst, std::abs(filter_velocity(fl, n) - U));
  }
  const double U_flume = filter_velocity(fl, n);
  std::printf("%s: a %.4g 1/s, b %.4g 1/m, G %.4g m/s^2: U %.6g m/s (law %.6g), worst transient error %.3g %%\n",
              GetParam(), a, b, G, U_flume, U_target, 100 * worst / U_target);
  EXPECT_NEAR(U_flume, U_target, 1e-3 * U_target);
  EXPECT_LT(worst, 1e-2 * U_target);
  // the flow is uniform: every face in the column carries the same velocity
  const auto& u = fl.fields().u;
  for (int j = 0; j < fl.grid().ny; ++j)
    for (int i = 0; i <= fl.grid().nx; ++i)
      EXPECT_NEAR(n * u[std::size_t(fl.grid().fx(i, j))], U_flume, 1e-6 * U_flume);
}

INSTANTIATE_TEST_SUITE_P(Laws, Column, ::testing::Values("van-gent", "engelund"));

// A mound (a trapezoid, the paper's: crest 1.2 m, 1:3 slopes, 0.1 m high) under still water in a
// closed tank: the open fractions are the exact cut (sum of the open areas = the tank less
// (1 - n) of the mound's area, to round-off), and the water stays at rest to round-off (gravity
// and the pressure gradient carry the same gamma / lambda in the pores).
TEST(PorousMound, CutIsExactAndStillWaterStaysStill) {
  Config c;
  c.grid.x = {{0.0, 2.4, 0.02}};
  c.grid.y = {{0.0, 0.3, 0.02}, {0.3, 0.6, 0.015}};
  c.boundary = {BoundaryKind::NoSlip, BoundaryKind::NoSlip, BoundaryKind::NoSlip, BoundaryKind::Open};
  c.water_init.has_level = true;
  c.water_init.level = 0.4;
  PorousZone z = stones("van-gent");
  z.polygon = {{0.301, 0.0}, {2.099, 0.0}, {1.7993, 0.1003}, {0.6007, 0.1003}};  // cuts cells at an angle
  c.porous = {z};
  Flume fl(c);
  const Grid& g = fl.grid();
  double open = 0;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) open += fl.apertures().Vc[std::size_t(g.c(i, j))] * g.dx[i] * g.dy[j];
  double area = 0;
  for (std::size_t k = 0; k < z.polygon.size(); ++k) {
    const auto &p = z.polygon[k], &q = z.polygon[(k + 1) % z.polygon.size()];
    area += 0.5 * (p[0] * q[1] - q[0] * p[1]);
  }
  const double expect = 2.4 * 0.6 - (1 - z.porosity) * std::abs(area);
  EXPECT_NEAR(open, expect, 1e-13 * expect);
  int porous_cells = 0;
  for (double p : fl.porous()->cell_porosity()) porous_cells += p < 1;
  EXPECT_GT(porous_cells, 400);
  while (fl.time() < 1.0 - 1e-9) {
    fl.stop_at(1.0);
    fl.step();
  }
  double umax = 0;
  for (double u : fl.fields().u) umax = std::max(umax, std::abs(u));
  for (double v : fl.fields().v) umax = std::max(umax, std::abs(v));
  std::printf("still water over the mound, 1 s: max |u| %.3g m/s\n", umax);
  EXPECT_LT(umax, 1e-12);
}

TEST(PorousZones, OverlapWithASolidIsRefused) {
  Config c;
  c.grid.x = {{0.0, 1.0, 0.05}};
  c.grid.y = {{0.0, 0.5, 0.05}};
  c.boundary[kTop] = BoundaryKind::Open;
  c.obstacles = {{{0.4, 0.0}, {0.6, 0.0}, {0.6, 0.3}, {0.4, 0.3}}};
  PorousZone z = stones("van-gent");
  z.polygon = {{0.2, 0.0}, {0.5, 0.0}, {0.5, 0.2}, {0.2, 0.2}};
  c.porous = {z};
  try {
    Flume fl(c);
    FAIL() << "an overlap was accepted";
  } catch (const cosim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("flume.porous[0] overlaps a solid"), std::string::npos) << e.what();
  }
}

}  // namespace
