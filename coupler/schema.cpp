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
}

}  // namespace cosim
