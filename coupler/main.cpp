// coupler: starts flume and dem as child processes and runs a case end to end; `coupler study`
// runs a sweep of a case (study.hpp); `coupler bench` times the window round trip between
// stand-in solvers (bench.hpp).
#include <CLI/CLI.hpp>
#include <string>

#include "bench.hpp"
#include "cosim/cli.hpp"
#include "run.hpp"
#include "study.hpp"

int main(int argc, char** argv) {
  if (argc > 1 && (std::string(argv[1]) == "bench" || std::string(argv[1]) == "stand-in"))
    return coupler::bench_main(argc, argv);
  bool quick = false;
  int jobs = 1;
  cosim::Subcommand study{
      "study",
      "Run a study file (cases/studies/): a sweep of runs, each one's error against its wall time; writes "
      "DIR/study.csv, study.md, study.png (DIR: --out, default runs/studies/NAME).",
      [&](const cosim::RunOptions& o) { return coupler::study::run_study(o, quick, jobs); },
      false,
      false,
      "",
      true};
  study.positional = "STUDY";
  study.positional_help = "Study file (TOML, cases/studies/)";
  study.set_help = "Override a key of the study file: --set 'study.sweep[0].values=[1, 2]' (repeatable)";
  study.more_options = [&](CLI::App& c) {
    c.add_flag("--quick", quick, "The quick variant: each sweep's quick values and study.quick_set");
    c.add_option("--jobs,-j", jobs, "Runs at a time")->check(CLI::Range(1, 64))->capture_default_str();
  };
  cosim::Subcommand run{"run",
                        "Run a case: starts flume and dem from the same bin/ folder; writes RUN/run.h5.",
                        [](const cosim::RunOptions& o) { return coupler::run_case(o); },
                        false,
                        false,
                        "run",
                        true};
  run.restart_help =
      "RUN/ folder of a coupled run that stopped: continue it from its last checkpoint (RUN/checkpoints/); with "
      "--out NEW/ a copy of RUN/ continues in NEW/ (a branch, e.g. with other coupling numerics)";
  return cosim::cli_main("coupler",
                         "Runs the flume and the DEM of a case as two coupled processes (coupler bench --help: the "
                         "window round trip between stand-in solvers).",
                         argc, argv, {run, study});
}
