// Plain description of a flume: grid, fluids, boundaries, initial water, obstacles, numerics.
// The solver core takes this struct and nothing else (no TOML, no HDF5); flume/run.cpp fills it
// from a case file, the tests fill it directly.
#pragma once
#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace flume {

/// One block of an axis (m); blocks are contiguous. Uniform (`d1` = 0): cells of size `d` from
/// `x0` to `x1`. Graded (`d1` > 0): the spacing changes geometrically from `d` at x0 to `d1` at x1
/// (rule in grid.hpp).
struct Block {
  double x0 = 0, x1 = 0, d = 0, d1 = 0;
  bool graded() const { return d1 > 0; }
};

struct GridSpec {
  std::vector<Block> x, y;  // blocks per axis, uniform or graded
  int refine = 1;           // every spacing divided by this factor
  double max_ratio = 1.1;   // largest ratio of neighbouring cells inside a graded block
};

struct Fluid {
  double rho = 1000.0;  // kg/m^3
  double nu = 1e-6;     // m^2/s, kinematic viscosity
};

enum class BoundaryKind { NoSlip, FreeSlip, Open, Generating, Piston, Radiating };
enum Side { kLeft = 0, kRight = 1, kBottom = 2, kTop = 3 };

/// A polygon (m), counter-clockwise or clockwise; the solid region of an obstacle.
using Polygon = std::vector<std::array<double, 2>>;

/// Initial water: everything below `level` (if set), plus boxes. With `amplitude` the level is
/// level + amplitude cos(2 pi (x - x_crest) / wavelength) (a standing wave at rest).
struct InitialWater {
  bool has_level = false;
  double level = 0.0;  // m
  double amplitude = 0.0, wavelength = 1.0, x_crest = 0.0;
  std::vector<std::array<double, 4>> boxes;  // x0, x1, y0, y1 (m)
};

/// The wave a generating side makes: a steady periodic theory (flume/waves/) at the side's depth.
struct WaveMakerSpec {
  std::string theory = "stream-function";    // airy | stokes2 | stokes5 | cnoidal | stream-function
  double height = 0, period = 0, depth = 0;  // H (m), T (s), still-water depth at the wave maker h (m)
  double ramp_periods = 2;                   // the wave grows from rest over this many periods
  double stroke = 0;                         // piston: full excursion S (m); 0: the stroke for `height` (Biesel)
  int modes = 20;                            // stream function: Fourier modes
  std::string absorption = "broadband";      // active absorption at a generating side: none, shallow-water, broadband
  bool internal_source = false;              // made by an internal source line at source_x, not by a side
  double source_x = 0;                       // m
  // Non-periodic input (theory solitary | solitary-boussinesq | jonswap | bretschneider-mitsuyasu | series):
  // a solitary wave needs height and depth only; a spectrum takes height = Hm0 (JONSWAP) or H1/3
  // (Bretschneider-Mitsuyasu) and period = Tp (JONSWAP) or T1/3; a series is a t,eta record at x = 0.
  double gamma = 3.3;                   // JONSWAP peak enhancement
  int components = 200;                 // random-phase sea: number of components
  long long seed = 1;                   // random-phase sea: seed of the phases
  double repeat_period = 0;             // random-phase sea: the record repeats after this (s); 0: from components
  std::string file;                     // series: the t,eta file (for messages)
  double series_t0 = 0, series_dt = 0;  // series: first time and step of the samples (s)
  std::vector<double> series_eta;       // series: the samples (m)
};

/// A damping zone (sponge): a relaxation of the velocity towards rest between x0 and x1, its
/// strength rising from 0 at x0 to `strength` at x1 as ((x - x0) / (x1 - x0))^2 (1/s); x1 < x0 is a
/// zone on the left, strongest at its left end x1.
struct DampingZone {
  double x0 = 0, x1 = 0, strength = 0;
};

/// A porous zone (a rubble mound, a filter layer): a polygon of stones with porosity n and a
/// representative diameter D. It reduces the open fractions of the cells and faces it covers
/// (open = clear + n porous, the FAVOR fractions), adds inertia lambda = n + (1 - n) C_M and a
/// Forchheimer resistance on the filter velocity U = n u (flume/porous.hpp).
struct PorousZone {
  Polygon polygon;
  double porosity = 0.44;        // n (-)
  double diameter = 0.0153;      // D50 (m)
  double inertia = 1.2;          // C_M of lambda = n + (1 - n) C_M (CADMAS-SURF's form)
  std::string law = "van-gent";  // van-gent | engelund
  double alpha = 1000;           // linear coefficient of the law (-)
  double beta = 1.1;             // quadratic coefficient of the law (-)
  double kc = 0;                 // van Gent's Keulegan-Carpenter number in (1 + 7.5 / KC); 0: steady flow (factor 1)
};

/// The caisson: a named solid whose wet faces are the coupling's panels (flume/caisson.hpp).
/// motion: fixed | sine (u = u_max sin(2 pi t / period), v = v_max sin(...)) | series (t, u, v,
/// omega samples, linear in time) | coupled (the DEM's, through the coupler).
struct CaissonSpec {
  bool present = false;
  Polygon polygon;
  bool has_cog = false;
  std::array<double, 2> cog{0, 0};  // m; default the outline's centroid
  std::string motion = "fixed";
  double u_max = 0, v_max = 0, period = 0;
  std::vector<double> series_t, series_u, series_v, series_omega;
  double max_displacement = 0.5;  // warn when the displacement passes this fraction of the smallest cell
  // A coupled run from a `dem pack` file: the DEM's caisson settled from the drawn pose (dx, dy m,
  // dtheta rad); the outline stays as drawn and the displacement check counts from the drawn pose.
  std::array<double, 3> settled{0, 0, 0};
  bool stop_on_displacement = false;
  // Re-cut the caisson by whole cells when its displacement departs from where its cells put it by
  // more than max_displacement of a cell (Flume::follow_caisson); false: the walls stay as drawn.
  bool recut = false;
};

struct Numerics {
  double cfl = 0.5;            // per-direction Courant number limit (<= 0.5 keeps 0 <= F <= 1)
  double cfl_air = 0.5;        // the same on a face between two cells of air (F < kAirF); = cfl unless set
  double dt_initial = 1e-4;    // s, first step
  double dt_max = 0.01;        // s
  double dt_growth = 1.1;      // largest ratio of one step to the previous
  double dt_hold = 0;          // s; the step held at the lower envelope of its limits over this long (0: off)
  double dt_fixed = 0.0;       // s; > 0: fixed step, refused if above a stability limit
  double dt_min = 1e-6;        // s; an adaptive dt below this stops the run (a runaway, not a flow)
  double poisson_tol = 1e-10;  // relative residual of the pressure solve
  int poisson_max_iter = 500;
  std::string poisson_solver = "mg-cg";  // "mg-cg" | "jacobi-cg" | "eigen-ic-cg"
  double vof_clip = 1e-12;               // |F| and |1 - F| below this are set to 0 / 1 (logged)
  bool density_filter = false;  // rho, mu from a 3x3-smoothed F (Gerris's VariableFiltered) instead of F itself
  int threads = 1;              // OpenMP threads; 0: the runtime's default (OMP_NUM_THREADS or all cores)
};

struct Config {
  GridSpec grid;
  Fluid water{1000.0, 1e-6};
  Fluid air{1.0, 1.48e-5};
  bool air_phase = true;                      // water + air (one-fluid); the only model for now
  std::array<double, 2> gravity{0.0, -9.81};  // m/s^2
  std::array<BoundaryKind, 4> boundary{BoundaryKind::NoSlip, BoundaryKind::NoSlip, BoundaryKind::NoSlip,
                                       BoundaryKind::NoSlip};
  bool right_absorber_tuned = true;  // a radiating right side: its gain tuned to the wave's period
  bool has_wave = false;             // a generating side: its wave
  WaveMakerSpec wave;
  std::vector<DampingZone> damping;
  InitialWater water_init;
  std::vector<double> bed_x, bed_y;  // bed profile, piecewise linear (m); empty: flat bottom of the grid
  std::vector<Polygon> obstacles;
  std::vector<PorousZone> porous;  // empty: no porous model is constructed
  CaissonSpec caisson;
  Numerics numerics;
};

/// Height of the bed at x (m): the profile's linear interpolation, held level beyond its ends; the
/// grid's bottom without a profile.
inline double bed_height(const Config& c, double x) {
  const auto& bx = c.bed_x;
  const auto& by = c.bed_y;
  if (bx.empty()) return c.grid.y.empty() ? 0.0 : c.grid.y.front().x0;
  if (x <= bx.front()) return by.front();
  if (x >= bx.back()) return by.back();
  const std::size_t k = std::size_t(std::upper_bound(bx.begin(), bx.end(), x) - bx.begin());
  return by[k - 1] + (x - bx[k - 1]) / (bx[k] - bx[k - 1]) * (by[k] - by[k - 1]);
}

}  // namespace flume
