// `flume run CASE`: map the case onto flume::Config, run the time loop, write flume.h5
// (DESIGN.md section 4) with its XDMF sidecar flume.xmf.
#include "run.hpp"

#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "cosim/case.hpp"
#include "cosim/checkpoint.hpp"
#include "cosim/cli.hpp"
#include "cosim/cpus.hpp"
#include "cosim/errors.hpp"
#include "cosim/h5.hpp"
#include "cosim/xdmf.hpp"
#include "coupler/case_settings.hpp"
#include "flume.hpp"
#include "parallel.hpp"
#include "probes.hpp"

namespace flume {

namespace {

constexpr const char* kProgram = "flume";

double cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

/// flume.h5: /grid, /fields snapshots, /probes, /diagnostics every step.
class Output {
 public:
  /// `keep`: a restart's rows to keep of each series (nullptr: a new file).
  Output(const std::string& path, const cosim::Case& c, const Flume& fl, std::vector<double> probe_x,
         double still_level, const cosim::h5::File::Rows* keep)
      : path_(path),
        file_(path, c.text_after_overrides(), c.real("output.flush_interval"), keep),
        probe_x_(std::move(probe_x)),
        still_(still_level) {
    const Grid& g = fl.grid();
    file_.write("/grid/xf", g.xf, {}, "m");
    file_.write("/grid/yf", g.yf, {}, "m");
    const std::vector<std::uint64_t> shape{std::uint64_t(g.ny), std::uint64_t(g.nx)};
    // Open volume fraction of each cell (1 fluid, 0 solid, between: the bed and structures cut
    // into partial cells), so that pictures draw the solids as the solver sees them.
    file_.write("/grid/open", fl.apertures().Vc, shape, "-");
    // Porosity of each cell (1 clear, n in a porous zone): the mound in the pictures.
    if (fl.porous()) file_.write("/grid/porosity", fl.porous()->cell_porosity(), shape, "-");
    fields_ = &file_.series("/fields", {{"F", shape, cosim::h5::ColumnType::Real, "-"},
                                        {"u", shape, cosim::h5::ColumnType::Real, "m/s"},
                                        {"v", shape, cosim::h5::ColumnType::Real, "m/s"},
                                        {"p", shape, cosim::h5::ColumnType::Real, "Pa"}});
    if (!probe_x_.empty()) {
      file_.write("/probes/x", probe_x_, {}, "m");
      probes_ = &file_.series("/probes", {{"eta", {std::uint64_t(probe_x_.size())}, cosim::h5::ColumnType::Real, "m"}});
      eta_.resize(probe_x_.size());
    }
    if (const Caisson* cs = fl.caisson()) {
      // the panels (DESIGN.md section 2): x, y, nx, ny, length; their pressure and force per row
      const auto& P = cs->panels();
      std::vector<double> rows;
      for (const Panel& q : P) rows.insert(rows.end(), {q.x, q.y, q.nx, q.ny, q.length});
      file_.write("/interface/panels", rows, {std::uint64_t(P.size()), 5}, "m");
      file_.write("/interface/cog", std::vector<double>{cs->cog()[0], cs->cog()[1]}, {}, "m");
      // offset: where the caisson's cells are from the drawn outline (re-cuts, flume.caisson.recut); the
      // panel k is at /interface/panels[k, 0:2] + offset
      interface_ =
          &file_.series("/interface", {{"pressure", {std::uint64_t(P.size())}, cosim::h5::ColumnType::Real, "Pa"},
                                       {"force", {3}, cosim::h5::ColumnType::Real, "N/m"},
                                       {"offset", {2}, cosim::h5::ColumnType::Real, "m"}});
    }
    using cosim::h5::ColumnType;
    diag_ = &file_.series("/diagnostics", {{"dt", {}, ColumnType::Real, "s"},
                                           {"volume", {}, ColumnType::Real, "m^2"},
                                           {"max_courant", {}, ColumnType::Real, "-"},
                                           {"poisson_iterations", {}, ColumnType::Int, ""},
                                           {"poisson_residual", {}, ColumnType::Real, "-"},
                                           {"poisson_seconds", {}, ColumnType::Real, "s"},
                                           {"wall_seconds", {}, ColumnType::Real, "s"},
                                           {"vof_clipped", {}, ColumnType::Real, "m^2"},
                                           {"inflow", {}, ColumnType::Real, "m^2"},
                                           {"source", {}, ColumnType::Real, "m^2"},
                                           {"overtopping", {}, ColumnType::Real, "m^2"},
                                           {"limit", {}, ColumnType::Int, ""},
                                           {"recut", {}, ColumnType::Real, "m^2"}});
    std::string names;
    for (std::size_t k = 0; k < fl.limit_names().size(); ++k)
      names += fmt::format("{}{}: {}", k ? ", " : "", k, fl.limit_names()[k]);
    file_.ensure_group("/diagnostics");
    file_.attribute("/diagnostics", "limit_names", names);
    file_.attribute("/diagnostics", "poisson_solver", fl.config().numerics.poisson_solver);
  }

  void snapshot(const Flume& fl) {
    fl.cell_velocity(uc_, vc_);
    const Fields& f = fl.fields();
    fields_->append(fl.time(), {f.F, uc_, vc_, f.p});
    times_.push_back(fl.time());
    if (file_.maybe_flush()) write_xdmf(fl);
  }

  /// The sidecar lists the snapshots flushed so far, so a killed run's flume.xmf opens.
  void write_xdmf(const Flume& fl) {
    const std::filesystem::path p(path_);
    cosim::xdmf::write_rect_fields(
        p.parent_path() / (p.stem().string() + ".xmf"), p.filename().string(), std::size_t(fl.grid().nx),
        std::size_t(fl.grid().ny), times_, {"F", "u", "v", "p"},
        fl.porous() ? std::vector<std::string>{"open", "porosity"} : std::vector<std::string>{"open"});
  }

  void probes(const Flume& fl) {
    if (!probes_) return;
    for (std::size_t k = 0; k < probe_x_.size(); ++k) eta_[k] = surface_elevation(fl, probe_x_[k], still_);
    probes_->append(fl.time(), {eta_});
  }

  /// One row of /interface: the panels' pressure and their force (Fx, Fy, M about the CoG).
  std::array<double, 3> interface(const Flume& fl) {
    if (!interface_) return {0, 0, 0};
    fl.panel_pressures(panel_p_);
    const auto F = fl.caisson()->force(panel_p_);
    const auto off = fl.caisson_offset();
    interface_->append(fl.time(), {panel_p_, std::span<const double>(F.data(), 3), std::span<const double>(off)});
    return F;
  }

  /// A coupled run's /interface row at a window's end: the pressures the DEM got for the window.
  void interface_row(double t, const std::vector<double>& p, const Flume& fl) {
    const auto F = fl.caisson()->force(p);
    const auto off = fl.caisson_offset();
    interface_->append(t, {p, std::span<const double>(F.data(), 3), std::span<const double>(off)});
  }

  void diagnostics(const Flume& fl) {
    const StepLog& s = fl.last();
    const double row[13] = {s.dt,
                            s.volume,
                            s.max_courant,
                            double(s.poisson_iterations),
                            s.poisson_residual,
                            s.poisson_seconds,
                            s.wall_seconds,
                            s.vof_clipped,
                            s.inflow,
                            s.source,
                            s.overtopping,
                            double(s.limit),
                            s.recut};
    auto col = [&](int k) { return std::span<const double>(row + k, 1); };
    diag_->append(s.t, {col(0), col(1), col(2), col(3), col(4), col(5), col(6), col(7), col(8), col(9), col(10),
                        col(11), col(12)});
    if (file_.maybe_flush()) write_xdmf(fl);
  }

  void summary(const std::string& name, double value) { file_.attribute("/diagnostics", name, value); }
  /// A checkpoint: the rows of every series (flushed first, so the file holds them) and the
  /// snapshot times of the sidecar.
  void checkpoint(cosim::Archive& a) {
    a.output(file_);
    a.io("output/snapshot_times", times_);
  }
  void finish(const Flume& fl) {
    file_.flush();
    write_xdmf(fl);
  }

 private:
  std::string path_;
  cosim::h5::File file_;
  cosim::h5::Series* fields_ = nullptr;
  cosim::h5::Series* probes_ = nullptr;
  cosim::h5::Series* diag_ = nullptr;
  cosim::h5::Series* interface_ = nullptr;
  std::vector<double> probe_x_, eta_, uc_, vc_, times_, panel_p_;
  double still_;

 public:
  /// A coupling window that may be repeated: its rows are held (hold), dropped when it is
  /// repeated (take_back), written when it is accepted (release).
  cosim::h5::HeldRows window_rows{file_, times_};
};

/// Memory the machine can give now (MemAvailable of /proc/meminfo), bytes; 0 when unknown.
double available_memory() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  while (in >> key >> kb) {
    if (key == "MemAvailable:") return kb * 1024.0;
    in.ignore(256, '\n');
  }
  return 0;
}

/// Bytes a grid cell costs, measured: 429 at 8.4 M cells (dam break a/640), 375 at 3 M (the
/// paper's case refined 8x), peak resident size over cells; rounded up.
constexpr double kBytesPerCell = 450;

/// A grid that cannot fit is bad input: refused before anything is allocated, not a crash.
void check_grid_fits(const cosim::Case& c, const Config& cfg) {
  const double nx = double(axis_faces(cfg.grid.x, cfg.grid.refine, cfg.grid.max_ratio).size() - 1);
  const double ny = double(axis_faces(cfg.grid.y, cfg.grid.refine, cfg.grid.max_ratio).size() - 1);
  const double need = kBytesPerCell * nx * ny, have = available_memory();
  if (nx * ny >= 2147483647.0)
    c.fail("flume.grid.refine",
           fmt::format("{:.0f} x {:.0f} = {:.3g} cells: more than the 2^31 a grid may have", nx, ny, nx * ny));
  if (have > 0 && need > 0.9 * have)
    c.fail("flume.grid.refine",
           fmt::format("{:.0f} x {:.0f} = {:.3g} cells need about {:.1f} GB ({:.0f} bytes a cell), "
                       "and {:.1f} GB of memory is available: refine less",
                       nx, ny, nx * ny, need / 1e9, kBytesPerCell, have / 1e9));
}

/// The log line of the flume's last re-cut of the caisson (Flume::follow_caisson).
std::string recut_text(const Flume& fl) {
  const Recut& r = fl.last_recut();
  const auto off = fl.caisson_offset();
  return fmt::format(
      "t = {:.6g} s: the caisson re-cut by ({:+d}, {:+d}) cells, now ({:+.4g}, {:+.4g}) m from its drawn outline: "
      "{:.4g} m^2 of water in the cells it covered, {:.4g} m^2 filled into the cells it left (the walls' sources "
      "put in {:+.4g} m^2 since the last re-cut)",
      r.t, r.step[0], r.step[1], off[0], off[1], r.removed, r.added, r.sources);
}

/// The caisson's reach: the largest distance from its centre of gravity to a panel (m); a rotation
/// theta moves its walls by up to theta times it.
double caisson_reach(const Caisson& cs) {
  double r = 0;
  for (const Panel& q : cs.panels()) r = std::max(r, std::hypot(q.x - cs.cog()[0], q.y - cs.cog()[1]));
  return r;
}

/// The small-displacement check with re-cuts: they follow the translation; a rotation whose walls
/// move more than max_displacement of a cell is past the model. The warning, or "" when within.
std::string rotation_warning(double t, double theta, const Caisson& cs, const CaissonSpec& spec, double cell_min) {
  const double moved = std::abs(theta) * caisson_reach(cs);
  if (moved <= spec.max_displacement * cell_min) return {};
  return fmt::format(
      "t = {:.6g} s: the caisson has turned {:.4g} mrad, which moves its walls by up to {:.4g} m ({:.3g} of the "
      "smallest cell beside it, {:.4g} m), past flume.caisson.max_displacement = {:g}: re-cuts follow its "
      "translation, its rotation stays in the small-displacement model (the panels keep their normals)",
      t, 1e3 * theta, moved, moved / cell_min, cell_min, spec.max_displacement);
}

/// In a coupled run the coupling decides the caisson's motion: two-way, the DEM's ("coupled");
/// one-way, held still ("fixed"). A prescribed motion (sine, series) is refused there.
void take_caisson_motion(const cosim::Case& c, Config& cfg) {
  if (!c.has("flume.caisson"))
    c.fail("flume.caisson", "flume run --attach: a coupled run exchanges the caisson's panels: no [flume.caisson]");
  const std::string& m = cfg.caisson.motion;
  if (m != "fixed" && m != "coupled")
    c.fail("flume.caisson.motion",
           fmt::format("\"{}\" in a coupled run: the DEM moves the caisson (two-way) or it stays still (one-way); "
                       "use \"fixed\" or \"coupled\"",
                       m));
  cfg.caisson.motion = c.text("coupling.mode") == "two-way" ? "coupled" : "fixed";
}

/// A coupled run whose DEM starts from a `dem pack` file (dem.particles.file with /pack/caisson_pose:
/// the caisson's centre of gravity as drawn and as settled, x, y, theta): the flume keeps its outline
/// as drawn, on its cell faces (small displacements), and counts the DEM's displacement from the
/// drawn pose: the settled offset plus the run's (CaissonSpec::settled). Returns the drawn pose
/// (empty when there is no such file), which must be the flume's centre of gravity.
std::optional<std::array<double, 3>> take_settled_pose(const cosim::Case& c, Config& cfg) {
  if (!c.has("dem.particles")) return std::nullopt;
  if (c.has("dem.mound") && c.text("dem.mound.model") == "rigid") return std::nullopt;  // the DEM reads no pack
  const std::string file = c.path_of("dem.particles.file");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;  // the DEM names what is missing
  std::ifstream in(file, std::ios::binary);
  char head[8] = {};
  if (!in.read(head, sizeof head) || std::string(head, 8) != std::string("\x89HDF\r\n\x1a\n", 8)) return std::nullopt;
  if (!cosim::h5::exists(file, "/pack/caisson_pose")) return std::nullopt;
  const std::vector<double> pose = cosim::h5::read(file, "/pack/caisson_pose", nullptr);
  if (pose.size() != 6) c.fail("dem.particles.file", file + ": /pack/caisson_pose is not (2, 3) as dem pack writes it");
  cfg.caisson.settled = {pose[3] - pose[0], pose[4] - pose[1], pose[5] - pose[2]};
  return std::array<double, 3>{pose[0], pose[1], pose[2]};
}

/// The flume's side of a coupled run (DESIGN.md section 2): publish the panels and the stable
/// step, then, window by window, take the DEM's caisson motion (two-way), step to the window's
/// end exactly, hand over the panel pressures and write the /interface row of the window (the
/// pressures the DEM got: this window's end in the serial scheme, the one before in parallel).
/// Implicit: each window's first pass saves the window-start state (`save`: the flume's and the
/// run loop's) and holds the output rows; a repeated pass restores it (`restore`) and drops them;
/// the next window, or the run's end, accepts the last pass and writes them.
///
/// Checkpoints: every coupling.checkpoint_interval windows, at the start of the window after (when
/// the window before is accepted), `run_state(a)` and this loop's own state go to
/// RUN/checkpoints/flume-<window>.h5; a restart (`resume`) reads this loop's state from it.
template <class OneStep, class Log, class Save, class Restore, class State>
void run_windows(const std::string& segment, const cosim::Case& c, Flume& fl, Output& output, OneStep&& one_step,
                 double eps, Log&& log, Save&& save, Restore&& restore, State&& run_state, cosim::Archive* resume,
                 const std::string& checkpoints) {
  const Numerics& n = fl.config().numerics;
  if (n.dt_hold > 0)
    c.fail("flume.time.dt_hold",
           "holds the step of a flume run alone; a coupled run's windows do not use it (allowed here: 0)");
  const coupler::Endpoint::Settings settings = coupler::settings_from_case(c);
  coupler::Endpoint ep(segment, coupler::Side::Flume);
  double last_window = 0;  // 0 before the first
  // The window the flume proposes: its stable step now, as limit_dt would take it, grown from the
  // last window (not from its last step, which an output time may have cut short).
  auto proposal = [&] {
    if (n.dt_fixed > 0) return n.dt_fixed;
    const auto lim = fl.stability_limits();
    double dt = std::min(*std::min_element(lim.begin(), lim.end()), n.dt_max);
    return std::min(dt, last_window > 0 ? n.dt_growth * last_window : n.dt_initial);
  };
  // The handshake compares the panels as drawn (both sides compute them from the case): a restart
  // after a re-cut has its cells whole cells away, and the DEM its caisson as the case draws it.
  std::vector<double> rows, p_now, p_got;
  for (const Panel& q : fl.drawn_panels()) rows.insert(rows.end(), {q.x, q.y, q.nx, q.ny, q.length});
  fl.panel_pressures(p_now);
  p_got = p_now;
  bool warned = false;
  long repeated = 0;
  cosim::CheckpointClock checkpoint{static_cast<std::uint64_t>(c.integer("coupling.checkpoint_interval")), 0};
  auto loop_state = [&](cosim::Archive& a) {
    auto in = a.scope("windows");
    a.io("last_window", last_window), a.io("pressure_got", p_got);
    a.io("warned", warned), a.io("repeated", repeated);
  };
  if (resume) {
    loop_state(*resume);
    long w = 0;
    resume->io("window", w);
    checkpoint.last = std::uint64_t(w);
  }
  try {
    // a restart: the coordinator put the exchanged values of the checkpoint into the segment
    ep.publish_panels(rows, proposal(), resume ? std::vector<double>{} : p_now);
    if (const std::string m = ep.handshake(rows, settings); !m.empty())
      throw cosim::RunError("coupling handshake: " + m);
    log(fmt::format("coupled through {}: {} panels, {}{}", segment, rows.size() / 5,
                    settings.mode == 0 ? "the caisson moves with the DEM" : "the caisson held still (one-way)",
                    resume ? fmt::format("; continued from {} (window {}, t = {:.9g} s)", resume->path(),
                                         checkpoint.last, fl.time())
                           : std::string()));
    std::vector<double> wn;
    // The small-displacement check (as for a prescribed motion): the DEM's caisson against the
    // smallest cell beside it, which the flume's caisson keeps.
    const CaissonSpec& spec = fl.config().caisson;
    double cell_min = INFINITY;
    for (const Panel& q : fl.caisson()->panels()) cell_min = std::min(cell_min, 2 * q.delta);
    const bool implicit = settings.scheme == 2;
    while (auto w = ep.next_window()) {
      const auto t0 = std::chrono::steady_clock::now();
      if (checkpoint.due(w->seq, w->iteration)) {
        output.window_rows.release();  // the window before is accepted: its rows are the file's
        checkpoint.write(checkpoints, "flume", w->seq - 1, c.text_after_overrides(),
                         [&](cosim::Archive& a) { run_state(a), loop_state(a); });
      }
      if (implicit && w->iteration == 0) {
        output.window_rows.release();
        save();
        output.window_rows.hold();
      } else if (implicit) {
        restore();
        output.window_rows.take_back();
        ++repeated;
      }
      if (settings.mode == 0) {
        const auto k = ep.caisson_in();
        // explicit: the DEM's velocity at this window's start, carried on by its last mean acceleration;
        // implicit: the guess is the velocity at the window's end, reached from the accepted one at its
        // start by the window's mean acceleration, so the walls start from that one
        const double ramp = implicit ? w->t1 - w->t0 : 0.0;
        // (parallel holds the walls at the DEM's velocity over the window: carried on, the paper's case
        // ran away in the wave at 19.25 s, README the coupler)
        fl.set_caisson_motion({k[3] - ramp * k[6], k[4] - ramp * k[7], k[5] - ramp * k[8]}, {k[6], k[7], k[8]},
                              settings.scheme != 0);
        // from the drawn pose: a pack's settled offset (CaissonSpec::settled) and the run's displacement
        const std::array<double, 3> d{spec.settled[0] + k[0], spec.settled[1] + k[1], spec.settled[2] + k[2]};
        if (spec.recut) {
          // between windows: the cells follow the DEM's caisson (the repeated pass of a window
          // starts again from the cut it started with)
          if (fl.follow_caisson(d))
            log(recut_text(fl) + (w->iteration > 0 ? fmt::format(" (pass {} of the window)", w->iteration + 1) : ""));
          if (!warned)
            if (const std::string m = rotation_warning(w->t0, d[2], *fl.caisson(), spec, cell_min); !m.empty()) {
              if (spec.stop_on_displacement) throw cosim::RunError(m + " (flume.caisson.stop_on_displacement)");
              cosim::log_line(kProgram, false, "warning: " + m + "; warned once");
              warned = true;
            }
        }
        const double moved = std::hypot(d[0], d[1]);
        const double limit = spec.max_displacement * cell_min;
        if (!spec.recut && moved > limit && !warned) {
          const std::string m = fmt::format(
              "t = {:.6g} s: the DEM's caisson has moved {:.4g} m from its drawn pose ({:.3g} of the smallest cell "
              "beside it, {:.4g} m), past flume.caisson.max_displacement = {:g}: the flume keeps it in its cells "
              "(small displacements)",
              w->t0, moved, moved / cell_min, cell_min, spec.max_displacement);
          if (spec.stop_on_displacement) throw cosim::RunError(m + " (flume.caisson.stop_on_displacement)");
          cosim::log_line(kProgram, false, "warning: " + m + "; warned once");
          warned = true;
        }
      }
      while (fl.time() < w->t1 - eps) {
        one_step(w->t1);
        ep.heartbeat();
      }
      last_window = w->t1 - w->t0;
      fl.panel_pressures(p_now);
      std::copy(p_now.begin(), p_now.end(), ep.pressure_out().begin());
      output.interface_row(w->t1, settings.scheme != 0 ? p_now : p_got, fl);
      p_got = p_now;
      // the fluid's work rate on the caisson: -sum p (w . n) L with the walls' motion at the window's end
      fl.caisson()->normal_velocity(fl.wall_velocity(), wn);
      double power = 0;
      for (std::size_t i = 0; i < wn.size(); ++i) power -= p_now[i] * wn[i] * fl.caisson()->panels()[i].length;
      // the stable step for the next window (a scan of the grid: the flume's work, timed with its window)
      const double next = proposal();
      ep.finish_window(next, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0, power);
    }
    output.window_rows.release();  // the last window's last pass is accepted (or the run stopped in it)
    if (implicit)
      log(fmt::format("implicit: {} windows repeated (the flume restored its window-start state)", repeated));
    if (ep.state() != coupler::RunState::Finished)
      throw cosim::RunError(
          fmt::format("t = {:.6g} s: the coupler stopped the run (the other side failed, or a "
                      "signal); flume.h5 keeps what was computed",
                      fl.time()));
  } catch (const cosim::Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    if (ep.state() != coupler::RunState::Failed) ep.fail(e.what());
    throw;
  }
}

}  // namespace

int run_case(const cosim::RunOptions& o) {
  const cosim::Case c = cosim::load_case(o.case_file, o.overrides);
  if (!c.has("flume")) c.fail("flume", "the case has no [flume] section: nothing for the flume to run");
  const bool coupled = !o.attach.empty();
  cosim::h5::File::Rows keep;
  const std::unique_ptr<cosim::Archive> resume = cosim::open_restart(kProgram, o.restart, o.attach, keep);
  Config cfg = config_from_case(c);
  if (coupled) take_caisson_motion(c, cfg);
  const auto drawn = coupled ? take_settled_pose(c, cfg) : std::nullopt;
  check_grid_fits(c, cfg);
  auto log = [&](const std::string& m) { cosim::log_line(kProgram, o.quiet, m); };

  std::unique_ptr<Flume> made;
  try {
    made = std::make_unique<Flume>(cfg);
  } catch (const cosim::InputError& e) {
    // name the key the solver's check is about: a fixed step above a limit, the wave, or the case
    const std::string m = e.what();
    if (m.rfind("fixed dt", 0) == 0) c.fail("flume.time.dt", m);
    if (m.rfind("flume.wave: ", 0) == 0) c.fail("flume.wave.height", m.substr(12));
    if (m.rfind("flume.caisson: ", 0) == 0) c.fail("flume.caisson.polygon", m.substr(15));
    if (m.rfind("flume.porous[", 0) == 0) {
      const std::size_t close = m.find(']');
      c.fail(m.substr(0, close + 1) + ".polygon", m.substr(close + 2));
    }
    throw cosim::InputError(c.file() + ": " + m);
  }
  Flume& fl = *made;
  if (drawn) {
    const auto& cog = fl.caisson()->cog();
    const auto& d = cfg.caisson.settled;
    if (std::hypot((*drawn)[0] - cog[0], (*drawn)[1] - cog[1]) > 1e-6)
      c.fail("dem.particles.file",
             fmt::format("{}: its caisson was drawn with the centre of gravity at ({:.6g}, {:.6g}) m, the flume's "
                         "caisson ({}) has it at ({:.6g}, {:.6g}) m: pack the mound of this case again (dem pack)",
                         c.text("dem.particles.file"), (*drawn)[0], (*drawn)[1], c.where("flume.caisson.polygon"),
                         cog[0], cog[1]));
    log(
        fmt::format("the DEM's caisson starts settled on its mound ({}): {:+.3g} mm, {:+.3g} mm, {:+.3g} mrad from "
                    "the drawn pose; the flume keeps the outline as drawn and counts the displacement from it",
                    c.text("dem.particles.file"), 1e3 * d[0], 1e3 * d[1], 1e3 * d[2]));
  }
  const Grid& g = fl.grid();
  const double t_end = c.real("run.end_time");
  long open_cells = 0, cut_cells = 0, porous_cells = 0;
  for (std::size_t c = 0; c < fl.apertures().Vc.size(); ++c) {
    const double v = fl.apertures().Vc[c];
    const bool porous = fl.porous() && fl.porous()->cell_porosity()[c] < 1;
    open_cells += v > 0;
    porous_cells += v > 0 && porous;
    cut_cells += v > 0 && v < 1 && !porous;
  }
  const std::string porous_text = fl.porous() ? fmt::format(", {} porous", porous_cells) : std::string();
  log(fmt::format("grid {} x {} = {} cells ({} partial{}, {} solid), dx {:.4g}..{:.4g} m, dy {:.4g}..{:.4g} m", g.nx,
                  g.ny, g.cells(), cut_cells, porous_text, g.cells() - open_cells,
                  *std::min_element(g.dx.begin(), g.dx.end()), *std::max_element(g.dx.begin(), g.dx.end()),
                  *std::min_element(g.dy.begin(), g.dy.end()), *std::max_element(g.dy.begin(), g.dy.end())));
  // A jump in spacing where two blocks meet reflects waves: a warning (printed even with --quiet).
  for (const char* axis : {"x", "y"}) {
    const auto& b = axis[0] == 'x' ? cfg.grid.x : cfg.grid.y;
    for (const Jump& j : axis_jumps(b, cfg.grid.refine, cfg.grid.max_ratio))
      cosim::log_line(kProgram, false,
                      fmt::format("warning: flume.grid.{}: the spacing jumps from {:.4g} to {:.4g} m (ratio {:.3g}) "
                                  "at {} = {:g} m, where block {} meets block {}; above flume.grid.max_ratio = {:g}: "
                                  "a graded block [{}0, {}1, d{}0, d{}1] between them joins them smoothly",
                                  axis, j.left, j.right, j.ratio, axis, j.x, j.block, j.block + 1, cfg.grid.max_ratio,
                                  axis, axis, axis, axis));
  }
  const auto lim = fl.stability_limits();
  std::string lims;
  for (std::size_t k = 0; k < lim.size(); ++k) lims += fmt::format("{} {:.3g} s; ", fl.limit_names()[k], lim[k]);
  log(fmt::format("water volume {:.6g} m^2 per m; dt limits at rest: {}threads {} on CPU {}; pressure solver {}",
                  fl.water_volume(), lims, thread_count(), cosim::cpu_list(cosim::allowed_cpus()),
                  cfg.numerics.poisson_solver));
  for (int k = 0; k < 4; ++k)
    if (fl.side(Side(k)).has_net_flux()) log(fl.side(Side(k)).describe());
  if (!fl.wave_source_text().empty()) log(fl.wave_source_text());
  log(fl.constructed_text());

  std::vector<double> probe_x;
  for (std::size_t k = 0; k < c.count("flume.probe"); ++k) probe_x.push_back(c.item("flume.probe", k).real("x"));
  const double still = c.has("flume.still_level") ? c.real("flume.still_level")
                       : cfg.water_init.has_level ? cfg.water_init.level
                                                  : 0.0;
  const std::filesystem::path out = o.out;
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  Output output(o.out, c, fl, probe_x, still, resume ? &keep : nullptr);

  const double dt_fields = c.real("flume.output.fields_interval");
  const double dt_probes = c.real("flume.output.probe_interval");
  const double dt_iface = c.real("flume.output.interface_interval");
  // The small-displacement check: the caisson keeps its cells, so its displacement is to stay a
  // fraction of the smallest cell beside it.
  // (a re-cut builds a new Caisson: `cs` is read before the loop only, fl.caisson() in it)
  const Caisson* cs = fl.caisson();
  double cell_min = 0;
  bool displacement_warned = false;
  if (cs) {
    cell_min = INFINITY;
    for (const Panel& q : cs->panels()) cell_min = std::min(cell_min, 2 * q.delta);
    log(
        fmt::format("caisson: {} panels ({} front, {} bottom, {} back, {} top), centre of gravity ({:g}, {:g}) m, "
                    "motion {}",
                    cs->panels().size(),
                    std::count_if(cs->panels().begin(), cs->panels().end(), [](const Panel& q) { return q.nx < 0; }),
                    std::count_if(cs->panels().begin(), cs->panels().end(), [](const Panel& q) { return q.ny < 0; }),
                    std::count_if(cs->panels().begin(), cs->panels().end(), [](const Panel& q) { return q.nx > 0; }),
                    std::count_if(cs->panels().begin(), cs->panels().end(), [](const Panel& q) { return q.ny > 0; }),
                    cs->cog()[0], cs->cog()[1], cfg.caisson.motion));
  }
  auto check_displacement = [&] {
    const Caisson* now = fl.caisson();
    if (!now || !now->moves() || displacement_warned || cfg.caisson.motion == "coupled") return;
    const auto d = now->displacement(fl.time());
    if (cfg.caisson.recut) {
      const std::string m = rotation_warning(fl.time(), d[2], *fl.caisson(), cfg.caisson, cell_min);
      if (m.empty()) return;
      if (cfg.caisson.stop_on_displacement) throw cosim::RunError(m + " (flume.caisson.stop_on_displacement)");
      cosim::log_line(kProgram, false, "warning: " + m + "; warned once");
      displacement_warned = true;
      return;
    }
    const double moved = std::hypot(d[0], d[1]), limit = cfg.caisson.max_displacement * cell_min;
    if (moved <= limit) return;
    const std::string m = fmt::format(
        "t = {:.6g} s: the caisson has moved {:.4g} m ({:.3g} of the smallest cell beside it, {:.4g} m), past "
        "flume.caisson.max_displacement = {:g}: the flume keeps it in its cells (small displacements), so its walls "
        "are "
        "{:.4g} m from where they would be",
        fl.time(), moved, moved / cell_min, cell_min, cfg.caisson.max_displacement, moved);
    if (cfg.caisson.stop_on_displacement) throw cosim::RunError(m + " (flume.caisson.stop_on_displacement)");
    cosim::log_line(kProgram, false, "warning: " + m + "; warned once");
    displacement_warned = true;
  };
  const double eps = 1e-9 * std::max(1.0, t_end);
  auto due = [&](double next) { return fl.time() >= next - eps; };

  double V0 = fl.water_volume();
  const double cpu0 = cpu_seconds();
  cosim::Progress progress(kProgram, t_end, o.quiet);
  double poisson_s = 0, check_seconds = 0;
  // a continued run: the wall and CPU seconds of the run up to its checkpoint (the summary is of the
  // whole run, as its step counts are)
  double wall_before = 0, cpu_before = 0;
  long checks = 0;
  // What the loop counts per step: a repeated coupling window restores it with the flume.
  struct Tally {
    long steps = 0, max_iter = 0, floor_solves = 0;
    double clipped = 0, next_fields = 0, next_probes = 0, next_iface = 0;
    std::vector<long> limit_count;
  } tally, saved_tally;
  long& steps = tally.steps;
  long& max_iter = tally.max_iter;
  long& floor_solves = tally.floor_solves;
  double& clipped = tally.clipped;
  double& next_fields = tally.next_fields;
  double& next_probes = tally.next_probes;
  double& next_iface = tally.next_iface;
  // COSIM_POISON_STEP=N puts a NaN into u after step N: how the tests reach the guards.
  const char* poison = std::getenv("COSIM_POISON_STEP");
  const long poison_step = poison ? std::atol(poison) : -1;
  std::vector<long>& limit_count = tally.limit_count;
  limit_count.assign(fl.limit_names().size(), 0);
  // What a checkpoint holds beside the flume's state: the loop's counters and clocks, the output's rows.
  auto run_state = [&](cosim::Archive& a) {
    fl.checkpoint(a);
    output.checkpoint(a);
    auto in = a.scope("run");
    a.io("steps", steps), a.io("max_iterations", max_iter), a.io("floor_solves", floor_solves);
    a.io("clipped", clipped), a.io("next_fields", next_fields), a.io("next_probes", next_probes);
    a.io("next_interface", next_iface), a.io("limit_count", limit_count), a.io("initial_volume", V0);
    a.io("poisson_seconds", poisson_s), a.io("check_seconds", check_seconds), a.io("checks", checks);
    if (a.writing() || a.has("wall_seconds")) {  // not in checkpoints written before
      double wall = wall_before + progress.wall_seconds(), cpu = cpu_before + cpu_seconds() - cpu0;
      a.io("wall_seconds", wall), a.io("cpu_seconds", cpu);
      if (!a.writing()) wall_before = wall, cpu_before = cpu;
    }
  };
  // ---- the time loop: step (limit dt, advect VOF, update properties, predict, project, correct), output
  if (resume) {
    run_state(*resume);  // the rows up to the checkpoint are in the file already
    if (limit_count.size() != fl.limit_names().size())
      throw cosim::InputError(o.restart + ": run/limit_count is not of this case's dt limits");
  } else {
    output.snapshot(fl);
    output.finish(fl);  // the grid and the first snapshot are on disk before the first step
    next_fields = dt_fields;
    output.probes(fl);
    next_probes = dt_probes;
    if (!coupled) output.interface(fl);  // coupled: one /interface row per window (run_windows)
    next_iface = dt_iface;
  }
  // One step towards `until` (the run's end, or a coupling window's end), cut at output times.
  auto one_step = [&](double until) {
    cosim::check_interrupt();  // Ctrl-C / SIGTERM: unwind, so flume.h5 is flushed
    // Coupled, the steps end at the window's end only: a sliver step cut at an output time would
    // put the moving walls' sources (rate / dt) into the pressure as a spike; the rows are then
    // written at the first step at or past their time (windows are short).
    double stop = until;
    if (!coupled) {
      stop = std::min(stop, next_fields);
      if (dt_probes > 0) stop = std::min(stop, next_probes);
      if (cs && dt_iface > 0) stop = std::min(stop, next_iface);
    }
    fl.stop_at(stop);
    const int recuts = fl.recut_count();
    fl.step();
    if (fl.recut_count() != recuts) log(recut_text(fl));
    const StepLog& s = fl.last();
    ++steps;
    poisson_s += s.poisson_seconds;
    max_iter = std::max<long>(max_iter, s.poisson_iterations);
    ++limit_count[std::size_t(s.limit)];
    clipped += s.vof_clipped;
    if (s.step == poison_step) fl.fields().u[fl.fields().u.size() / 2] = std::nan("");  // the guards' test
    if (s.poisson_at_floor && floor_solves++ == 0)
      log(
          fmt::format("t = {:.6g} s, step {}: the pressure solve stopped at the round-off floor, relative residual "
                      "{:.3g} (flume.solver.tolerance {:.3g}, floor {:.3g} of doubles on this grid): accepted; a "
                      "count is given at the end",
                      s.t, s.step, s.poisson_residual, cfg.numerics.poisson_tol, s.poisson_floor));
    output.diagnostics(fl);
    if (dt_probes == 0 || due(next_probes)) {
      output.probes(fl);
      while (dt_probes > 0 && due(next_probes)) next_probes += dt_probes;
    }
    if (cs && !coupled && (dt_iface == 0 || due(next_iface))) {
      output.interface(fl);
      while (dt_iface > 0 && due(next_iface)) next_iface += dt_iface;
    }
    check_displacement();
    if (due(next_fields) || fl.time() >= t_end - eps) {
      // Nothing non-finite reaches the file: every snapshot is checked first (the step checks
      // the volume and the pressure residual, which any NaN in the state reaches within a step).
      const auto c0 = std::chrono::steady_clock::now();
      const bool finite = fl.state_is_finite();
      check_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
      ++checks;
      if (!finite)
        throw cosim::RunError(fmt::format("t = {:.6g} s, step {}: the state is not finite: {}", fl.time(), s.step,
                                          fl.first_non_finite()));
      output.snapshot(fl);
      while (due(next_fields)) next_fields += dt_fields;
    }
    progress.update(fl.time(), fmt::format("dt {:.3g} s  Co {:.2f}  CG {}", s.dt, s.max_courant, s.poisson_iterations));
  };
  auto save = [&] {
    fl.save_state();
    saved_tally = tally;
  };
  auto restore = [&] {
    fl.restore_state();
    tally = saved_tally;
  };
  if (coupled)
    run_windows(o.attach, c, fl, output, one_step, eps, log, save, restore, run_state, resume.get(),
                (std::filesystem::path(o.out).parent_path() / "checkpoints").string());
  else
    while (fl.time() < t_end - eps) one_step(t_end);
  // ----
  const double wall = wall_before + progress.wall_seconds(), cpu = cpu_before + cpu_seconds() - cpu0;
  progress.finish(fl.time());
  const double updates = double(steps) * g.cells();
  output.summary("steps", double(steps));
  output.summary("cells", double(g.cells()));
  output.summary("wall_seconds", wall);
  output.summary("cpu_seconds", cpu);
  output.summary("poisson_seconds_total", poisson_s);
  output.summary("threads", double(thread_count()));
  output.summary("poisson_floor_solves", double(floor_solves));
  output.summary("state_check_seconds", check_seconds);
  if (cs) output.summary("recuts", double(fl.recut_count()));
  output.finish(fl);
  std::string lim_text;
  for (std::size_t k = 0; k < limit_count.size(); ++k)
    if (limit_count[k]) lim_text += fmt::format(" {} {},", fl.limit_names()[k], limit_count[k]);
  log(
      fmt::format("{} steps, wall {:.3f} s, CPU {:.3f} s, {:.3f} us per cell-update (CPU), pressure solve {:.0f} % "
                  "of wall (max {} CG iterations{}), volume change {:.2e} (relative); dt set by:{}; state checks "
                  "{:.3g} s ({} snapshots)",
                  steps, wall, cpu, updates > 0 ? 1e6 * cpu / updates : 0.0, wall > 0 ? 100 * poisson_s / wall : 0.0,
                  max_iter, floor_solves ? fmt::format(", {} stopped at the round-off floor", floor_solves) : "",
                  (fl.water_volume() - V0) / V0, lim_text, check_seconds, checks));
  // the volume budget: what is in the flume = what was there + what came in through the sides + the clip
  const double change = fl.water_volume() - V0, inflow = fl.inflow_total(), source = fl.source_total();
  const double divergence = fl.divergence_total(), recut = fl.recut_total();
  const double residual = (change - inflow - source - divergence - clipped - recut) / V0;
  log(fmt::format(
      "volume budget: change {:.6g} m^2 = inflow through the sides {:.6g} + sources {:.6g}{}{} + clipped "
      "{:.3g}, residual {:.2e} of the volume",
      change, inflow, source,
      source != 0 ? fmt::format(" + the solve's residual divergence {:.3g}", divergence) : std::string(),
      fl.recut_count() ? fmt::format(" + {} re-cuts of the caisson {:.6g}", fl.recut_count(), recut) : std::string(),
      clipped, residual));
  output.summary("volume_budget_residual", residual);
  return cosim::kExitOk;
}

}  // namespace flume
