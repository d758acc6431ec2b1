// Rigid bodies and resting contact.
// - A body drifting free of contacts conserves momentum and angular momentum to round-off, and
//   its members stay rigid (central differences with no force are exact for uniform motion).
// - Two clumps and a free disc colliding: total linear momentum is conserved to round-off
//   (contact forces are equal and opposite; gravity off).
// - A column of discs resting on a wall stays at rest: no creep over 1e5 steps (the static
//   solution of the linear springs is an exact fixed point of the scheme once the oscillation
//   from the start has been damped).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "scenes.hpp"
#include "simulation.hpp"

namespace dem {
namespace {

Scene clump_scene(double gx, double gy) {
  Scene s = two_material_scene(table1_rubble_caisson(), 2e-5, gx, gy);
  return s;
}

TEST(RigidBody, FreeDriftConservesMomentumAndAngularMomentum) {
  Scene s = clump_scene(0, 0);
  const int b =
      add_rectangle_body(s, "caisson", 0.0, 0.0, 0.4, 0.4, 0.02, 0, 280.0, 0.2, 0.15, 280.0 * (0.16 + 0.16) / 12);
  s.bodies.vx[b] = 0.3, s.bodies.vy[b] = -0.1, s.bodies.omega[b] = 0.7;
  Simulation sim(std::move(s));
  const Bodies& B = sim.bodies();
  auto L = [&] { return B.inertia[0] * B.omega[0] + B.mass[0] * (B.x[0] * B.vy[0] - B.y[0] * B.vx[0]); };
  const double px0 = B.mass[0] * B.vx[0], py0 = B.mass[0] * B.vy[0], L0 = L();
  const Particles& p = sim.particles();
  const int m0 = B.first_member[0], m1 = m0 + B.member_count[0] - 1;
  const double span0 = std::hypot(p.x[m1] - p.x[m0], p.y[m1] - p.y[m0]);
  sim.advance(20000);
  EXPECT_GT(std::abs(B.theta[0]), 0.2);  // it really turned
  std::printf("free drift: px %.1e, py %.1e, L %.1e (relative); span %.1e m; member velocity %.1e, %.1e m/s\n",
              B.mass[0] * B.vx[0] / px0 - 1, B.mass[0] * B.vy[0] / py0 - 1, L() / L0 - 1,
              std::hypot(p.x[m1] - p.x[m0], p.y[m1] - p.y[m0]) - span0,
              p.vx[m1] - (B.vx[0] - B.omega[0] * (p.y[m1] - B.y[0])),
              p.vy[m1] - (B.vy[0] + B.omega[0] * (p.x[m1] - B.x[0])));
  // measured: all of these exact to the bit after 20,000 steps; bounds 1e-15 (relative, m, m/s)
  EXPECT_NEAR(B.mass[0] * B.vx[0], px0, 1e-15 * std::abs(px0));
  EXPECT_NEAR(B.mass[0] * B.vy[0], py0, 1e-15 * std::abs(py0));
  EXPECT_NEAR(L(), L0, 1e-15 * std::abs(L0));
  EXPECT_NEAR(std::hypot(p.x[m1] - p.x[m0], p.y[m1] - p.y[m0]), span0, 1e-15);
  // members move with the body: member velocity = V + Omega x r
  const double rx = p.x[m1] - B.x[0], ry = p.y[m1] - B.y[0];
  EXPECT_NEAR(p.vx[m1], B.vx[0] - B.omega[0] * ry, 1e-15);
  EXPECT_NEAR(p.vy[m1], B.vy[0] + B.omega[0] * rx, 1e-15);
}

TEST(RigidBody, CaissonTiltsUnderAMomentAsItsBaseSpringsSay) {
  // The caisson (0.4 m x 0.4 m, 280 kg) on the seabed, rubble-caisson law (k_n 6.2e4 per contact),
  // with a constant moment M. Its 39 overlapped base discs at offsets x_k are normal springs in
  // parallel: vertical stiffness 39 k_n, rotational k_n sum x_k^2, less the weight's overturning
  // W h (h: centre of gravity above the base). Static answers: settlement W / (39 k_n) and tilt
  // theta = M / (k_n sum x_k^2 - W h). This checks the members' torque about the centre of
  // gravity and their rigid placement.
  Scene s = clump_scene(0, -9.81);
  s.add_wall(-1, 0, 2, 0, 1);
  const double mass = 280, M = 50;
  const int b = add_rectangle_body(s, "caisson", 0.0, 0.0, 0.4, 0.4, 0.02, 0, mass, 0.2, 0.2, mass * 0.32 / 12);
  s.bodies.forcing[b].moment = M;
  double sum_x2 = 0;
  int base = 0;
  for (int m = s.bodies.first_member[b]; m < s.bodies.first_member[b] + s.bodies.member_count[b]; ++m)
    if (std::abs(s.bodies.member_dy[m] + 0.19) < 1e-12) sum_x2 += s.bodies.member_dx[m] * s.bodies.member_dx[m], ++base;
  ASSERT_EQ(base, 39);
  Simulation sim(std::move(s));
  sim.advance(100000);  // 2 s: the rocking (zeta about 0.15) has died out
  const double k_n = 6.2e4, W = mass * 9.81;
  const double settle = W / (base * k_n), theta = M / (k_n * sum_x2 - W * 0.2);
  std::printf("settlement %.4e m (static %.4e), tilt %.4e rad (static %.4e)\n", 0.2 - sim.bodies().y[0], settle,
              sim.bodies().theta[0], theta);
  // measured: settlement +1.8e-4, tilt -2.0e-3 (relative) from the static answers; bounds 1e-3, 2e-2
  EXPECT_NEAR(0.2 - sim.bodies().y[0], settle, 1e-3 * settle);
  EXPECT_NEAR(sim.bodies().theta[0], theta, 0.02 * theta);
  EXPECT_LT(std::abs(sim.bodies().omega[0]), 1e-4);  // at rest: the rocking would be ~0.1 rad/s
}

TEST(RigidBody, CollisionConservesLinearMomentum) {
  Scene s = clump_scene(0, 0);
  const double d = 0.03, m = 2650 * std::numbers::pi * 0.25 * d * d;
  const int a = s.add_body("a", {0.0, 0.03}, {0.0, 0.0}, {d, d}, 0, 2 * m, 0.015, 0.0, 0.01);
  const int b = s.add_body("b", {0.08, 0.08}, {0.005, 0.035}, {d, d}, 0, 3 * m, 0.08, 0.02, 0.02);
  const std::size_t i = s.add_disc(0.05, -0.04, d, 0);
  s.bodies.vx[a] = 0.5, s.bodies.omega[a] = 2.0, s.bodies.vx[b] = -0.3;
  s.particles.vy[i] = 0.4;
  Simulation sim(std::move(s));
  auto momentum = [&](double& px, double& py) {
    const Bodies& B = sim.bodies();
    const Particles& p = sim.particles();
    px = py = 0;
    for (std::size_t k = 0; k < B.size(); ++k) px += B.mass[k] * B.vx[k], py += B.mass[k] * B.vy[k];
    for (std::size_t k = 0; k < p.size(); ++k)
      if (p.inv_mass[k] > 0) px += p.mass[k] * p.vx[k], py += p.mass[k] * p.vy[k];
  };
  double px0, py0, px, py;
  momentum(px0, py0);
  long touching = 0;
  for (int k = 0; k < 10000; ++k) {
    sim.step();
    touching += sim.contacts().contacts;
  }
  momentum(px, py);
  EXPECT_GT(touching, 100);  // they did collide
  std::printf("collision: px %.1e, py %.1e kg m/s (of %.3g, %.3g)\n", px - px0, py - py0, px0, py0);
  // measured 2.2e-15 and 5.6e-16 kg m/s (of 0.19, 0.75); bound 1e-14
  EXPECT_NEAR(px, px0, 1e-14);
  EXPECT_NEAR(py, py0, 1e-14);
}

TEST(RestingContact, ColumnOfDiscsDoesNotCreep) {
  // Ten discs stacked on a floor under gravity, the stiff rubble law (Table 1 springs x100,
  // dashpots x10; with Table 1's own springs the bottom contact would take 10 m g / k_n = 3 cm,
  // a whole diameter). Contact k carries (10 - k) m g. After settling, 1e5 more steps must not
  // move them.
  const PairLaw stiff = stiffened(table1_rubble_rubble(), 100);
  const double k_n = stiff.k_n;
  Scene s = two_material_scene(stiff, 2e-5, 0, -9.81);
  const double d = 0.03, m = 2650 * std::numbers::pi * 0.25 * d * d;
  s.add_wall(-1, 0, 1, 0, 1);
  double y = 0.5 * d - 10 * m * 9.81 / k_n;
  for (int k = 0; k < 10; ++k) {
    s.add_disc(0.0, y, d, 0);
    y += d - (9 - k) * m * 9.81 / k_n;  // start near the static overlaps
  }
  Simulation sim(std::move(s));
  sim.advance(50000);  // settle (1 s)
  const std::vector<double> x0 = sim.particles().x, y0 = sim.particles().y;
  sim.advance(100000);
  double drift = 0, speed = 0;
  for (std::size_t k = 0; k < x0.size(); ++k) {
    drift = std::max(drift, std::hypot(sim.particles().x[k] - x0[k], sim.particles().y[k] - y0[k]));
    speed = std::max(speed, std::hypot(sim.particles().vx[k], sim.particles().vy[k]));
  }
  std::printf("column: drift %.1e m, speed %.1e m/s, kinetic energy %.1e J/m, bottom overlap %.1e m off\n", drift,
              speed, sim.kinetic_energy(), 0.5 * d - sim.particles().y[0] - 10 * m * 9.81 / k_n);
  // measured: drift 0, speed 2.5e-14 m/s, kinetic energy 1.5e-27 J/m; bounds 1e-15 m, 2.5e-13 m/s, 2e-26 J/m
  EXPECT_LT(drift, 1e-15);
  EXPECT_LT(speed, 2.5e-13);
  EXPECT_LT(sim.kinetic_energy(), 2e-26);
  // the bottom contact carries the whole column's weight: overlap 10 m g / k_n (3e-4 m); measured
  // 5e-20 m off (below the round-off of y, 2e-18 m), bound 1e-17 m
  EXPECT_NEAR(0.5 * d - sim.particles().y[0], 10 * m * 9.81 / k_n, 1e-17);
}

TEST(RestingContact, SubmergedWeightBelowStillWater) {
  // A stone whose centre is below the still-water level weighs (rho_s - rho_w) g V: its resting
  // overlap on the bed is that over k_n; one above the level rests on its full weight.
  const PairLaw stiff = stiffened(table1_rubble_rubble(), 100);
  Scene s = two_material_scene(stiff, 2e-5, 0, -9.81);
  s.settings.still_water_level = 0.5;
  s.settings.water_density = 1000.0;
  const double d = 0.03, V = std::numbers::pi * 0.25 * d * d;
  s.add_wall(-1, 0, 1, 0, 1);  // the bed, under water
  s.add_wall(2, 1, 4, 1, 1);   // a ledge above the water
  s.add_disc(0.0, 0.5 * d, d, 0);
  s.add_disc(3.0, 1.0 + 0.5 * d, d, 0);
  Simulation sim(std::move(s));
  sim.advance(50000);
  const double wet = (2650 - 1000) * 9.81 * V / stiff.k_n, dry = 2650 * 9.81 * V / stiff.k_n;
  std::printf("resting overlaps: wet %.1e, dry %.1e (relative)\n", (0.5 * d - sim.particles().y[0]) / wet - 1,
              (1.0 + 0.5 * d - sim.particles().y[1]) / dry - 1);
  // measured -8.7e-13 (wet) and 1.0e-10 (dry, relative); bounds 1e-11, 1e-9
  EXPECT_NEAR(0.5 * d - sim.particles().y[0], wet, 1e-11 * wet);
  EXPECT_NEAR(1.0 + 0.5 * d - sim.particles().y[1], dry, 1e-9 * dry);
}

TEST(RestingContact, ConvexCornerOfAWallGivesOneContact) {
  // A disc balanced on the apex of a polyline roof: the two segments share the vertex, which
  // must push once (overlap m g / k_n), not twice.
  const PairLaw stiff = stiffened(table1_rubble_rubble(), 100);
  Scene s = two_material_scene(stiff, 2e-5, 0, -9.81);
  const double d = 0.03, m = 2650 * std::numbers::pi * 0.25 * d * d;
  s.add_wall(-1, -1, 0, 0, 1);
  s.add_wall(0, 0, 1, -1, 1, true);
  s.add_disc(0.0, 0.5 * d, d, 0);
  Simulation sim(std::move(s));
  sim.advance(10000);
  EXPECT_EQ(sim.contacts().contacts, 1);
  std::printf("corner: overlap %.1e (relative)\n", (0.5 * d - sim.particles().y[0]) / (m * 9.81 / stiff.k_n) - 1);
  // measured 9.8e-13 (relative), bound 1e-11 (a corner that pushed twice would halve it)
  EXPECT_NEAR(0.5 * d - sim.particles().y[0], m * 9.81 / stiff.k_n, 1e-11 * m * 9.81 / stiff.k_n);
}

// A body with a prescribed sine motion (dem.body[].motion = "sine", the forced caisson of the
// paper's 3.2 in a coupled run): its centre is at X0 + (u_max T / 2 pi)(1 - cos(2 pi t / T)) at
// every whole step, whatever dt, its velocity the step's mean, no rotation, and a disc it strikes
// does not slow it (forces move nothing). Exact up to round-off: bounds 1e-12 m, 1e-9 m/s.
TEST(RigidBody, PrescribedSineMotionIsExactAndPushesWhatItMeets) {
  Scene s = clump_scene(0, 0);
  const int b =
      add_rectangle_body(s, "caisson", 0.0, 0.0, 0.4, 0.4, 0.02, 0, 280.0, 0.2, 0.2, 280.0 * (0.16 + 0.16) / 12);
  s.bodies.prescribed[std::size_t(b)] = {0.15, 0.0, 2.0, 0.2, 0.2, 0.0};
  s.add_disc(0.42, 0.2, 0.03, 0);  // a stone just beside the front face: struck at once
  const double dt = s.settings.dt;
  Simulation sim(std::move(s));
  const Bodies& B = sim.bodies();
  const double w = 2 * std::numbers::pi / 2.0;
  double worst_x = 0, worst_v = 0;
  for (int k = 1; k <= 50000; ++k) {  // 1 s: half a period, the caisson travels 0.0955 m
    sim.advance(1);
    const double t = k * dt, x = 0.2 + 0.15 / w * (1 - std::cos(w * t));
    const double v = 0.15 / w * (std::cos(w * (t - dt)) - std::cos(w * t)) / dt;
    worst_x = std::max(worst_x, std::abs(B.x[0] - x)), worst_v = std::max(worst_v, std::abs(B.vx[0] - v));
    ASSERT_EQ(B.y[0], 0.2);
    ASSERT_EQ(B.theta[0], 0.0);
  }
  EXPECT_LT(worst_x, 1e-12);
  EXPECT_LT(worst_v, 1e-9);
  EXPECT_GT(sim.particles().x[sim.particles().size() - 1], 0.42 + 0.09);  // the stone was pushed ahead
}

}  // namespace
}  // namespace dem
