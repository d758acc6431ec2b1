// The command-line frame of every executable: subcommands, common options, exit codes, progress.
#include "cosim/cli.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "cosim/case.hpp"
#include "cosim/cpus.hpp"
#include "cosim/errors.hpp"

namespace cosim {

namespace {
std::string clock_text(double s) {
  if (!(s >= 0) || s > 1e7) return "--";
  auto total = static_cast<long>(s + 0.5);
  if (total < 60) return fmt::format("{}s", total);
  if (total < 3600) return fmt::format("{}m{:02}s", total / 60, total % 60);
  return fmt::format("{}h{:02}m", total / 3600, (total % 3600) / 60);
}
/// --out must name something the run can create: a file in a folder that exists or can be made
/// and is writable (a folder of files for the coupler). Checked before the run starts, so a bad
/// path is bad input (exit 2), not a run that fails at its first write.
void check_output(const std::string& out, bool folder, const std::string& default_out) {
  namespace fs = std::filesystem;
  if (out.empty()) throw InputError("--out: an empty path");
  auto fail = [&](const std::string& why) { throw InputError(fmt::format("--out {}: {}", out, why)); };
  std::error_code ec;
  const fs::path p(out);
  if (fs::exists(p, ec)) {
    if (folder && !fs::is_directory(p, ec)) fail("exists and is not a folder (the run writes a folder of files)");
    if (!folder && fs::is_directory(p, ec))
      fail(fmt::format("is a folder; give a file name, e.g. {}", (p / default_out).string()));
  }
  // The nearest existing folder on the way must be a folder we may create files in.
  fs::path dir = folder ? p : p.parent_path();
  while (!dir.empty() && !fs::exists(dir, ec)) dir = dir.parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec)) fail(fmt::format("{} is not a folder", dir.string()));
  const fs::path probe = dir / fmt::format(".cosim-write-test-{}", getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) fail(fmt::format("cannot create a file in {} ({})", dir.string(), std::strerror(errno)));
  ::close(fd);
  ::unlink(probe.c_str());
}
}  // namespace

int guarded_main(const char* program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return kExitBadInput;
  } catch (const RunError& e) {
    std::fprintf(stderr, "%s: run failed: %s\n", program, e.what());
    return kExitRunFailed;
  } catch (const Interrupted& i) {
    std::fprintf(stderr, "%s: stopped by signal %d; files are flushed\n", program, i.signal);
    return 128 + i.signal;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: run failed: %s\n", program, e.what());
    return kExitRunFailed;
  }
}

int cli_main(const std::string& program, const std::string& description, int argc, char** argv,
             const std::vector<Subcommand>& subcommands) {
  install_signal_handlers();
  // Started by the coupler with cores of its own (coupling.pin_cores): take them before any
  // thread starts, so OpenMP's threads inherit them.
  if (const char* pin = std::getenv("COSIM_PIN_CPUS"); pin && program != "coupler") pin_to(parse_cpu_list(pin));
  // Started by the coupler: stop (SIGTERM, so files flush) if the coupler dies, even by SIGKILL.
  const char* parent = std::getenv("COSIM_PARENT_PID");
  if (parent && program != "coupler") {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (std::to_string(getppid()) != parent) raise(SIGTERM);  // it died before the prctl
  }
  return guarded_main(program.c_str(), [&]() -> int {
    CLI::App app{description, program};
    app.require_subcommand(0, 1);
    bool help_keys = false;
    app.add_flag("--help-keys", help_keys, "Print every case key with type, default, unit and description");
    auto* schema = app.add_subcommand("schema", "Print every case key with type, default, unit and description");
    bool markdown = false;
    schema->add_flag("--markdown", markdown, "As a markdown table");

    std::vector<RunOptions> options(subcommands.size());
    std::vector<CLI::App*> commands;
    for (std::size_t i = 0; i < subcommands.size(); ++i) {
      const auto& s = subcommands[i];
      auto& o = options[i];
      auto* c = app.add_subcommand(s.name, s.help);
      c->add_option(s.positional, o.case_file, s.positional_help)->required();
      o.out = s.default_out;
      c->add_option("--out,-o", o.out, "Output file or folder")->capture_default_str();
      c->add_option("--set", o.overrides, s.set_help)->type_name("KEY=VALUE")->allow_extra_args(false);
      c->add_flag("--quiet,-q", o.quiet, "No progress line or log, errors only");
      if (s.attach) c->add_option("--attach", o.attach, "Shared-memory segment of a coupled run (set by coupler)");
      if (s.replay) c->add_option("--replay", o.replay, "Replay /interface pressures from a flume.h5 or run.h5");
      if (!s.restart_help.empty()) c->add_option("--restart", o.restart, s.restart_help);
      if (s.more_options) s.more_options(*c);
      commands.push_back(c);
    }
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      int rc = app.exit(e);
      return rc == 0 ? kExitOk : kExitBadInput;
    }
    if (help_keys || schema->parsed()) {
      std::cout << full_schema().describe(markdown);
      return kExitOk;
    }
    for (std::size_t i = 0; i < commands.size(); ++i)
      if (commands[i]->parsed()) {
        // An empty default: the subcommand chooses its output itself (coupler study: runs/studies/NAME).
        if (!(options[i].out.empty() && subcommands[i].default_out.empty()))
          check_output(options[i].out, subcommands[i].out_is_folder, subcommands[i].default_out);
        return subcommands[i].body(options[i]);
      }
    std::cerr << app.help();
    return kExitBadInput;
  });
}

void log_line(const std::string& program, bool quiet, const std::string& message) {
  if (quiet) return;
  std::fprintf(stderr, "[%s] %s\n", program.c_str(), message.c_str());
}

Progress::Progress(std::string label, double t_end, bool quiet, double log_every_s)
    : label_(std::move(label)),
      t_end_(t_end),
      quiet_(quiet),
      // Under the coupler two solvers share one terminal: it asks them for plain lines.
      tty_(isatty(STDERR_FILENO) != 0 &&
           std::string(std::getenv("COSIM_PROGRESS") ? std::getenv("COSIM_PROGRESS") : "") != "plain"),
      log_every_(log_every_s),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

double Progress::wall_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(double t, const std::string& extra) {
  if (quiet_) return;
  auto now = std::chrono::steady_clock::now();
  double since = std::chrono::duration<double>(now - last_).count();
  if (since < (tty_ ? 0.25 : log_every_)) return;
  last_ = now;
  double wall = wall_seconds();
  double eta = t > 0 ? wall * (t_end_ - t) / t : -1;
  std::string line = fmt::format("[{}] t = {:.4g} / {:.4g} s  wall {}  ETA {}{}{}", label_, t, t_end_, clock_text(wall),
                                 clock_text(eta), extra.empty() ? "" : "  ", extra);
  if (tty_)
    std::fprintf(stderr, "\r%s\033[K", line.c_str());
  else
    std::fprintf(stderr, "%s\n", line.c_str());
}

void Progress::finish(double t, const std::string& extra) {
  if (quiet_) return;
  std::string line = fmt::format("[{}] done: t = {:.4g} s in {} wall{}{}", label_, t, clock_text(wall_seconds()),
                                 extra.empty() ? "" : "  ", extra);
  if (tty_)
    std::fprintf(stderr, "\r%s\033[K\n", line.c_str());
  else
    std::fprintf(stderr, "%s\n", line.c_str());
}

}  // namespace cosim
