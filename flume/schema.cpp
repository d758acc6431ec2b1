// Keys of the [flume] section of a case file. flume/run.cpp maps them onto flume::Config.
#include "cosim/case.hpp"

namespace cosim {

void declare_flume_keys(Schema& s) {
  s.section("flume", "The flume solver: 2-D Navier-Stokes, water and air, VOF free surface.");

  s.section("flume.grid", "Staggered Cartesian grid from uniform and graded blocks per axis.", false);
  s.table("flume.grid.x", 0, "m", Range::any(),
          "Blocks along x, rows [x0, x1, dx] (uniform: cells of size dx from x0 to x1, a whole number of them) or "
          "[x0, x1, dx0, dx1] (graded: the spacing changes geometrically from dx0 at x0 to dx1 at x1, both met "
          "within 1/(2(n - 1)) of themselves, n the block's cells); blocks follow each other.")
      .rows_of({3, 4});
  s.table("flume.grid.y", 0, "m", Range::any(),
          "Blocks along y, rows [y0, y1, dy] or [y0, y1, dy0, dy1], as flume.grid.x.")
      .rows_of({3, 4});
  s.integer("flume.grid.refine", 1, "-", Range::closed(1, 64),
            "Every grid spacing (dx, and dx0 and dx1 of a graded block) is divided by this factor.");
  s.real("flume.grid.max_ratio", 1.1, "-", Range{1.0, 2.0, true, false},
         "Largest ratio of neighbouring cells inside a graded block (refused above it, with the shortest length "
         "that fits); a jump larger than this where two blocks meet is a warning.");

  s.section("flume.time", "Time step: adaptive from the stability limits of every term, or fixed.", false);
  s.real("flume.time.cfl", 0.5, "-", Range{0.0, 0.5, true, false},
         "Courant number limit per direction, |u| dt / dx (open fractions included); <= 0.5 keeps 0 <= F <= 1.");
  s.real("flume.time.cfl_air", 0.0, "-", Range::closed(0.0, 0.5),
         "Courant number limit on the faces between two cells of air (F below 1e-6 on both sides); 0: "
         "flume.time.cfl. No water crosses such a face in the step, so the VOF sweeps stay bounded up to 0.5, and "
         "the air's advection is stable to 0.5 per direction: a cfl below 0.5 chosen for the water's accuracy "
         "need not hold the step to the air's spurious jets above a breaking crest.");
  s.real("flume.time.dt_initial", 1e-4, "s", Range::positive(), "First time step (adaptive dt).");
  s.real("flume.time.dt_max", 0.01, "s", Range::positive(), "Largest time step (adaptive dt).");
  s.real("flume.time.dt_growth", 1.1, "-", Range::closed(1.0, 2.0),
         "Largest ratio of a time step to the one before (adaptive dt).");
  s.real("flume.time.dt_hold", 0.0, "s", Range::non_negative(),
         "Hold the adaptive step at the lower envelope of its limits over the last dt_hold seconds (the "
         "time-weighted 10 % quantile of the smallest limit), so that it does not follow the phase of the waves: "
         "a step that swings at twice a standing wave's frequency pumps it up (README: the time step and "
         "standing waves). About a wave period where the step is near its limits and the waves stand (a "
         "reflecting wall or caisson, sloshing); 0: off.");
  s.real("flume.time.dt_min", 1e-6, "s", Range::positive(),
         "An adaptive time step below this stops the run with the place of the fastest face (a runaway).");
  s.real("flume.time.dt", 0.0, "s", Range::non_negative(),
         "Fixed time step; 0: adaptive. A fixed step above a stability limit is refused with that limit.");

  s.section("flume.water", "Water: the heavy phase.", false);
  s.real("flume.water.density", 1000.0, "kg/m^3", Range::positive(), "Density of water.");
  s.real("flume.water.viscosity", 1e-6, "m^2/s", Range::non_negative(), "Kinematic viscosity of water.");
  s.section("flume.air", "Air: the light phase, computed as a fluid (trapped air, impact pressures).", false);
  s.real("flume.air.density", 1.0, "kg/m^3", Range::positive(), "Density of air.");
  s.real("flume.air.viscosity", 1.48e-5, "m^2/s", Range::non_negative(), "Kinematic viscosity of air.");
  s.real("flume.gravity", 9.81, "m/s^2", Range::non_negative(), "Gravitational acceleration, acting in -y.");

  s.section("flume.boundary", "Boundary kind of each side of the domain (README: flume, boundaries).", false);
  s.option("flume.boundary.left", "no-slip", {"no-slip", "free-slip", "generating", "piston"},
           "Left side (x min): a no-slip or free-slip wall; generating: the wave of [flume.wave] enters here (its "
           "velocity and surface); piston: a full-height wall moving with the stroke and period of [flume.wave]. "
           "Both need an open top.");
  s.option(
      "flume.boundary.right", "no-slip", {"no-slip", "free-slip", "radiating"},
      "Right side (x max): a no-slip or free-slip wall (waves are absorbed by a [[flume.damping]] zone before it), or "
      "radiating: waves leave through it (an absorbing velocity from the surface in its last column; needs an open "
      "top).");
  s.option("flume.boundary.right_absorber", "tuned", {"tuned", "shallow-water"},
           "radiating: the absorbing velocity's gain. tuned: matched to a linear wave of [flume.wave]'s period "
           "(exact there; Kr 0.7 % on the Stokes II regular waves at kh 0.96, 1.3 % on linear waves at kh 2), the "
           "shallow-water gain without a [flume.wave]; shallow-water: sqrt(g/h), a long wave's (6.5 % at kh 0.96, "
           "17 % at kh 2, as its linear theory says).");
  s.option("flume.boundary.bottom", "no-slip", {"no-slip", "free-slip"},
           "Bottom (y min): a no-slip or free-slip wall.");
  s.option("flume.boundary.top", "open", {"open", "no-slip", "free-slip"},
           "Top (y max): open (p = 0 outside, zero-gradient velocity: the atmosphere) or a no-slip or free-slip lid.");

  s.section("flume.wave",
            "The wave a generating side makes: a steady periodic theory at the wave maker's depth, ramped up from "
            "rest; a solitary wave; or an irregular sea (README: wave generation).");
  s.option("flume.wave.theory", "stream-function",
           {"stream-function", "airy", "stokes2", "stokes5", "cnoidal", "solitary", "solitary-boussinesq", "jonswap",
            "bretschneider-mitsuyasu", "series"},
           "Wave theory: stream-function (Fenton's Fourier method, any height below breaking), airy (linear), "
           "stokes2, stokes5 (Fenton 1985), cnoidal (first order); solitary (Grimshaw 1971, third order) or "
           "solitary-boussinesq (first order): one wave whose crest starts outside the flume and runs in (no period, "
           "no ramp, no return current); jonswap (height Hm0, period Tp, gamma) or bretschneider-mitsuyasu (height "
           "H1/3, period T1/3; Goda 2000): a linear random-phase sea of `components` Airy waves; series: the t,eta "
           "record of flume.wave.file at x = 0 as a linear sea. The start-up log says whether it is valid there.");
  s.real("flume.wave.height", std::nullopt, "m", Range::positive(),
         "Wave height H, crest to trough (periodic), the crest above still water (solitary), Hm0 = 4 sqrt(m0) "
         "(jonswap) or H1/3 (bretschneider-mitsuyasu); not used by series.")
      .optional();
  s.real("flume.wave.period", std::nullopt, "s", Range::positive(),
         "Wave period T; the peak period Tp (jonswap) or T1/3 (bretschneider-mitsuyasu). Required except for "
         "solitary waves and series.")
      .optional();
  s.real("flume.wave.depth", std::nullopt, "m", Range::positive(),
         "Still-water depth at the wave maker h: the still level is the bed at the left side plus h, and must be "
         "flume.initial.level.");
  s.real("flume.wave.ramp_periods", 2.0, "-", Range::non_negative(),
         "The wave grows from rest as (1 - cos(pi t / t_r)) / 2 over t_r = this many periods (peak periods for a "
         "sea; 0: at once). A solitary wave is not ramped.");
  s.integer("flume.wave.modes", 20, "-", Range::closed(1, 128), "Fourier modes of the stream-function theory.");
  s.real("flume.wave.gamma", 3.3, "-", Range::closed(1.0, 10.0),
         "jonswap: peak enhancement factor gamma (1: Pierson-Moskowitz).");
  s.integer("flume.wave.components", 200, "-", Range::closed(1, 2048),
            "jonswap, bretschneider-mitsuyasu: number of Airy components, equally spaced over [0.5, 4] f_p; the sea "
            "repeats after components / (3.5 f_p).");
  s.real("flume.wave.repeat_period", std::nullopt, "s", Range::positive(),
         "jonswap, bretschneider-mitsuyasu: the sea repeats after this (the frequency step is its inverse); sets "
         "the number of components (ceil(3.5 f_p T_R), at most 2048) in place of flume.wave.components.")
      .optional();
  s.integer("flume.wave.seed", 1, "-", Range::closed(0, 9.0e15),
            "jonswap, bretschneider-mitsuyasu: seed of the random phases (the same seed, the same sea).");
  s.text("flume.wave.file", std::nullopt,
         "series: a text file of samples `t,eta` (s, m), one a line, equally spaced, '#' comments and one header "
         "line allowed (relative to the case file); it repeats after its length N dt. Its mean level is dropped.")
      .optional();
  s.option(
      "flume.wave.absorption", "broadband", {"broadband", "shallow-water", "none"},
      "Active absorption at a generating side or a piston: the surface in its first column against the target drives a "
      "velocity correction, so that reflected waves leave. broadband: a filter fitted over kh 0.5-2 (reflection "
      "<= 4.6 %); shallow-water: sqrt(g/h) (6.6 % at kh = 1); none.");
  s.real("flume.wave.source_x", std::nullopt, "m", Range::any(),
         "Make the wave with an internal source line at this x (CADMAS-SURF's way: the cells from the bed to the "
         "still level put in and take out twice the theory's flux) instead of a generating side; the left side is "
         "then a wall and a damping zone behind the source (x1 < x0) absorbs the wave running to it. Periodic "
         "theories only.")
      .optional();
  s.real("flume.wave.stroke", std::nullopt, "m", Range::positive(),
         "Piston: full excursion S of the paddle, X(t) = (S/2) sin(2 pi t / T); left out: the stroke that gives "
         "flume.wave.height far from the paddle by Biesel's linear transfer function.")
      .optional();

  s.table_array("flume.damping",
                "A damping zone: the velocity relaxes to rest at the rate S ((x - x0) / (x1 - x0))^2 between x0 and x1 "
                "(x1 < x0: a zone on the left, strongest at x1), so waves die out before the end wall instead of "
                "reflecting.");
  s.real("flume.damping[].x0", std::nullopt, "m", Range::any(),
         "Start of the zone (no damping there); or give `wavelengths` instead.")
      .optional();
  s.real("flume.damping[].wavelengths", std::nullopt, "-", Range::positive(),
         "The zone's length in wavelengths of [flume.wave]'s period (linear dispersion at the depth at x1), instead "
         "of x0: x0 = x1 - n L for a zone in the right half of the domain, x1 + n L in the left half.")
      .optional();
  s.real("flume.damping[].x1", std::nullopt, "m", Range::any(), "End of the zone (full damping).");
  s.real("flume.damping[].strength", 10.0, "1/s", Range::positive(),
         "S, the relaxation rate at x1; the step is limited to 1 / S.");

  s.section("flume.initial",
            "Water at rest below a level at t = 0; with an amplitude, the level is "
            "level + amplitude cos(2 pi (x - x_crest) / wavelength) (a standing wave released from rest).");
  s.real("flume.initial.level", std::nullopt, "m", Range::any(), "Still-water level (y of the surface).");
  s.real("flume.initial.amplitude", 0.0, "m", Range::any(), "Amplitude of a cosine initial surface.");
  s.real("flume.initial.wavelength", 1.0, "m", Range::positive(), "Wavelength of the cosine surface.");
  s.real("flume.initial.x_crest", 0.0, "m", Range::any(), "x of a crest of the cosine surface.");
  s.table_array("flume.initial_box", "A rectangle of water at rest at t = 0 (a dam-break column).");
  s.real("flume.initial_box[].x0", std::nullopt, "m", Range::any(), "Left side.");
  s.real("flume.initial_box[].x1", std::nullopt, "m", Range::any(), "Right side.");
  s.real("flume.initial_box[].y0", std::nullopt, "m", Range::any(), "Bottom.");
  s.real("flume.initial_box[].y1", std::nullopt, "m", Range::any(), "Top.");

  s.table("flume.bed", 2, "m", Range::any(),
          "Bed profile, rows [x, y] with x ascending; solid below it, cut into partial cells (volume and face "
          "fractions), so a slope is smooth, not a staircase. Left out: the bottom of the grid.")
      .optional();
  s.table_array("flume.obstacle", "A solid polygon (a structure) cut into partial cells. Obstacles must not overlap.");
  s.table("flume.obstacle[].polygon", 2, "m", Range::any(), "Vertices [x, y] of the polygon, in order.");

  s.table_array(
      "flume.porous",
      "A porous zone (a rubble mound, a filter layer): a polygon of stones cut into the cells' and faces' open "
      "fractions (open = clear + porosity x porous), with CADMAS-SURF's inertia and a Forchheimer resistance "
      "(README: porous zones). Zones must not overlap each other or a solid.");
  s.table("flume.porous[].polygon", 2, "m", Range::any(), "Vertices [x, y] of the zone's outline, in order.");
  s.real("flume.porous[].porosity", 0.44, "-", Range::open(0.0, 1.0),
         "Porosity n, the pore fraction of the zone's volume (the paper's mound: 0.44).");
  s.real("flume.porous[].diameter", 0.0153, "m", Range::positive(),
         "Representative stone diameter D50 of the resistance law (the paper's mound: 0.0153 m).");
  s.real("flume.porous[].inertia", 1.2, "-", Range::closed(0.0, 10.0),
         "C_M of the inertia lambda = n + (1 - n) C_M (CADMAS-SURF's form; the paper: 1.2). In the Darcy-velocity "
         "form it is gamma_p of the added mass C_m = gamma_p (1 - n) / n (0.34 in the porous dam-break studies).");
  s.option("flume.porous[].law", "van-gent", {"van-gent", "engelund"},
           "Forchheimer resistance -(1/rho) dp/dx = a U + b |U| U on the filter velocity U = n u: van-gent (1995) a = "
           "alpha (1-n)^2/n^3 nu/D^2, b = beta (1 + 7.5/KC) (1-n)/n^3 /D; engelund (1953) a = alpha (1-n)^3/n^2 "
           "nu/D^2, b = beta (1-n)/n^3 /D (REFERENCES: waves2Foam's manual).");
  s.real("flume.porous[].alpha", 500.0, "-", Range::non_negative(),
         "Linear coefficient alpha of the law. 500 with beta 2 (van-gent): the porous dam break of crushed rock "
         "(Jensen et al. 2014; porousInterIsoFoam's tutorial), and what the Lin (1998) dam break gives here (README).");
  s.real("flume.porous[].beta", 2.0, "-", Range::non_negative(), "Quadratic coefficient beta of the law.");
  s.real("flume.porous[].kc", 0.0, "-", Range::non_negative(),
         "van-gent: the Keulegan-Carpenter number of the oscillatory term (1 + 7.5/KC); 0: steady flow, factor 1.");

  s.section("flume.caisson",
            "The caisson: a named solid structure on cell faces whose wet faces are the coupling's panels (one per "
            "cell face); the flume writes their pressure and force to /interface (README: the caisson and its "
            "panels).");
  s.table("flume.caisson.polygon", 2, "m", Range::any(),
          "Vertices [x, y] of the caisson's outline, in order; every vertex on cell faces (the caisson keeps its "
          "cells: small displacements).");
  s.reals("flume.caisson.cog", std::nullopt, "m", Range::any(),
          "Centre of gravity [x, y], the point moments are taken about and the caisson turns about; default the "
          "outline's centroid.")
      .optional();
  s.option("flume.caisson.motion", "fixed", {"fixed", "sine", "series", "coupled"},
           "How the walls move: fixed; sine: u = u_max sin(2 pi t / period), v = v_max sin(2 pi t / period) (the "
           "paper's forced oscillation); series: the t,u,v,omega file; coupled: the DEM's caisson through the "
           "coupler. A moving wall puts its normal velocity into the fluid as a volume source (it radiates waves).");
  s.sine_motion("flume.caisson.");
  s.text("flume.caisson.file", std::nullopt,
         "series: a text file of rows `t,u,v,omega` (s, m/s, m/s, rad/s; omega about the centre of gravity), t "
         "ascending, '#' comments and one header line allowed (relative to the case file); linear in time, held "
         "beyond its ends.")
      .optional();
  s.real("flume.caisson.max_displacement", 0.5, "-", Range::positive(),
         "The small-displacement check: a warning (or a stop, with stop_on_displacement) when the caisson's "
         "displacement passes this fraction of the smallest cell beside it; with recut, the fraction of a cell by "
         "which the displacement may depart from where the caisson's cells are before it is re-cut.");
  s.boolean("flume.caisson.recut", false,
            "Follow a moving caisson through the grid: when its displacement departs from its cells by more than "
            "max_displacement of a cell, its cells are shifted by whole cells (the outline stays on the uniform "
            "cells; rotation stays in the small-displacement model). README: the caisson and its panels.");
  s.boolean("flume.caisson.stop_on_displacement", false,
            "Stop the run (exit 1, files flushed) instead of warning when the displacement passes max_displacement.");

  s.table_array("flume.probe",
                "A wave gauge: surface elevation eta(t) from the water in the columns either side of x, "
                "interpolated linearly between their centres.");
  s.real("flume.probe[].x", std::nullopt, "m", Range::any(),
         "Position of the gauge: in the domain, in open water at the still level (not in a structure or the bed).");
  s.real("flume.still_level", std::nullopt, "m", Range::any(),
         "Level the gauges measure eta from; default flume.initial.level when given, else 0.")
      .optional();

  s.section("flume.solver", "Pressure Poisson solve and VOF numerics.", false);
  s.option("flume.solver.poisson", "mg-cg", {"mg-cg", "mg-cg-double", "jacobi-cg", "eigen-ic-cg"},
           "mg-cg: CG (double) with a geometric multigrid V-cycle in single precision; mg-cg-double: the same "
           "V-cycle in double; jacobi-cg; eigen-ic-cg: Eigen's CG with incomplete Cholesky (a reference, slower).");
  s.real("flume.solver.tolerance", 1e-10, "-", Range::open(0.0, 1e-2),
         "Relative residual of the pressure solve; tight, or the water volume drifts.");
  s.integer("flume.solver.max_iterations", 500, "-", Range::closed(1, 100000), "Iterations before the run fails.");
  s.boolean("flume.solver.density_filter", false,
            "Density and viscosity from F smoothed over 3 x 3 cells (weights 1-2-1 per axis), as Gerris's filtered "
            "density, with velocity then transported by volume fluxes; a comparison: it adds about 1 % of wave height "
            "per 10 s to a standing wave. false: sharp, from F, momentum transported with the VOF mass fluxes.");
  s.integer("flume.solver.threads", 1, "-", Range::closed(0, 256),
            "OpenMP threads; 0: OMP_NUM_THREADS or all cores. 1 by default: in a coupled run the DEM has the other "
            "core, and threads that wait on a busy core cost more than they gain.");

  s.section("flume.output", "What the flume writes to flume.h5.", false);
  s.real("flume.output.fields_interval", 0.05, "s", Range::positive(),
         "Simulated time between snapshots of F, u, v, p in /fields (the steps land on them).");
  s.real("flume.output.probe_interval", 0.0, "s", Range::non_negative(),
         "Simulated time between rows of /probes; 0: every step.");
  s.real("flume.output.interface_interval", 0.0, "s", Range::non_negative(),
         "Simulated time between rows of /interface (panel pressure and force); 0: every step.");
}

}  // namespace cosim
