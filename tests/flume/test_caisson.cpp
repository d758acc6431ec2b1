// The caisson (flume/caisson.hpp): its panels, the pressure and force on them in still water, an
// outline off the cell faces refused, and a moving wall as a wave maker.
//
// Still water: a caisson at the end of a tank stands on a porous layer (the uplift comes from the
// pores below it) with water to y = 0.3 m in front and air above. The exact gauge pressure is
// rho_w g (0.3 - y) + rho_a g (H - 0.3) in the water and rho_a g (H - y) in the air (p = 0 at the
// open top, H = 0.6 m), linear on every panel, so the panel pressures and the force (Fx from the
// front, Fy = uplift - the air on the top, the moment about the centre of gravity) are exact to
// round-off (bound 1e-12 of rho g h^2).
//
// The moving wall (cases/verification/moving_wall.toml): the caisson's wet face oscillates as a
// piston through the net-flux mechanism and must make Biesel's wave, H / S = 4 sinh^2(kh) /
// (sinh 2kh + 2kh) (REFERENCES.md 2.2), within 3 % at kh = 1 (the bound of the piston side, test
// flume_piston_quick), with the volume budget closed to 1e-12 and the water the wall adds from
// X = 0 to X = S within 2 % of S h of the swept S h plus the wave's mass transport over that half
// period (g H^2 / (8 c) per unit time, 2.5 % of S h: a piston feeds the Stokes drift).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cosim/errors.hpp"
#include "flume/waves/wavemaker.hpp"
#include "gauge_record.hpp"

using namespace flume;

namespace {

Config tank_with_caisson() {
  Config c;
  c.grid.x = {{0.0, 1.2, 0.02}};
  c.grid.y = {{0.0, 0.6, 0.02}};
  c.boundary = {BoundaryKind::NoSlip, BoundaryKind::NoSlip, BoundaryKind::NoSlip, BoundaryKind::Open};
  c.water_init.has_level = true;
  c.water_init.level = 0.3;
  PorousZone z;
  z.polygon = {{0.0, 0.0}, {1.2, 0.0}, {1.2, 0.1}, {0.0, 0.1}};
  c.porous = {z};
  c.caisson.present = true;
  c.caisson.polygon = {{0.8, 0.1}, {1.2, 0.1}, {1.2, 0.5}, {0.8, 0.5}};
  return c;
}

TEST(Caisson, StillWaterPanelForceIsHydrostaticAndUplift) {
  const Config cfg = tank_with_caisson();
  Flume fl(cfg);
  const Caisson& cs = *fl.caisson();
  int front = 0, bottom = 0, back = 0, top = 0;
  for (const Panel& q : cs.panels()) {
    front += q.nx < 0;
    bottom += q.ny < 0;
    back += q.nx > 0;
    top += q.ny > 0;
  }
  EXPECT_EQ(front, 20);
  EXPECT_EQ(bottom, 20);  // over the porous layer
  EXPECT_EQ(back, 0);     // against the right wall
  EXPECT_EQ(top, 20);
  EXPECT_NEAR(cs.cog()[0], 1.0, 1e-14);
  EXPECT_NEAR(cs.cog()[1], 0.3, 1e-14);
  while (fl.time() < 0.5 - 1e-9) {
    fl.stop_at(0.5);
    fl.step();
  }
  const double rw = cfg.water.rho, ra = cfg.air.rho, g = 9.81, H = 0.6, h = 0.3;
  auto p_exact = [&](double y) { return y < h ? rw * g * (h - y) + ra * g * (H - h) : ra * g * (H - y); };
  std::vector<double> p;
  fl.panel_pressures(p);
  const double scale = rw * g * h;
  for (std::size_t k = 0; k < p.size(); ++k)
    EXPECT_NEAR(p[k], p_exact(cs.panels()[k].y), 1e-12 * scale) << cs.panels()[k].side << " y " << cs.panels()[k].y;
  // exact integrals: the front 0.1-0.5 m (water to 0.3, air above), the uplift at y = 0.1, the top at 0.5
  const double a0 = ra * g * (H - h);
  const double Fx = rw * g * 0.5 * 0.2 * 0.2 + a0 * 0.2 + ra * g * (0.2 * (H - h) - 0.5 * 0.2 * 0.2);
  const double uplift = p_exact(0.1) * 0.4, down = p_exact(0.5) * 0.4;
  // Moment about (1.0, 0.3): the front (x = 0.8) pushes +x at height y, M = integral of
  // f(y) = -(y - 0.3) p(y) dy (the uplift and the top are uniform and centred on the CoG). f is
  // quadratic on each side of the level: Simpson's rule there is exact. The panels' sum is the
  // midpoint rule, short of the integral by f'' L^3 / 24 = rho g L^3 / 12 per panel (f'' = -2 p').
  auto f = [&](double y) { return -(y - 0.3) * p_exact(y); };
  auto simpson = [&](double y0, double y1) { return (y1 - y0) / 6 * (f(y0) + 4 * f(0.5 * (y0 + y1)) + f(y1)); };
  const double M = simpson(0.1, 0.3) + simpson(0.3, 0.5);
  double midpoint_gap = 0;
  for (const Panel& q : cs.panels())
    if (q.nx < 0) midpoint_gap += (q.y < h ? rw : ra) * g * q.length * q.length * q.length / 12;
  const auto F = cs.force(p);
  std::printf("force: Fx %.10g (exact %.10g) Fy %.10g (exact %.10g) N/m, M %.8g (exact %.8g less the midpoint rule's "
              "%.3g) N m/m\n",
              F[0], Fx, F[1], uplift - down, F[2], M, midpoint_gap);
  EXPECT_NEAR(F[0], Fx, 1e-12 * scale * h);
  EXPECT_NEAR(F[1], uplift - down, 1e-12 * scale * h);
  EXPECT_NEAR(F[2], M - midpoint_gap, 1e-12 * scale * h * h);
}

TEST(Caisson, OutlineOffTheFacesIsRefused) {
  Config cfg = tank_with_caisson();
  cfg.caisson.polygon = {{0.81, 0.1}, {1.2, 0.1}, {1.2, 0.5}, {0.81, 0.5}};
  try {
    Flume fl(cfg);
    FAIL() << "accepted";
  } catch (const cosim::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("must lie on cell faces"), std::string::npos) << m;
    EXPECT_NE(m.find("the vertex (0.81, 0.1) is not on cell faces, the nearest are x = 0.8"), std::string::npos) << m;
  }
}

TEST(Caisson, MovingWallMakesBieselsWave) {
  const std::string file = "cases/verification/moving_wall.toml";
  const double h = 0.4, kh = 1.0, g = 9.81, k = kh / h, w = std::sqrt(g * k * std::tanh(kh)), T = 2 * M_PI / w;
  const double S = 0.02, u_max = M_PI * S / T;
  const double cg = 0.5 * (w / k) * (1 + 2 * kh / std::sinh(2 * kh));
  const auto x = test::probe_positions(file);
  const double t0 = T + (x.back() - 0.2) / cg + 0.5 * T, t1 = t0 + 6 * T;
  Config cfg = test::case_config(file, {"flume.caisson.period=" + std::to_string(T),
                                        "flume.caisson.u_max=" + std::to_string(u_max)});
  Flume fl(cfg);
  const double V0 = fl.water_volume();
  // The water the wall adds from X = 0 (t = 2 T) to X = S (t = 2.5 T): the swept S h, plus the
  // wave's mass transport that a piston feeds, g H^2 / (8 c) per unit time (second order), over
  // the half period.
  double clipped = 0, source_at_rest = NAN, source_at_extreme = NAN;
  const double t_rest = 2 * T, t_extreme = 2.5 * T;
  fl.stop_at(t_rest);
  const test::GaugeRecord r = test::record_gauges(fl, t1, x, h, 0.5, [&] {
    clipped += fl.last().vof_clipped;
    if (std::isnan(source_at_rest) && fl.time() >= t_rest - 1e-9) {
      source_at_rest = fl.source_total();
      fl.stop_at(t_extreme);
    }
    if (std::isnan(source_at_extreme) && fl.time() >= t_extreme - 1e-9) source_at_extreme = fl.source_total();
  });
  std::vector<std::size_t> all(x.size());
  for (std::size_t m = 0; m < all.size(); ++m) all[m] = m;
  const auto [Hi, Hr] = test::split(r, all, T, h, t0, t1);
  const double H = S * waves::piston_height_to_stroke(kh);
  const double budget =
      (fl.water_volume() - V0 - fl.inflow_total() - fl.source_total() - fl.divergence_total() - clipped) / V0;
  const double c = w / k, swept = source_at_extreme - source_at_rest;
  const double expect = S * h + 9.81 * H * H / (8 * c) * 0.5 * T;
  std::printf("moving wall, kh %.2f: H/S %.4f against Biesel %.4f (%+.2f %%), Kr %.3f; water added from X = 0 to S: "
              "%.5g m^2 against S h + the mass transport = %.5g (%+.2f %%); budget %.1e\n",
              kh, Hi / S, H / S, 100 * (Hi / H - 1), Hr / Hi, swept, expect, 100 * (swept / expect - 1), budget);
  EXPECT_NEAR(Hi, H, 0.03 * H);
  EXPECT_NEAR(swept, expect, 0.02 * S * h);
  EXPECT_LT(std::abs(budget), 1e-12);
}

}  // namespace
