// flume: the 2-D numerical wave flume (Navier-Stokes + VOF), alone or as one side of a coupled run.
#include "cosim/cli.hpp"
#include "run.hpp"

int main(int argc, char** argv) {
  cosim::Subcommand run{"run",
                        "Run the flume part of a case (caisson fixed or moving as prescribed).",
                        [](const cosim::RunOptions& o) { return flume::run_case(o); },
                        true,
                        false,
                        "flume.h5"};
  run.restart_help = "Checkpoint file to continue a coupled run from, with --attach (set by coupler)";
  return cosim::cli_main("flume", "2-D numerical wave flume: Navier-Stokes with a VOF free surface.", argc, argv,
                         {run});
}
