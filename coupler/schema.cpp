// Keys of the [coupling] section of a case file (DESIGN.md section 2).
#include "cosim/case.hpp"

namespace cosim {

void declare_coupling_keys(Schema& s) {
  s.section("coupling", "How the flume and the DEM exchange pressures and velocities.");
  s.option("coupling.mode", "two-way", {"two-way", "one-way"},
           "two-way: the caisson's wall velocity goes back into the flume; one-way: pressures to the DEM only.");
  s.option("coupling.scheme", "parallel", {"parallel", "serial", "implicit"},
           "parallel: both sides advance at once; serial: flume first; implicit: repeat each window (flume, then "
           "DEM with its pressures) until the caisson's velocity converges, Aitken-relaxed.");
  s.real("coupling.max_window", 0.01, "s", Range::positive(), "Longest coupling window.");
  s.real("coupling.heartbeat_timeout", 30.0, "s", Range::closed(0.1, 3600.0),
         "A side whose solver loop has not beaten its heartbeat for this long is declared hung: the run stops.");
  s.reals("coupling.added_mass", std::vector<double>{0, 0, 0}, "kg, kg, kg m^2", Range::non_negative(),
          "Added-mass stabilisation of the explicit schemes: the DEM moves the caisson with this much extra inertia "
          "(x, y, rotation; per dem.thickness) and the matching force from the lagged acceleration. Stable when above "
          "(m_a,true - m) / 2 per direction; 0: none.");
  s.reals("coupling.one_way_added_mass", std::vector<double>{0, 0, 0}, "kg, kg, kg m^2", Range::non_negative(),
          "one-way: the water's added mass the DEM's caisson carries as inertia alone (x, y, rotation; per "
          "dem.thickness). The still flume's pressures hold no added mass and no radiation damping; with this the "
          "one-way caisson gets the first and not the second, which splits what two-way coupling changes. 0: none.");
  s.real("coupling.tolerance", 1e-3, "-", Range::open(0.0, 1.0),
         "implicit: a window is accepted when its residual, the DEM's caisson velocity at the window's end minus the "
         "pass's guess (|du, dv, L domega|, L the panels' half-diagonal; m/s), is below this fraction of |g| x the "
         "window (the velocity gravity gives in one window): the fluid force the two sides disagree on, as a fraction "
         "of the caisson's weight.");
  s.integer("coupling.max_iterations", 50, "-", Range::closed(1, 1000),
            "implicit: most passes over a window; a window that has not converged by then is accepted as it is, "
            "with a warning the first time and a count at the end.");
  s.real("coupling.relaxation", 0.5, "-", Range::open(0.0, 1.0),
         "implicit: the relaxation of the first update of the first window; Aitken's factor after that.");
  s.integer("coupling.growth_windows", 6, "-", Range::closed(0, 1000),
            "parallel, serial: stop the run when the change of the caisson's velocity between windows has grown "
            "geometrically (x1.3 or more a window) over this many windows in a row, or by x1.05 or more a window "
            "over four times as many once it exceeds 0.1 g dt: the added-mass instability of the explicit exchange; "
            "0: no check.");
  s.integer("coupling.checkpoint_interval", 1000, "-", Range::closed(0, 1000000000),
            "Windows between checkpoints (RUN/checkpoints/: flume, dem and coupler state at the end of every this "
            "many-th window; `coupler run CASE --restart RUN/` continues from the last); 0: none. 1000 windows: a "
            "simulated second at the 1 ms windows of the explicit schemes, under 1 % of the run's time to write.");
  s.boolean("coupling.pin_cores", true,
            "Give the flume and the DEM cores of their own (CPU affinity: the flume the first flume.solver.threads "
            "of the coupler's allowed CPUs, the DEM the next dem.threads, the coupler beside the DEM), so that a side "
            "woken for its window finds its core idle instead of waiting for a busy core's scheduler tick; only "
            "when the allowed CPUs are enough and flume.solver.threads is not 0 (and not inside a study running "
            "jobs side by side). false: the scheduler places them.");
  s.integer("coupling.max_panels", 4096, "-", Range::closed(1, 1 << 24),
            "Most panels the shared-memory segment holds (the flume's caisson panels must fit).");
}

}  // namespace cosim
