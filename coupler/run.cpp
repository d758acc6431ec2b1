// `coupler run CASE --out RUN/`: one coupled run (DESIGN.md sections 1, 2 and 4).
//
// The coupler creates the run's shared-memory segment, writes the [coupling] settings into its
// header, starts `flume run --attach` and `dem run --attach` from its own bin/ folder and drives
// the windows (Coordinator, scheme.hpp) until run.end_time: each window's size, sub-steps and the
// seconds each side spent in it go to RUN/coupling.h5 (/windows). When a side reports an error,
// dies or stops beating its heartbeat, the other is stopped (it flushes its file and exits), the
// segment is removed and the coupler exits 1 naming the side. RUN/run.h5 links the three files.
#include "run.hpp"

#include <fmt/format.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>

#include "added_mass.hpp"
#include "case_settings.hpp"
#include "cosim/case.hpp"
#include "cosim/checkpoint.hpp"
#include "cosim/cli.hpp"
#include "cosim/cpus.hpp"
#include "cosim/errors.hpp"
#include "cosim/h5.hpp"
#include "scheme.hpp"
#include "segment.hpp"
#include "supervisor.hpp"

namespace coupler {

namespace {

/// How long the solvers may take to build their models before the first window (s).
constexpr double kStartupSeconds = 600.0;

/// RUN/coupling.h5: /windows, one row per window (DESIGN.md section 4).
class WindowLog {
 public:
  /// `keep`: a restart's rows to keep (nullptr: a new file).
  WindowLog(const std::string& path, const cosim::Case& c, const cosim::h5::File::Rows* keep)
      : file_(path, c.text_after_overrides(), c.real("output.flush_interval"), keep) {
    using cosim::h5::ColumnType;
    rows_ = &file_.series("/windows", {{"dt", {}, ColumnType::Real, "s"},
                                       {"substeps", {}, ColumnType::Int, ""},
                                       {"iterations", {}, ColumnType::Int, ""},
                                       {"residual", {}, ColumnType::Real, "m/s"},  // implicit; 0 else
                                       {"flume_seconds", {}, ColumnType::Real, "s"},
                                       {"dem_seconds", {}, ColumnType::Real, "s"},
                                       {"exchange_seconds", {}, ColumnType::Real, "s"},
                                       {"flume_power", {}, ColumnType::Real, "W/m"},
                                       {"dem_power", {}, ColumnType::Real, "W/m"}});
  }
  void add(const WindowReport& r) {
    const double row[9] = {r.dt,          double(r.substeps), double(r.iterations), r.residual, r.flume_seconds,
                           r.dem_seconds, r.exchange_seconds, r.flume_power,        r.dem_power};
    auto col = [&](int k) { return std::span<const double>(row + k, 1); };
    rows_->append(r.t_end, {col(0), col(1), col(2), col(3), col(4), col(5), col(6), col(7), col(8)});
    file_.maybe_flush();
    ++windows, flume_s += r.flume_seconds, dem_s += r.dem_seconds, exchange_s += r.exchange_seconds;
  }
  void summary(const std::string& name, double v) {
    file_.ensure_group("/windows");
    file_.attribute("/windows", name, v);
  }
  void flush() { file_.flush(); }
  /// A checkpoint: the rows (flushed first, so the file holds them) and the sums.
  void checkpoint(cosim::Archive& a) {
    a.output(file_);
    a.io("log/windows", windows), a.io("log/flume_seconds", flume_s), a.io("log/dem_seconds", dem_s);
    a.io("log/exchange_seconds", exchange_s);
  }
  long windows = 0;
  double flume_s = 0, dem_s = 0, exchange_s = 0;

 private:
  cosim::h5::File file_;
  cosim::h5::Series* rows_ = nullptr;
};

/// RUN/run.h5: links to the files of the run that exist (DESIGN.md section 4).
void write_run_links(const std::filesystem::path& run_dir, const cosim::Case& c) {
  std::vector<std::pair<std::string, std::pair<std::string, std::string>>> links;
  auto link_if = [&](const std::string& file, const std::string& name, const std::string& object) {
    try {
      if (std::filesystem::exists(run_dir / file) && cosim::h5::exists((run_dir / file).string(), object))
        links.push_back({name, {file, object}});
    } catch (const std::exception&) {
      // A side killed while creating its file leaves nothing to link; the run's error says why.
    }
  };
  link_if("flume.h5", "flume", "/");
  link_if("dem.h5", "dem", "/");
  link_if("coupling.h5", "coupling", "/");
  link_if("flume.h5", "interface", "/interface");
  link_if("dem.h5", "caisson", "/caisson");
  link_if("coupling.h5", "windows", "/windows");
  cosim::h5::write_links((run_dir / "run.h5").string(), c.text_after_overrides(), links);
}

/// A case without the two sides or without a caisson has nothing to exchange: the sides it has
/// run side by side, supervised, uncoupled.
int run_side_by_side(const cosim::Case& c, const cosim::RunOptions& o) {
  const std::filesystem::path run_dir = o.out;
  std::filesystem::create_directories(run_dir);
  {
    std::ofstream keep(run_dir / "case.toml");
    keep << c.text_after_overrides();
  }
  const bool has_flume = c.has("flume"), has_dem = c.has("dem");
  if (!has_flume && !has_dem) c.fail("run", "the case has neither a [flume] nor a [dem] section: nothing to run");
  if (has_flume && has_dem)
    cosim::log_line("coupler", o.quiet,
                    "no [flume.caisson]: nothing to exchange; running the flume and the DEM side by side, uncoupled");

  remove_stale_segments();  // left in /dev/shm by runs that were killed outright
  const std::string bin = own_bin_dir();
  setenv("COSIM_PROGRESS", "plain", 1);  // two solvers, one terminal: plain log lines from each
  auto args_for = [&](const std::string& out) {
    std::vector<std::string> a{"run", o.case_file, "--out", out};
    for (const auto& s : o.overrides) a.insert(a.end(), {"--set", s});
    if (o.quiet) a.push_back("--quiet");
    return a;
  };
  std::vector<Child> children;
  if (has_flume) children.push_back(spawn("flume", bin + "/flume", args_for((run_dir / "flume.h5").string())));
  if (has_dem) children.push_back(spawn("dem", bin + "/dem", args_for((run_dir / "dem.h5").string())));
  int failed = supervise(children);

  write_run_links(run_dir, c);

  if (int sig = cosim::interrupt_signal()) throw cosim::Interrupted{sig};
  if (failed >= 0 && WIFEXITED(children[static_cast<std::size_t>(failed)].status) &&
      WEXITSTATUS(children[static_cast<std::size_t>(failed)].status) == cosim::kExitBadInput)
    throw cosim::InputError(fmt::format("{} refused the case (see its message above); the other side was stopped",
                                        children[static_cast<std::size_t>(failed)].name));
  if (failed >= 0)
    throw cosim::RunError(fmt::format("{} failed ({}); the other side was stopped; files in {} keep what was written",
                                      children[static_cast<std::size_t>(failed)].name,
                                      describe_status(children[static_cast<std::size_t>(failed)].status),
                                      run_dir.string()));
  cosim::log_line("coupler", o.quiet, fmt::format("done: {}", (run_dir / "run.h5").string()));
  return cosim::kExitOk;
}

/// The checkpoint a restart continues from: the newest window that the coupler, the flume and the
/// DEM all have in RUN/checkpoints/ (each side keeps its last two, and the coupler writes its own
/// only once both sides have written theirs).
struct Restart {
  std::uint64_t window = 0;
  double t = 0;
  std::string flume, dem, coupler;  // the three files
};

/// The keys a restart may change: the run's end and the numerics of the coupling and of the
/// solvers, not the scene. Changed, the continued run no longer repeats an uninterrupted one.
constexpr const char* kRestartMayChange[] = {"run.end_time",
                                             "coupling.scheme",
                                             "coupling.max_window",
                                             "coupling.tolerance",
                                             "coupling.max_iterations",
                                             "coupling.relaxation",
                                             "coupling.added_mass",
                                             "coupling.growth_windows",
                                             "coupling.checkpoint_interval",
                                             "coupling.heartbeat_timeout",
                                             "coupling.pin_cores",
                                             "flume.solver.poisson",
                                             "flume.solver.tolerance",
                                             "flume.solver.threads",
                                             "flume.time.cfl",
                                             "flume.time.cfl_air",
                                             "flume.time.dt_max",
                                             "dem.threads"};

Restart find_restart(const cosim::Case& c, const std::filesystem::path& run_dir) {
  const std::string folder = (run_dir / "checkpoints").string();
  const auto mine = cosim::checkpoint_windows(folder, "coupler");
  const auto flume = cosim::checkpoint_windows(folder, "flume"), dem = cosim::checkpoint_windows(folder, "dem");
  auto has = [](const std::vector<std::uint64_t>& v, std::uint64_t w) {
    return std::binary_search(v.begin(), v.end(), w);
  };
  for (auto it = mine.rbegin(); it != mine.rend(); ++it) {
    if (!has(flume, *it) || !has(dem, *it)) continue;
    Restart r{*it, 0, cosim::checkpoint_path(folder, "flume", *it), cosim::checkpoint_path(folder, "dem", *it),
              cosim::checkpoint_path(folder, "coupler", *it)};
    // every file opens and is of this window (a corrupt one is named before anything starts)
    for (const std::string& f : {r.flume, r.dem, r.coupler}) {
      cosim::Archive a(f, cosim::Archive::Mode::Read);
      long w = -1;
      a.io(f == r.coupler ? "coordinator/window" : "window", w);
      if (w != long(r.window))
        throw cosim::InputError(fmt::format("{}: holds window {}, its name says {} (damaged?)", f, w, r.window));
    }
    cosim::Archive a(r.coupler, cosim::Archive::Mode::Read);
    a.io("coordinator/t", r.t);
    // the same case, but for the keys a restart may change (the end time, the numerics): every
    // key's value compared, given or default, wherever the file writes it
    std::string saved;
    a.text("case", saved);
    const auto theirs = cosim::load_case_text(saved, r.coupler, {}).values_text(), ours = c.values_text();
    auto may_change = [](const std::string& path) {
      return std::any_of(std::begin(kRestartMayChange), std::end(kRestartMayChange),
                         [&](const char* k) { return path == k; });
    };
    std::vector<std::string> differ;
    auto value_in = [](const std::map<std::string, std::string>& m, const std::string& k) {
      const auto it = m.find(k);
      return it == m.end() ? std::string("(none)") : it->second;
    };
    std::set<std::string> keys;
    for (const auto& [k, v] : theirs) keys.insert(k);
    for (const auto& [k, v] : ours) keys.insert(k);
    for (const std::string& k : keys)
      if (!may_change(k) && value_in(theirs, k) != value_in(ours, k))
        differ.push_back(fmt::format("{} = {} (the checkpoint's: {})", k, value_in(ours, k), value_in(theirs, k)));
    if (!differ.empty())
      throw cosim::InputError(fmt::format(
          "{}: the checkpoint is of another case: {}{}; only run.end_time and the numerics (coupling.scheme, "
          "coupling.max_window, ..., README: restart) may differ from the case the run was started with "
          "(RUN/case.toml; give the same --set overrides)",
          r.coupler, differ.front(), differ.size() > 1 ? fmt::format(" and {} more", differ.size() - 1) : ""));
    if (c.real("run.end_time") <= r.t * (1 + 1e-12))
      c.fail("run.end_time", fmt::format("the checkpoint {} is at t = {:.9g} s: nothing left to run (raise "
                                         "run.end_time to extend the run)",
                                         r.coupler, r.t));
    return r;
  }
  throw cosim::InputError(
      fmt::format("{}: no checkpoint that the coupler, the flume and the DEM all wrote (coupler: {}, flume: {}, dem: "
                  "{} files; coupling.checkpoint_interval = {} windows)",
                  folder, mine.size(), flume.size(), dem.size(), c.integer("coupling.checkpoint_interval")));
}

}  // namespace

int run_case(const cosim::RunOptions& o) {
  const cosim::Case c = cosim::load_case(o.case_file, o.overrides);
  const bool coupled = c.has("flume") && c.has("dem") && c.has("flume.caisson");
  if (!coupled && !o.restart.empty())
    throw cosim::InputError(
        fmt::format("coupler run --restart {}: {} is not a coupled case (no [flume], [dem] or "
                    "[flume.caisson]): only coupled runs write checkpoints",
                    o.restart, o.case_file));
  if (!coupled) return run_side_by_side(c, o);
  const Endpoint::Settings settings = settings_from_case(c);
  const double t_end = c.real("run.end_time"), heartbeat = c.real("coupling.heartbeat_timeout");
  if (!o.restart.empty() && !std::filesystem::is_directory(o.restart))
    throw cosim::InputError(fmt::format("coupler run --restart {}: no such folder", o.restart));
  // --restart RUN/ --out NEW/: a branch, RUN/ copied into NEW/ and continued there (RUN/ untouched)
  const bool branch = !o.restart.empty() && o.out != "run" &&
                      std::filesystem::weakly_canonical(o.out) != std::filesystem::weakly_canonical(o.restart);
  const std::filesystem::path run_dir = o.restart.empty() || branch ? o.out : o.restart;
  if (branch) {
    std::error_code ec;
    if (std::filesystem::exists(run_dir) && !std::filesystem::is_empty(run_dir))
      throw cosim::InputError(
          fmt::format("coupler run --restart {} --out {}: {} is not empty (a branch starts "
                      "in a new folder)",
                      o.restart, o.out, o.out));
    find_restart(c, o.restart);  // refused before anything is copied
    std::filesystem::create_directories(run_dir);
    std::filesystem::copy(o.restart, run_dir, std::filesystem::copy_options::recursive, ec);
    if (ec) throw cosim::RunError(fmt::format("cannot copy {} to {}: {}", o.restart, o.out, ec.message()));
  }
  std::optional<Restart> restart;
  if (!o.restart.empty()) restart = find_restart(c, run_dir);
  if (branch) cosim::log_line("coupler", o.quiet, fmt::format("a branch of {}: continued in {}", o.restart, o.out));
  const std::string checkpoints = (run_dir / "checkpoints").string();
  const auto interval = std::uint64_t(c.integer("coupling.checkpoint_interval"));
  std::filesystem::create_directories(run_dir);
  {
    std::ofstream keep(run_dir / "case.toml");
    keep << c.text_after_overrides();
  }
  auto log = [&](const std::string& m) { cosim::log_line("coupler", o.quiet, m); };

  remove_stale_segments();  // left in /dev/shm by runs that were killed outright
  Segment seg = Segment::create(unique_segment_name(), static_cast<std::uint32_t>(c.integer("coupling.max_panels")));
  Header& h = seg.header();
  h.max_window = settings.max_window;
  h.mode = settings.mode;
  h.scheme = settings.scheme;
  const std::string bin = own_bin_dir();
  setenv("COSIM_PROGRESS", "plain", 1);  // two solvers, one terminal: plain log lines from each
  auto args_for = [&](const std::string& out, const std::string& from) {
    std::vector<std::string> a{"run", o.case_file, "--attach", seg.name(), "--out", out};
    for (const auto& s : o.overrides) a.insert(a.end(), {"--set", s});
    if (o.quiet) a.push_back("--quiet");
    if (restart) a.insert(a.end(), {"--restart", from});
    return a;
  };
  // Each solver pins itself to its CPUs before its threads start (COSIM_PIN_CPUS, read by
  // cli_main); the coupler sits beside the DEM.
  const CorePlan cores = c.flag("coupling.pin_cores") ? plan_cores(static_cast<int>(c.integer("flume.solver.threads")),
                                                                   static_cast<int>(c.integer("dem.threads")))
                                                      : CorePlan{{}, {}, "coupling.pin_cores = false"};
  std::vector<Child> children;
  if (cores.pinned()) setenv("COSIM_PIN_CPUS", cosim::cpu_list(cores.flume).c_str(), 1);
  children.push_back(
      spawn("flume", bin + "/flume", args_for((run_dir / "flume.h5").string(), restart ? restart->flume : "")));
  if (cores.pinned()) setenv("COSIM_PIN_CPUS", cosim::cpu_list(cores.dem).c_str(), 1);
  children.push_back(spawn("dem", bin + "/dem", args_for((run_dir / "dem.h5").string(), restart ? restart->dem : "")));
  unsetenv("COSIM_PIN_CPUS");
  if (cores.pinned()) {
    cosim::pin_to(cores.dem);
    log(fmt::format("cores (coupling.pin_cores): the flume on CPU {}, the DEM and the coupler on CPU {}",
                    cosim::cpu_list(cores.flume), cosim::cpu_list(cores.dem)));
  } else {
    log("cores: not pinned (" + cores.why_not + ")");
  }
  if (restart)
    log(fmt::format("continuing from the checkpoint of window {} (t = {:.9g} s): {}", restart->window, restart->t,
                    restart->coupler));
  log(fmt::format("segment {}; {} scheme, {}, windows up to {:g} s, heartbeat timeout {:g} s", seg.name(),
                  c.text("coupling.scheme"), c.text("coupling.mode"), settings.max_window, heartbeat));

  // A side is alive while its process has not ended; an ended one is reaped here at once.
  auto alive = [&](Side s) { return still_running(children[static_cast<std::size_t>(s)]); };
  const Scheme scheme = settings.scheme == 2   ? Scheme::Implicit
                        : settings.scheme == 1 ? Scheme::Serial
                                               : Scheme::Parallel;
  Coordinator coord(seg, scheme, settings.max_window, heartbeat, alive);
  Iteration iteration;
  iteration.tolerance = c.real("coupling.tolerance");
  iteration.max_iterations = int(c.integer("coupling.max_iterations"));
  iteration.relaxation = c.real("coupling.relaxation");
  iteration.growth_windows = int(c.integer("coupling.growth_windows"));
  iteration.gravity = c.has("flume.gravity") ? c.real("flume.gravity") : 9.81;
  coord.set_iteration(iteration);
  const std::vector<double>& added = c.reals("coupling.added_mass");
  if (const auto am = estimate_added_mass(c); am && c.text("coupling.mode") == "two-way")
    log(describe(*am, c.text("coupling.scheme"), added[0]));
  // implicit: passes over all windows, the most in one, windows accepted unconverged
  long passes = 0, most_passes = 0, unconverged = 0;
  std::optional<std::string> unstable;
  std::optional<cosim::Archive> resume;
  cosim::h5::File::Rows keep;
  if (restart) {
    resume.emplace(restart->coupler, cosim::Archive::Mode::Read);
    keep = resume->output_rows();
  }
  std::optional<WindowLog> record(std::in_place, (run_dir / "coupling.h5").string(), c, restart ? &keep : nullptr);
  WindowLog& windows = *record;
  std::optional<PartnerFailed> failure;
  int signal = 0;
  const auto wall0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); };
  double wall_before = 0;  // a continued run: the run's wall seconds up to its checkpoint
  cosim::Progress progress("coupler", t_end, o.quiet);
  // What a checkpoint holds beside the coordinator's state: the run's counts and coupling.h5's rows.
  auto run_state = [&](cosim::Archive& a) {
    coord.checkpoint(a);
    a.io("run/passes", passes), a.io("run/most_passes", most_passes), a.io("run/unconverged", unconverged);
    if (a.writing() || a.has("run/wall_seconds")) {  // not in checkpoints written before
      double wall = wall_before + elapsed();
      a.io("run/wall_seconds", wall);
      if (!a.writing()) wall_before = wall;
    }
    windows.checkpoint(a);
  };
  // A checkpoint of window N is committed once window N + 1 is done: by then both sides have
  // written theirs of N (at the start of N + 1), so a coupler checkpoint always has its partners.
  std::optional<cosim::Archive> pending;
  std::uint64_t pending_window = 0, last_checkpoint = restart ? restart->window : 0;
  try {
    coord.wait_ready(kStartupSeconds);
    if (resume) {
      run_state(*resume);
      resume.reset();
    }
    log(fmt::format("both sides ready: {} panels; running to {:g} s", seg.panel_count(), t_end));
    double t = restart ? restart->t : 0;
    const double eps = 1e-9 * std::max(1.0, t_end);
    while (t < t_end - eps) {
      const WindowReport r = coord.run_window(t, t_end);
      const std::uint64_t window = h.window_seq.load();
      if (pending && window == pending_window + 1) {
        // both sides wrote theirs of that window at the start of this one, before they finished it
        for (const char* side : {"flume", "dem"})
          if (!std::filesystem::exists(cosim::checkpoint_path(checkpoints, side, pending_window)))
            throw cosim::RunError(
                fmt::format("{}: the {} did not write its checkpoint of window {}", checkpoints, side, pending_window));
        pending->commit();
        pending.reset();
        cosim::remove_checkpoints_before(checkpoints, "coupler", last_checkpoint);
        last_checkpoint = pending_window;
      }
      windows.add(r);
      passes += r.iterations, most_passes = std::max<long>(most_passes, r.iterations);
      if (!r.converged && unconverged++ == 0)
        cosim::log_line(
            "coupler", false,
            fmt::format("warning: t = {:.6g} s: the window is accepted after coupling.max_iterations = {} "
                        "passes with the residual {:.3g} m/s, above coupling.tolerance x |g| x window = "
                        "{:.3g} m/s; warned once, counted at the end",
                        r.t_end, iteration.max_iterations, r.residual, iteration.tolerance * iteration.gravity * r.dt));
      t = r.t_end;
      if (interval > 0 && window % interval == 0 && window > last_checkpoint && t < t_end - eps) {
        pending.emplace(cosim::checkpoint_path(checkpoints, "coupler", window), cosim::Archive::Mode::Write);
        std::string text = c.text_after_overrides();
        pending->text("case", text);
        run_state(*pending);
        pending_window = window;
      }
      progress.update(t, fmt::format("window {:.3g} s, {} sub-steps", r.dt, r.substeps));
    }
    pending.reset();  // the last window's: no window after it, so the sides wrote none
    coord.finish();
  } catch (const CouplingUnstable& e) {
    coord.abort();
    unstable = fmt::format(
        "the coupling is unstable: {} ({} scheme, coupling.added_mass = [{:g}, {:g}, {:g}]): the added-mass "
        "instability of the explicit exchange, the water that moves with the caisson heavier than it; use "
        "coupling.scheme = \"implicit\", or raise coupling.added_mass (README, the coupler: stability)",
        e.what(), c.text("coupling.scheme"), added[0], added[1], added[2]);
  } catch (const PartnerFailed& e) {
    coord.abort();
    failure = e;
    // a runaway that a side stopped before the watch did: say what the watch saw
    if (const std::string g = coord.growth_so_far(); !g.empty())
      failure->message += fmt::format(
          "; before it {}: the added-mass instability of the explicit exchange? use coupling.scheme = \"implicit\", "
          "or raise coupling.added_mass",
          g);
  } catch (const cosim::Interrupted& e) {
    coord.abort();
    signal = e.signal;
  } catch (...) {
    coord.abort();
    supervise(children);
    throw;
  }
  const double wall = wall_before + elapsed();
  windows.summary("wall_seconds", wall);
  windows.summary("passes", double(passes));
  windows.summary("unconverged_windows", double(unconverged));
  windows.flush();
  const long n_windows = windows.windows;
  const double flume_s = windows.flume_s, dem_s = windows.dem_s, exchange_s = windows.exchange_s;
  record.reset();       // coupling.h5 closed: run.h5 links it
  supervise(children);  // both sides flush their files and end (a stopped side exits non-zero)

  write_run_links(run_dir, c);

  if (signal == 0) signal = cosim::interrupt_signal();
  if (signal) throw cosim::Interrupted{signal};
  if (unstable)
    throw cosim::RunError(fmt::format("{}; files in {} keep what was written", *unstable, run_dir.string()));
  if (failure && WIFEXITED(children[static_cast<std::size_t>(failure->side)].status) &&
      WEXITSTATUS(children[static_cast<std::size_t>(failure->side)].status) == cosim::kExitBadInput)
    throw cosim::InputError(fmt::format("{} refused the case (see its message above); the other side was stopped",
                                        side_name(failure->side)));
  if (failure) {
    // a side that ended without its message (a crash): how it ended
    const int st = children[static_cast<std::size_t>(failure->side)].status;
    const std::string how =
        WIFSIGNALED(st) ? fmt::format(" ({}: {})", describe_status(st), strsignal(WTERMSIG(st))) : "";
    throw cosim::RunError(fmt::format("{} failed: {}{}; the other side was stopped; files in {} keep what was written",
                                      side_name(failure->side), failure->message, how, run_dir.string()));
  }
  for (const Child& ch : children)
    if (!succeeded(ch.status))
      throw cosim::RunError(fmt::format("{} ended with {} after the last window; files in {}", ch.name,
                                        describe_status(ch.status), run_dir.string()));
  progress.finish(t_end);
  if (scheme == Scheme::Implicit)
    log(
        fmt::format("implicit: {} passes over {} windows ({:.2f} a window, at most {}); {} window{} accepted "
                    "unconverged after coupling.max_iterations = {}",
                    passes, n_windows, n_windows ? double(passes) / double(n_windows) : 0.0, most_passes, unconverged,
                    unconverged == 1 ? "" : "s", iteration.max_iterations));
  log(
      fmt::format("{} windows in {:.3f} s wall: flume {:.3f} s, dem {:.3f} s, exchange {:.3f} s ({:.1f} us a "
                  "window, {:.2f} % of the wall time); done: {}",
                  n_windows, wall, flume_s, dem_s, exchange_s, n_windows ? 1e6 * exchange_s / double(n_windows) : 0.0,
                  wall > 0 ? 100 * exchange_s / wall : 0.0, (run_dir / "run.h5").string()));
  return cosim::kExitOk;
}

}  // namespace coupler
