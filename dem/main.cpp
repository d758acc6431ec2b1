// dem: the 2-D discrete-element model of the rubble mound and the caisson.
#include "cosim/cli.hpp"
#include "run.hpp"

int main(int argc, char** argv) {
  cosim::Subcommand run{"run",
                        "Run the DEM part of a case (settling, forcing, coupled, or --replay FILE.h5).",
                        [](const cosim::RunOptions& o) { return dem::run_case(o); },
                        true,
                        true,
                        "dem.h5"};
  run.restart_help = "Checkpoint file to continue a coupled run from, with --attach (set by coupler)";
  return cosim::cli_main("dem", "2-D discrete-element model of a rubble mound and a caisson.", argc, argv,
                         {run,
                          {"pack", "Build and settle the mound of a case; writes a dem.h5 to start runs from.",
                           [](const cosim::RunOptions& o) { return dem::pack_case(o); }, false, false, "pack.h5"}});
}
