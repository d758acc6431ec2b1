// The command-line contract shared by flume, dem and coupler (DESIGN.md section 1):
//   EXE run CASE [--out PATH] [--set KEY=VALUE]... [--quiet]     (plus per-executable options)
//   EXE schema [--markdown]        every case key with type, default, unit and doc
//   EXE --help                     the subcommands
// Exit 0 on success, 2 on bad input, 1 on a failed run.
#pragma once
#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace cosim {

struct RunOptions {
  std::string case_file;
  std::string out;                     // output file or folder
  std::vector<std::string> overrides;  // --set KEY=VALUE
  bool quiet = false;
  std::string attach;   // --attach SEGMENT (coupled run)
  std::string replay;   // --replay FILE.h5 (dem)
  std::string restart;  // --restart: a checkpoint file (flume, dem: set by coupler) or a RUN/ folder (coupler)
};

/// A subcommand of an executable. `run`-like subcommands take a CASE file and the common options.
struct Subcommand {
  std::string name;  // "run", "pack"
  std::string help;
  std::function<int(const RunOptions&)> body;
  bool attach = false;         // accepts --attach SEGMENT
  bool replay = false;         // accepts --replay FILE.h5
  std::string default_out;     // --out default, e.g. "flume.h5"
  bool out_is_folder = false;  // --out names a folder of files (coupler), not one file
  /// Options of this subcommand beyond the common ones (coupler study: --quick, --jobs).
  std::function<void(CLI::App&)> more_options{};
  std::string positional = "CASE", positional_help = "Case file (TOML)";
  std::string set_help = "Override a case key: --set flume.grid.refine=2 (repeatable)";
  std::string restart_help{};  // accepts --restart (described so) when not empty
};

/// Parse the command line and dispatch; adds `schema [--markdown]` and `--help-keys`. Returns the
/// exit code (bad arguments: 2). Exceptions from a body are mapped as guarded_main does.
int cli_main(const std::string& program, const std::string& description, int argc, char** argv,
             const std::vector<Subcommand>& subcommands);

/// Run `body` and turn exceptions into messages on stderr and exit codes:
/// InputError -> 2, RunError and anything else -> 1.
int guarded_main(const char* program, const std::function<int()>& body);

/// A progress line: on a terminal, one line rewritten in place (simulated time, wall time, ETA);
/// otherwise a plain log line every `log_every` wall seconds. Nothing with --quiet.
class Progress {
 public:
  Progress(std::string label, double t_end, bool quiet, double log_every_s = 10.0);
  void update(double t, const std::string& extra = "");
  void finish(double t, const std::string& extra = "");
  double wall_seconds() const;

 private:
  std::string label_;
  double t_end_;
  bool quiet_, tty_;
  double log_every_;
  std::chrono::steady_clock::time_point start_, last_;
};

/// Log a line on stderr unless quiet ("[flume] message").
void log_line(const std::string& program, bool quiet, const std::string& message);

}  // namespace cosim
