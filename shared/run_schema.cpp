// Keys of the [run] and [output] sections, shared by every executable.
#include "cosim/case.hpp"

namespace cosim {

void declare_run_keys(Schema& s) {
  s.section("run", "What the run is and how long it lasts.", false);
  s.text("run.title", "", "A one-line title for plots and logs.");
  s.real("run.end_time", std::nullopt, "s", Range::positive(), "Simulated time at which the run stops.");

  s.section("output", "When and how results are written.", false);
  s.real("output.flush_interval", 5.0, "s", Range::positive(),
         "Wall-clock seconds between flushes of the HDF5 files: a killed run keeps what was flushed.");
}

}  // namespace cosim
