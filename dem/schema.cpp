// Keys of the [dem] section of a case file. run.cpp maps them onto the solver's plain structs.
#include "cosim/case.hpp"

namespace cosim {

namespace {

void declare_pair_keys(Schema& s) {
  s.table_array("dem.pair",
                "Contact law of a pair of materials, composed of sub-models. A key left out takes Table 1 of "
                "Amamori et al.: rubble-rubble for two rubble materials, rubble-caisson for any other pair "
                "(rubble-wall, the seabed, and caisson-wall included). Pairs not listed take those values whole.");
  s.text("dem.pair[].a", std::nullopt, "First material of the pair (a dem.material name).");
  s.text("dem.pair[].b", std::nullopt, "Second material of the pair.");
  s.real("dem.pair[].k_n", std::nullopt, "N/m", Range::positive(),
         "Normal spring, per contact (eq. 13). Left out: Table 1, 6.2e3 rubble-rubble, 6.2e4 otherwise.")
      .optional();
  s.real("dem.pair[].k_s", std::nullopt, "N/m", Range::non_negative(),
         "Tangential spring, per contact (eq. 15). Left out: Table 1, 2.4e3 rubble-rubble, 2.4e4 otherwise.")
      .optional();
  s.real("dem.pair[].c_n", std::nullopt, "N s/m", Range::non_negative(),
         "Normal dashpot, per contact (eq. 14). Left out: Table 1, 89 rubble-rubble, 281 otherwise.")
      .optional();
  s.real("dem.pair[].c_s", std::nullopt, "N s/m", Range::non_negative(),
         "Tangential dashpot, per contact (eq. 16). Left out: Table 1, 55 rubble-rubble, 174 otherwise.")
      .optional();
  s.real("dem.pair[].friction", std::nullopt, "-", Range::non_negative(),
         "Coulomb coefficient mu of the slider (eq. 20). Left out: Table 1, 0.5.")
      .optional();
  s.real("dem.pair[].stiffen", 1.0, "-", Range::positive(),
         "Multiply both springs by this and both dashpots by its square root (damping ratio kept): 100 is the "
         "stiff variant of Table 1.");
  s.option("dem.pair[].normal", "linear", {"linear", "hertz"},
           "Normal spring: linear (eq. 13); hertz is a slot for a non-linear law, not built yet.");
  s.option("dem.pair[].damping", "dashpot", {"dashpot"},
           "Normal and tangential damping: linear dashpots (eqs. 14, 16).");
  s.option("dem.pair[].tangential", "spring_slider", {"spring_slider", "none"},
           "Tangential: incremental spring with the Coulomb slider (eqs. 12, 15-18, 20), or none (frictionless).");
  s.option("dem.pair[].rolling", "none", {"none"}, "Rolling resistance: a slot (the paper has none).");
  s.option("dem.pair[].divider", "paper", {"paper", "clamp"},
           "paper: eq. (19), the contact opens when the normal spring force would be tensile (the dashpot may "
           "pull just before); clamp: also clamp the total normal force at zero (LAMMPS limit_damping).");
}

void declare_body_keys(Schema& s) {
  s.table_array("dem.body",
                "A rigid body made of member discs (the caisson, a clump), with the real body's mass, centre of "
                "gravity and moment of inertia; integrated as one body (equivalent to eqs. 33-38).");
  s.text("dem.body[].name", "body", "Name in logs.");
  s.option("dem.body[].role", "clump", {"caisson", "clump"},
           "caisson: its motion and external force are written to /caisson in dem.h5 (at most one).");
  s.text("dem.body[].material", "caisson", "Material of the member discs.");
  s.option("dem.body[].shape", "rectangle", {"rectangle", "discs"},
           "rectangle: members along the outline of x0, y0, width, height (bottom row overlapped so the base is "
           "smooth); discs: the members listed in `members`.");
  s.real("dem.body[].x0", 0.0, "m", Range::any(), "Rectangle: x of the lower-left corner.");
  s.real("dem.body[].y0", 0.0, "m", Range::any(), "Rectangle: y of the lower-left corner.");
  s.real("dem.body[].width", 0.4, "m", Range::positive(), "Rectangle: width B.");
  s.real("dem.body[].height", 0.4, "m", Range::positive(), "Rectangle: height H.");
  s.real("dem.body[].diameter", 0.02, "m", Range::positive(), "Rectangle: diameter of the member discs.");
  s.table("dem.body[].members", 3, "m", Range::any(), "discs: member discs [x, y, diameter] in world coordinates.")
      .optional();
  s.real("dem.body[].mass", std::nullopt, "kg", Range::positive(), "Mass of the real body, per dem.thickness.");
  s.reals("dem.body[].cog", std::nullopt, "m", Range::any(),
          "Centre of gravity [x, y]; default the rectangle's centre (or the members' centroid). The experiment's "
          "ballast lowered it.")
      .optional();
  s.real("dem.body[].inertia", std::nullopt, "kg m^2", Range::positive(),
         "Moment of inertia about the centre of gravity, per thickness; default m (B^2 + H^2)/12 for a rectangle, "
         "the members' sum (discs of the material's density) for discs.")
      .optional();
  s.reals("dem.body[].velocity", std::vector<double>{0, 0, 0}, "m/s, rad/s", Range::any(),
          "Initial velocity [vx, vy, omega].");
  s.boolean("dem.body[].lock_rotation", false, "Keep the body from turning.");
  s.option("dem.body[].motion", "free", {"free", "sine"},
           "free: moved by its forces; sine: a prescribed velocity (u_max, v_max) sin(2 pi t / period) from its "
           "initial pose, no rotation (forces computed and recorded, moving nothing: a wave paddle, a forced "
           "caisson).");
  s.sine_motion("dem.body[].");
  s.reals("dem.body[].force", std::vector<double>{0, 0, 0}, "N, N, N m", Range::any(),
          "Constant external force [Fx, Fy, M] per thickness, M about the centre of gravity, counter-clockwise +.");
  s.table("dem.body[].force_history", 4, "s, N, N, N m", Range::any(),
          "External force history [[t, Fx, Fy, M], ...], linear in between, zero outside; added to `force`.")
      .optional();
  s.text("dem.body[].force_file", "",
         "CSV with the header t,Fx,Fy,M (s, N, N, N m; '#' comments): a force history like force_history.");
}

}  // namespace

void declare_dem_keys(Schema& s) {
  s.section("dem",
            "The discrete-element model: discs, superquadrics, walls and rigid bodies (Amamori et al., eqs. 1-38).");
  s.real("dem.dt", 2e-5, "s", Range::positive(), "Time step of the central differences (eqs. 3-8).");
  s.real("dem.thickness", 1.0, "m", Range::positive(),
         "Out-of-plane thickness: masses, weights and fluid forces are per this; k and c are per contact. 1 m is "
         "the value Table 1's dashpots were made for.");
  s.reals("dem.gravity", std::vector<double>{0.0, -9.81}, "m/s^2", Range::any(), "Gravity [gx, gy].");
  s.option("dem.dt_policy", "refuse", {"refuse", "limit"},
           "When dem.dt exceeds dem.dt_safety x the critical step: refuse the case, or limit dt to that value.");
  s.real("dem.dt_safety", 0.2, "-", Range{0.0, 1.0, true, false},
         "Fraction of the single-contact critical step (REFERENCES 6.3) that dem.dt may reach; below 1 because "
         "an assembly's highest frequency exceeds one contact's (O'Sullivan & Bray 2004).");
  s.real("dem.overlap_warning", 0.05, "-", Range::positive(),
         "Warn when the largest overlap exceeds this fraction of the smaller diameter of a pair.");
  s.real("dem.initial_overlap_limit", 0.05, "-", Range::closed(0.0, 1.0),
         "Largest overlap at the start, as a fraction of the smaller diameter of a pair (a disc's own on a wall), "
         "for discs from the case, a CSV file and body members; above it the case is refused naming both "
         "particles (default: dem.overlap_warning's 5 %; a case placed at its static overlap raises it). Pairs of two "
         "discs restarted from a dem.h5 (with their springs) are not checked.");
  s.real("dem.skin", 0.0, "m", Range::non_negative(),
         "Neighbour-list skin; 0: a tenth of the largest diameter. The list is rebuilt when a disc has moved "
         "more than half of it.");
  s.integer("dem.threads", 1, "-", Range{1, 256, false, false},
            "OpenMP threads over the disc-disc contacts (1: serial). On 2 shared cores it did not pay (README).");
  s.real("dem.search_tolerance", 1e-4, "rad", Range::closed(1e-9, 0.1),
         "Superquadric contact search: the Newton step on the surface's polar angle below which the search for "
         "the point deepest in the other stone ends (the error after it is of order its square). The study "
         "cases/studies/sq_search_tolerance.toml supports the default (README, Studies). Above 1e-3 pairs found "
         "open get no gap (they are searched every step).");

  s.section("dem.mound", "How the rubble mound is modelled.", false);
  s.option("dem.mound.model", "particles", {"particles", "rigid"},
           "particles: stones, discs or superquadrics (dem.particles.file); rigid: a rigid frictional foundation, "
           "fixed walls along the "
           "profile below, contact law of the pair (caisson material, dem.mound.material).");
  s.real("dem.mound.base_level", 0.3, "m", Range::any(), "y of the seabed under the mound (the paper: 0.3).");
  s.real("dem.mound.crest_level", 0.4, "m", Range::any(),
         "y of the crest; above base_level (the paper: 0.4, a mound 0.1 m high).");
  s.real("dem.mound.crest_x0", 34.4, "m", Range::any(), "x of the crest's seaward edge (the paper: 34.4).");
  s.real("dem.mound.crest_width", 1.2, "m", Range::positive(), "Width of the crest (the paper: 1.2).");
  s.real("dem.mound.front_slope", 3.0, "-", Range::non_negative(),
         "Seaward slope, horizontal per vertical (3 = 1:3, the paper's; 0: a vertical face). The seaward toe is "
         "at crest_x0 - front_slope (crest_level - base_level).");
  s.real("dem.mound.back_slope", 3.0, "-", Range::non_negative(),
         "Shoreward slope, horizontal per vertical; the shoreward toe is at crest_x0 + crest_width + back_slope "
         "(crest_level - base_level).");
  s.real("dem.mound.apron", 1.0, "m", Range::non_negative(), "rigid: flat seabed of the foundation beyond each toe.");
  s.text("dem.mound.material", "wall", "rigid: material of the foundation's walls (a dem.material name).");

  s.section("dem.pack",
            "dem pack CASE: the mound of [dem.mound] as a settled packing of stones (README, DEM section). Stones "
            "are drawn with an area-equivalent diameter d, aspect b/a and exponent n, deposited under gravity between "
            "side walls at the toes, fixed in the bottom layer, trimmed to the profile and settled.",
            false);
  s.real("dem.pack.d50", 0.0153, "m", Range::positive(),
         "Median of the grading (area-equivalent diameter; the paper's representative 0.0153 m).");
  s.real("dem.pack.d_min", 0.0115, "m", Range::positive(), "Smallest stone diameter (default D50 - 25 %).");
  s.real("dem.pack.d_max", 0.0191, "m", Range::positive(), "Largest stone diameter (default D50 + 25 %).");
  s.option("dem.pack.grading", "uniform", {"uniform", "lognormal"},
           "uniform: d uniform in [d_min, d_max]; lognormal: ln d normal about ln d50 with dem.pack.sigma, cut to "
           "[d_min, d_max].");
  s.real("dem.pack.sigma", 0.15, "-", Range::positive(), "lognormal: standard deviation of ln d.");
  s.real("dem.pack.aspect_min", 0.6, "-", Range{0.1, 1.0, false, false}, "Smallest aspect ratio b/a (b <= a).");
  s.real("dem.pack.aspect_max", 1.0, "-", Range{0.1, 1.0, false, false},
         "Largest aspect ratio b/a; aspect 1 with n = 2 makes discs (the quick variant).");
  s.real("dem.pack.n_min", 4.0, "-", Range::closed(2.0, 20.0),
         "Smallest exponent n (4 and 2 take the fast integer path).");
  s.real("dem.pack.n_max", 4.0, "-", Range::closed(2.0, 20.0), "Largest exponent n (n uniform in [n_min, n_max]).");
  s.integer("dem.pack.seed", 1, "-", Range{0, 1e18, false, false}, "Seed of the random stones (same seed: same pack).");
  s.real("dem.pack.fixed_layer", 0.7, "-", Range::non_negative(),
         "Stones whose centre lies below base_level + this x d50 after the deposit are fixed (a rough base).");
  s.real("dem.pack.rest_energy", 1e-5, "-", Range::positive(),
         "At rest when the kinetic energy per free stone is below this x m50 g d50 (m50 the mass of a d50 stone).");
  s.real("dem.pack.max_time", 2.0, "s", Range::positive(),
         "Simulated time each stage (deposit, settling) may take before it stops, at rest or not.");
  s.real("dem.pack.damping", 20.0, "1/s", Range::non_negative(),
         "Viscous damping -beta m v of the stones and the caisson in the last settling (it leaves the equilibrium as "
         "it is: the caisson's rocking on the rolling stones is a slow mode the contacts damp little); then 0.1 s "
         "without it, at whose end the pack must still be at rest. 0: none.");
  s.real("dem.pack.caisson_rest_speed", 1e-4, "m/s", Range::positive(),
         "With a caisson: the pack is at rest when, besides the stones' energy, no point of the caisson moved faster "
         "than this over the last 0.05 s.");
  s.real("dem.pack.fill", 1.15, "-", Range::closed(0.5, 3.0),
         "Stones generated over those that fill the toe-to-toe box to the crest at porosity 0.2.");
  s.text("dem.pack.material", "rubble", "Material of the stones.");
  s.text("dem.pack.wall_material", "wall", "Material of the bed and the side walls of the deposit.");

  s.section("dem.panels",
            "The caisson's wet surface cut into panels (DESIGN.md section 2), as the flume cuts it: one per cell "
            "face. A replay's file must hold these panels (count, order, lengths; positions within a cell).",
            false);
  s.table("dem.panels.outline", 2, "m", Range::any(),
          "The caisson's outline [[x, y], ...], counter-clockwise, in its place at the start; left out: the caisson "
          "rectangle from its top-left corner, so edges 0, 1, 2, 3 are front (seaward), bottom, back, top.")
      .optional();
  s.reals("dem.panels.edges", std::vector<double>{0, 1, 2, 3}, "-", Range::non_negative(),
          "The wet edges in panel order (edge k from vertex k to k + 1), each cut along its direction; default the "
          "rectangle's front, bottom, back and top (the flume cuts a panel on every face beside water or air).");
  s.real("dem.panels.dx", 0.02, "m", Range::positive(),
         "Flume cell width along the caisson: an edge more horizontal than vertical is cut into round(length / dx) "
         "equal panels (the paper's grid: 0.02).");
  s.real("dem.panels.dy", 0.02, "m", Range::positive(),
         "Flume cell height along the caisson: the other edges are cut into round(length / dy) panels.");

  s.boolean("dem.panels.still_water", false,
            "dem run without --replay or --attach: the caisson's panels carry the still-water pressure of [dem.water], "
            "p = rho_w g (level - y) at each panel where the run starts (as dem pack settles the caisson).");

  s.section("dem.replay", "dem run --replay FILE.h5: recorded panel pressures.", false);
  s.option("dem.replay.outside", "refuse", {"refuse", "hold"},
           "When the run reaches beyond the record's times: refuse the case, or hold the first / last pressures.");

  s.section("dem.model_wave",
            "Synthetic model-wave forcing of the caisson (Takayama et al. 2004 shape): per wave a Goda push with a "
            "triangular impulse, then a Sainflou-trough pull, Goda's uplift and the buoyancy; needs [dem.water] and a "
            "rectangle caisson, the mound from [dem.mound]. Waves come from -x.");
  s.real("dem.model_wave.height", std::nullopt, "m", Range::positive(), "Design wave height H_D (Goda: H_max).");
  s.real("dem.model_wave.period", std::nullopt, "s", Range::positive(), "Wave period T.");
  s.real("dem.model_wave.start", 0.0, "s", Range::non_negative(), "Time at which the first push begins.");
  s.integer("dem.model_wave.waves", 0, "-", Range::non_negative(), "Number of waves (0: until run.end_time).");
  s.real("dem.model_wave.impulse_duration", 0.05, "-", Range::closed(0.0, 0.5),
         "Duration of the triangular impulse as a fraction of T. Our choice (REFERENCES.md 5: the published "
         "constants are not at hand), of the order of a few per cent of T.");
  s.real("dem.model_wave.impulse_ratio", 1.0, "-", Range::non_negative(),
         "Peak of the impulse over the push's sine peak P (Goda). Our choice, as impulse_duration; 0: no impulse.");
  s.option("dem.model_wave.pressure", "goda", {"goda", "takahashi"},
           "p1 with Goda's alpha2, or with max(alpha2, alphaI) (Takahashi et al. 1994's impulsive coefficient).");
  s.real("dem.model_wave.angle", 0.0, "rad", Range::closed(0.0, 1.5707963267948966),
         "Wave angle beta from the wall's normal.");
  s.real("dem.model_wave.breaker_depth", 0.0, "m", Range::non_negative(),
         "Goda's h_b, the depth 5 H_1/3 seaward of the wall; 0: the depth at the mound's toe.");

  s.section("dem.water", "Still water: stones below it get their submerged weight. Leave out for none.");
  s.real("dem.water.level", std::nullopt, "m", Range::any(),
         "Still-water level y; a free disc whose centre is below it gets the buoyancy rho_w g V.");
  s.real("dem.water.density", 1000.0, "kg/m^3", Range::positive(), "Water density rho_w.");

  s.section("dem.output", "What dem.h5 holds and how often.", false);
  s.real("dem.output.series_interval", 1e-3, "s", Range::non_negative(),
         "Interval of /caisson and /diagnostics rows (0: every step).");
  s.real("dem.output.snapshot_interval", 0.05, "s", Range::non_negative(),
         "Interval of /particles snapshots (0: every step).");

  s.table_array("dem.material", "Materials. Without any, the materials rubble, caisson and wall are defined.");
  s.text("dem.material[].name", std::nullopt, "Name used by discs, bodies, walls and pairs.");
  s.option("dem.material[].kind", "rubble", {"rubble", "caisson", "wall"},
           "Which Table 1 column a pair with this material defaults to.");
  s.real("dem.material[].density", 2650.0, "kg/m^3", Range::positive(), "Density of its discs.");

  declare_pair_keys(s);

  s.section("dem.particles", "Particles from a file.");
  s.text("dem.particles.file", std::nullopt,
         "CSV with the header id,x,y,d (discs, m) or id,x,y,theta,a,b,n (superquadrics: m, m, rad, m, m, -; 2 <= "
         "n <= 20, aspect at most 10) ('#' comments), or a dem.h5 (its last /particles snapshot, free and fixed "
         "discs and superquadrics (/particles/shape a, b, n) with their materials and, from /restart, velocities, "
         "flags and tangential springs), relative to the case file.");
  s.text("dem.particles.material", "rubble", "Material of the particles of a CSV file.");

  s.table_array("dem.disc", "A single disc.");
  s.real("dem.disc[].x", std::nullopt, "m", Range::any(), "Centre x.");
  s.real("dem.disc[].y", std::nullopt, "m", Range::any(), "Centre y.");
  s.real("dem.disc[].diameter", std::nullopt, "m", Range::positive(), "Diameter.");
  s.text("dem.disc[].material", "rubble", "Material.");
  s.reals("dem.disc[].velocity", std::vector<double>{0, 0, 0}, "m/s, rad/s", Range::any(),
          "Initial velocity [vx, vy, omega].");
  s.boolean("dem.disc[].fixed", false, "A fixed ground element: never moves.");
  s.boolean("dem.disc[].lock_rotation", false, "Translates only.");

  s.table_array("dem.superquadric",
                "A single superquadric stone (|x|/a)^n + (|y|/b)^n = 1 in its frame (eqs. 21-32); mass and moment "
                "of inertia from its exact area and polar moment.");
  s.real("dem.superquadric[].x", std::nullopt, "m", Range::any(), "Centre x.");
  s.real("dem.superquadric[].y", std::nullopt, "m", Range::any(), "Centre y.");
  s.real("dem.superquadric[].theta", 0.0, "rad", Range::any(), "Angle of its x axis, counter-clockwise.");
  s.real("dem.superquadric[].a", std::nullopt, "m", Range::positive(),
         "Half-axis along its x axis (max(a, b) / min(a, b) at most 10).");
  s.real("dem.superquadric[].b", std::nullopt, "m", Range::positive(), "Half-axis along its y axis.");
  s.real("dem.superquadric[].n", 4.0, "-", Range::closed(2.0, 20.0),
         "Exponent: 2 an ellipse, larger towards a rectangle; 2 and 4 take a fast path in integer powers.");
  s.text("dem.superquadric[].material", "rubble", "Material.");
  s.reals("dem.superquadric[].velocity", std::vector<double>{0, 0, 0}, "m/s, rad/s", Range::any(),
          "Initial velocity [vx, vy, omega].");
  s.boolean("dem.superquadric[].fixed", false, "A fixed ground element: never moves.");
  s.boolean("dem.superquadric[].lock_rotation", false, "Translates only.");

  s.table_array("dem.wall", "A fixed wall: a polyline of segments (the seabed, tank walls, a slope).");
  s.reals("dem.wall[].points", std::nullopt, "m", Range::any(), "Vertices [x0, y0, x1, y1, ...], at least two.");
  s.text("dem.wall[].material", "wall", "Material.");

  declare_body_keys(s);
}

}  // namespace cosim
