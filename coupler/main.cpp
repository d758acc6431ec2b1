// coupler: starts flume and dem as child processes and runs a case end to end; `coupler bench`
// times the window round trip between stand-in solvers (bench.hpp).
#include <string>

#include "bench.hpp"
#include "cosim/cli.hpp"
#include "run.hpp"

int main(int argc, char** argv) {
  if (argc > 1 && (std::string(argv[1]) == "bench" || std::string(argv[1]) == "stand-in"))
    return coupler::bench_main(argc, argv);
  return cosim::cli_main(
      "coupler",
      "Runs the flume and the DEM of a case as two coupled processes (coupler bench --help: the "
      "window round trip between stand-in solvers).",
      argc, argv,
      {{"run", "Run a case: starts flume and dem from the same bin/ folder; writes RUN/run.h5.",
        [](const cosim::RunOptions& o) { return coupler::run_case(o); }, false, false, "run", true}});
}
