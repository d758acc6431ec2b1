// Keys of the [coupling] section of a case file (DESIGN.md section 2).
#include "cosim/case.hpp"

namespace cosim {

void declare_coupling_keys(Schema& s) {
  s.section("coupling", "How the flume and the DEM exchange pressures and velocities.");
  s.option("coupling.mode", "two-way", {"two-way", "one-way"},
           "two-way: the caisson's wall velocity goes back into the flume; one-way: pressures to the DEM only.");
  s.option("coupling.scheme", "parallel", {"parallel", "serial", "implicit"},
           "parallel: both sides advance at once; serial: flume first; implicit: iterate each window.");
  s.real("coupling.max_window", 0.01, "s", Range::positive(), "Longest coupling window.");
  s.real("coupling.heartbeat_timeout", 30.0, "s", Range::closed(0.1, 3600.0),
         "A side whose solver loop has not beaten its heartbeat for this long is declared hung: the run stops.");
  s.reals("coupling.added_mass", std::vector<double>{0, 0, 0}, "kg, kg, kg m^2", Range::non_negative(),
          "Added-mass stabilisation of the explicit schemes: the DEM moves the caisson with this much extra inertia "
          "(x, y, rotation; per dem.thickness) and the matching force from the lagged acceleration. Stable when above "
          "(m_a,true - m) / 2 per direction; 0: none.");
  s.integer("coupling.max_panels", 4096, "-", Range::closed(1, 1 << 24),
            "Most panels the shared-memory segment holds (the flume's caisson panels must fit).");
}

}  // namespace cosim
