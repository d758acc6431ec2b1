// `dem pack`: the rubble mound of a case as a settled packing of stones (issue 11).
//
//   1. stones drawn from the grading (area-equivalent diameter d, uniform or log-normal between
//      d_min and d_max), aspect b/a and exponent n (uniform in their ranges), a random angle;
//   2. placed on a lattice above the bed between two side walls at the mound's toes, deposited
//      under gravity with the case's contact law and dem.dt until nearly at rest (10 x the threshold);
//   3. stones whose centre lies below base_level + fixed_layer D50 are fixed (a rough base);
//   4. trimmed to the profile (stones whose centre lies above it are removed), the side walls
//      removed, settled again without damping until the kinetic energy per free stone is below
//      rest_energy x m50 g D50 (m50 the mass of a stone of diameter D50); then stone by stone:
//      0.1 s undamped in which no free stone may move farther than 0.002 D50, else damped until
//      every stone's energy is below that threshold, and checked again;
//   5. with a caisson: set on the highest stone under it and settled with the mound under its
//      weight and the still water on its panels, damped (viscous, -damping m v: the equilibrium is
//      the undamped one) until at rest, then 0.1 s undamped, at whose end the stones and the
//      caisson (no point faster than caisson_rest_speed) must still be at rest.
// The 2-D area porosity is 1 - (area of the stones' parts inside the trapezoid) / (trapezoid's
// area), the stones' parts counted on a grid of cells D50 / 20 wide.
// Units: SI. Stability: the case's dt check applies to the stones' pairs (run.cpp).
#pragma once
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "model.hpp"
#include "mound.hpp"
#include "simulation.hpp"

namespace dem {

/// The caisson to set on the packed mound (a [[dem.body]] rectangle with role = "caisson").
struct PackCaisson {
  bool present = false;
  std::string name = "caisson";
  double x0 = 0, width = 0.4, height = 0.4, diameter = 0.02, mass = 280;  // m, kg per thickness
  double cog_dx = 0, cog_dy = 0;  // m: the centre of gravity from the rectangle's centre
  double drawn_y0 = 0;            // m: the base as the case draws it (the flume's outline)
  double inertia = 0;             // kg m^2 (0: m (B^2 + H^2) / 12)
  int material = 0;
  std::vector<int> edges{0, 1, 2, 3};  // wet edges of the rectangle outline (panels.hpp)
  double panel_dx = 0.02, panel_dy = 0.02;
};

struct PackSpec {
  MoundProfile mound;
  double d50 = 0.0153;      // m: the grading's median, area-equivalent diameter
  double d_min = 0.0115;    // m
  double d_max = 0.0191;    // m
  bool lognormal = false;   // log-normal (median d50, sigma_ln below) cut to [d_min, d_max], else uniform
  double sigma_ln = 0.15;   // -: standard deviation of ln d
  double aspect_min = 0.6;  // b/a
  double aspect_max = 1.0;
  double n_min = 4.0, n_max = 4.0;  // exponent range
  unsigned long seed = 1;
  double fixed_layer = 0.7;   // D50: stones with centre below base + this x D50 are fixed
  double rest_energy = 1e-5;  // kinetic energy per free stone / (m50 g D50) that counts as at rest
  double max_time = 2.0;      // s of simulated time per stage before giving up
  double damping = 20.0;      // 1/s: viscous damping of the free velocities in the last settling (then a check without)
  double caisson_rest_speed = 1e-4;  // m/s: the caisson is at rest when no point of it moves faster over 0.05 s
  double fill = 1.15;                // stones generated / stones estimated to fill the toe-to-toe box to the crest
  int material = 0;                  // stones' material
  int wall_material = 0;             // side walls' and bed's material
  PackCaisson caisson;               // set on the trimmed mound before the last settling
};

struct PackResult {
  std::unique_ptr<Simulation> sim;  // the settled packing, ready to write
  std::size_t generated = 0, stones = 0, fixed = 0;
  double porosity = 0;                       // 2-D area porosity of the trapezoid
  double energy_per_stone = 0;               // J: at the end, per free stone
  double rest_threshold = 0;                 // J per free stone
  double deposit_time = 0, settle_time = 0;  // s simulated
  double highest_above = 0;                  // m: the largest height of a stone's centre above the profile
  bool at_rest = false;
  double bed_x0 = 0, bed_x1 = 0;                 // the bed wall's ends at base_level
  int caisson = -1;                              // its body index in sim, -1: none
  double caisson_y0 = 0;                         // m: where its base was set
  std::array<double, 3> caisson_drawn{0, 0, 0};  // its centre of gravity as the case draws it (x, y, theta)
  // The caisson while it settles, one row per 1 ms: t (s from its placing), x, y, theta, vx, vy, omega.
  std::vector<double> caisson_trace;
  double caisson_speed = 0;   // m/s: the largest speed of a point of the caisson over the last 0.05 s
  double caisson_energy = 0;  // J: its kinetic energy at the end
  bool caisson_at_rest = false;
};

/// Pack the mound. `base` holds settings, materials and laws (its particles and walls are not used).
PackResult pack_mound(const Scene& base, const PackSpec& spec, const std::function<void(const std::string&)>& log);

/// The profile's height at x (base_level outside the toes).
double profile_height(const MoundProfile& m, double x);

/// 2-D area porosity of the trapezoid given the particles (cells of size h).
double trapezoid_porosity(const Particles& p, const MoundProfile& m, double h);

}  // namespace dem
