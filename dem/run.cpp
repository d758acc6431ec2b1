// `dem run CASE`: read the case, check the time step against the critical step, run the time
// loop and write dem.h5 (DESIGN.md section 4) with its XDMF sidecar.
#include "run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>

#include "case_scene.hpp"
#include "cosim/case.hpp"
#include "cosim/checkpoint.hpp"
#include "cosim/cli.hpp"
#include "cosim/cpus.hpp"
#include "cosim/errors.hpp"
#include "cosim/h5.hpp"
#include "cosim/xdmf.hpp"
#include "coupler/case_settings.hpp"
#include "pack.hpp"
#include "replay.hpp"
#include "simulation.hpp"
#include "stability.hpp"
#include "start_overlap.hpp"

namespace dem {

namespace {

constexpr const char* kProgram = "dem";
/// Steps between two checks of the state for NaN and Inf when no row is written (rows are checked).
constexpr long kFiniteCheckEvery = 1000;

/// The numbers an engineer checks before trusting a run; refuses or limits dt (dem.dt_policy).
/// Returns the largest step allowed (dem.dt_safety x the critical step; infinite without contacts).
double check_time_step(const cosim::Case& c, CaseScene& cs, bool quiet) {
  Scene& s = cs.scene;
  const StabilityReport rep = stability_report(s);
  auto log = [&](const std::string& m) { cosim::log_line(kProgram, quiet, m); };
  log(fmt::format(
      "{} particles ({} superquadrics, {} fixed, {} in {} bodies), {} wall segments, {} materials, thickness {} m",
      s.particles.size(), s.particles.shapes.size(),
      std::count_if(s.particles.flags.begin(), s.particles.flags.end(), [](std::uint8_t f) { return f & kFixed; }),
      std::count_if(s.particles.body.begin(), s.particles.body.end(), [](int b) { return b >= 0; }), s.bodies.size(),
      s.walls.size(), s.materials.size(), s.settings.thickness));
  log(fmt::format("threads {} on CPU {}", s.settings.threads, cosim::cpu_list(cosim::allowed_cpus())));
  log(contact_kernels_text(s.particles));
  for (const PairStability& p : rep.pairs) {
    const PairLaw& L = s.laws(p.a, p.b);
    log(
        fmt::format("pair {:<18} k_n {:.3g} k_s {:.3g} c_n {:.3g} c_s {:.3g} mu {:.2g} {}: m_eff {:.4g} kg, "
                    "zeta_n {:.3f}, t_c {:.4g} s, e {:.4f}, dt_crit normal {:.3g} s, tangential {:.3g} s",
                    p.label, L.k_n, L.k_s, L.c_n, L.c_s, L.friction, to_string(L.divider), p.m_n, p.zeta_n, p.t_contact,
                    p.restitution, p.dt_n, p.dt_s));
  }
  if (rep.limiting < 0) return std::numeric_limits<double>::infinity();
  const double dt = s.settings.dt, allowed = cs.dt_safety * rep.dt_crit;
  const std::string which = rep.pairs[static_cast<std::size_t>(rep.limiting)].label;
  log(fmt::format("critical dt {:.4g} s ({}), dem.dt {:.4g} s = {:.3f} of it (dem.dt_safety {:.3g})", rep.dt_crit,
                  which, dt, dt / rep.dt_crit, cs.dt_safety));
  if (dt <= allowed) return allowed;
  if (cs.dt_policy == "refuse")
    c.fail("dem.dt", fmt::format("above {} x the critical step {:.4g} s of the {} contact, i.e. {:.4g} s "
                                 "(set dem.dt_policy = \"limit\" to use that)",
                                 cs.dt_safety, rep.dt_crit, which, allowed));
  s.settings.dt = allowed;
  cosim::log_line(kProgram, false,
                  fmt::format("warning: dem.dt limited to {:.4g} s (dem.dt_policy = \"limit\")", allowed));
  return allowed;
}

std::string particle_name(const Scene& s, int i) {
  const Particles& p = s.particles;
  const std::size_t k = std::size_t(i);
  const std::string what = p.body[k] >= 0    ? fmt::format("member of body '{}'", s.bodies.name[std::size_t(p.body[k])])
                           : k < s.restarted ? std::string("restarted")
                                             : std::string("disc");
  if (p.shapes.is_sq(k)) {
    const auto q = static_cast<std::size_t>(p.shapes.of_particle[k]);
    return fmt::format("particle {} (superquadric a {:.4g} m, b {:.4g} m, n {:.3g} at x {:.6g}, y {:.6g})", i,
                       p.shapes.a[q], p.shapes.b[q], p.shapes.n[q], p.x[k], p.y[k]);
  }
  return fmt::format("particle {} ({}, d {:.4g} m at x {:.6g}, y {:.6g})", i, what, 2 * p.radius[k], p.x[k], p.y[k]);
}

/// Refuse overlaps at the start above dem.initial_overlap_limit (start_overlap.hpp); log the largest.
void check_start_overlaps(const cosim::Case& c, const CaseScene& cs, bool quiet) {
  const Scene& s = cs.scene;
  const std::vector<StartOverlap> all = start_overlaps(s, 0.0, s.restarted);
  if (all.empty()) return;
  const StartOverlap& w = all.front();
  auto other = [&](const StartOverlap& o) {
    return o.j >= 0 ? particle_name(s, o.j) : fmt::format("wall segment {}", o.wall);
  };
  const double limit = cs.initial_overlap_limit;
  if (w.ratio <= limit) {
    cosim::log_line(kProgram, quiet,
                    fmt::format("largest overlap at the start {:.3g} % of the smaller diameter ({} and {})",
                                100 * w.ratio, particle_name(s, w.i), other(w)));
    return;
  }
  const auto above = std::count_if(all.begin(), all.end(), [&](const StartOverlap& o) { return o.ratio > limit; });
  c.fail(
      "dem.initial_overlap_limit",
      fmt::format("{} and {} overlap by {:.4g} m = {:.1f} % of the smaller diameter at the start ({} contact{} "
                  "above the limit of {:.3g} %): move them apart, or raise dem.initial_overlap_limit",
                  particle_name(s, w.i), other(w), w.delta, 100 * w.ratio, above, above == 1 ? "" : "s", 100 * limit));
}

/// dem.h5 as DESIGN.md section 4: /caisson, /particles, /diagnostics.
class Output {
 public:
  /// `keep`: a restart's rows to keep of each series (nullptr: a new file).
  Output(const std::string& path, const cosim::Case& c, const Simulation& sim, int caisson,
         const cosim::h5::File::Rows* keep = nullptr)
      : file_(path, c.text_after_overrides(), c.real("output.flush_interval"), keep), sim_(sim), caisson_(caisson) {
    const Particles& p = sim.particles();
    n_ = p.size();
    std::vector<double> shape(3 * n_);
    std::vector<std::int64_t> body(n_), mat(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      shape[3 * i] = shape[3 * i + 1] = p.radius[i], shape[3 * i + 2] = 2.0;
      body[i] = p.body[i], mat[i] = p.material[i];
    }
    const SuperquadricShapes& S = p.shapes;  // a, b, n of the superquadrics
    for (std::size_t k = 0; k < S.size(); ++k) {
      const auto i = static_cast<std::size_t>(S.particle[k]);
      shape[3 * i] = S.a[k], shape[3 * i + 1] = S.b[k], shape[3 * i + 2] = S.n[k];
    }
    file_.write("/particles/shape", shape, {n_, 3}, "m");
    file_.write("/particles/body", body);
    file_.write("/particles/material", mat);
    std::string names;
    for (const Material& m : sim.scene().materials) names += (names.empty() ? "" : ",") + m.name;
    file_.attribute("/particles", "materials", names);
    snapshots_ = &file_.series("/particles", {{"state", {n_, 3}, cosim::h5::ColumnType::Real, "m, m, rad"}});
    diagnostics_ = &file_.series("/diagnostics", {{"kinetic_energy", {}, cosim::h5::ColumnType::Real, "J"},
                                                  {"contacts", {}, cosim::h5::ColumnType::Real, "-"},
                                                  {"max_overlap", {}, cosim::h5::ColumnType::Real, "-"}});
    if (caisson_ >= 0) {
      const Bodies& b = sim.bodies();
      x0_ = b.x[caisson_], y0_ = b.y[caisson_], th0_ = b.theta[caisson_];
      caisson_series_ = &file_.series("/caisson", {{"position", {3}, cosim::h5::ColumnType::Real, "m, m, rad"},
                                                   {"velocity", {3}, cosim::h5::ColumnType::Real, "m/s, m/s, rad/s"},
                                                   {"force", {3}, cosim::h5::ColumnType::Real, "N, N, N m"}});
    }
    state_.resize(3 * n_);
  }

  void snapshot() {
    const Particles& p = sim_.particles();
    for (std::size_t i = 0; i < n_; ++i)
      state_[3 * i] = p.x[i], state_[3 * i + 1] = p.y[i], state_[3 * i + 2] = p.theta[i];
    snapshots_->append(sim_.time(), {state_});
    times_.push_back(sim_.time());
  }

  void series(double max_overlap) {
    const double ke = sim_.kinetic_energy(), contacts = static_cast<double>(sim_.contacts().contacts);
    diagnostics_->append(sim_.time(), {std::span<const double>(&ke, 1), std::span<const double>(&contacts, 1),
                                       std::span<const double>(&max_overlap, 1)});
    if (caisson_ < 0) return;
    const Bodies& b = sim_.bodies();
    const std::size_t k = static_cast<std::size_t>(caisson_);
    const double pos[3] = {b.x[k] - x0_, b.y[k] - y0_, b.theta[k] - th0_};
    const double vel[3] = {b.vx[k], b.vy[k], b.omega[k]};
    const double f[3] = {b.ext_fx[k], b.ext_fy[k], b.ext_m[k]};
    caisson_series_->append(sim_.time(), {pos, vel, f});
  }

  void flush_if_due() { file_.maybe_flush(); }
  /// A checkpoint: the rows of every series (flushed first, so the file holds them) and the
  /// snapshot times of the sidecar.
  void checkpoint(cosim::Archive& a) {
    a.output(file_);
    a.io("output/snapshot_times", times_);
  }

  /// What `dem pack` measured, as attributes of /pack.
  void pack_notes(const PackResult& r) {
    const double zero = 0;
    file_.write("/pack/porosity", std::span<const double>(&r.porosity, 1), {}, "-");
    file_.attribute("/pack", "stones", double(r.stones));
    file_.attribute("/pack", "generated", double(r.generated));
    file_.attribute("/pack", "fixed", double(r.fixed));
    file_.attribute("/pack", "energy_per_stone", r.energy_per_stone);
    file_.attribute("/pack", "rest_threshold", r.rest_threshold);
    file_.attribute("/pack", "deposit_time", r.deposit_time);
    file_.attribute("/pack", "settle_time", r.settle_time);
    file_.attribute("/pack", "highest_above_profile", r.highest_above);
    file_.attribute("/pack", "at_rest", r.at_rest ? 1.0 : zero);
    if (r.caisson < 0) return;
    file_.write("/pack/caisson_y0", std::span<const double>(&r.caisson_y0, 1), {}, "m");
    file_.write("/pack/caisson_trace", r.caisson_trace, {r.caisson_trace.size() / 7, 7},
                "s, m, m, rad, m/s, m/s, rad/s");
    // the centre of gravity as the case draws it and as settled (x, y, theta): the flume reads it
    const Bodies& b = sim_.bodies();
    const auto k = std::size_t(r.caisson);
    const std::vector<double> pose{r.caisson_drawn[0], r.caisson_drawn[1], r.caisson_drawn[2], b.x[k], b.y[k],
                                   b.theta[k]};
    file_.write("/pack/caisson_pose", pose, {2, 3}, "m, m, rad");
    file_.write("/pack/caisson_speed", std::span<const double>(&r.caisson_speed, 1), {}, "m/s");
    file_.attribute("/pack", "caisson_energy", r.caisson_energy);
    file_.attribute("/pack", "caisson_at_rest", r.caisson_at_rest ? 1.0 : zero);
  }

  /// What a restart needs, for the last state: /restart/time, velocity (N, 3) vx, vy, omega
  /// (half-step), flags (N: 1 fixed, 2 rotation locked), bodies (nb, 6) x, y, theta, vx, vy,
  /// omega, and the tangential springs of the contact lists: contacts (nc, 3) i, j, e_s and
  /// wall_contacts (nw, 3) i, wall segment, e_s.
  void restart_state() {
    const Particles& p = sim_.particles();
    std::vector<double> v(3 * n_);
    std::vector<std::int64_t> flags(n_);
    for (std::size_t i = 0; i < n_; ++i)
      v[3 * i] = p.vx[i], v[3 * i + 1] = p.vy[i], v[3 * i + 2] = p.omega[i], flags[i] = p.flags[i];
    const double t = sim_.time();
    file_.write("/restart/time", std::span<const double>(&t, 1), {}, "s");
    file_.write("/restart/velocity", v, {n_, 3}, "m/s, m/s, rad/s");
    file_.write("/restart/flags", flags);
    const Bodies& b = sim_.bodies();
    std::vector<double> bs;
    for (std::size_t k = 0; k < b.size(); ++k)
      bs.insert(bs.end(), {b.x[k], b.y[k], b.theta[k], b.vx[k], b.vy[k], b.omega[k]});
    file_.write("/restart/bodies", bs, {b.size(), 6});
    // the springs of every list (disc-disc, superquadric-superquadric and -disc; walls), as rows
    auto springs = [&](std::vector<double>& rows, const auto& list, const std::vector<int>& other) {
      for (std::size_t k = 0; k < list.size(); ++k)
        if (list.e_s[k] != 0.0) rows.insert(rows.end(), {double(list.i[k]), double(other[k]), list.e_s[k]});
    };
    const NeighborList& nl = sim_.neighbors();
    std::vector<double> pairs, wall_pairs;
    springs(pairs, nl.discs, nl.discs.j), springs(pairs, nl.sq_sq, nl.sq_sq.j),
        springs(pairs, nl.sq_disc, nl.sq_disc.j);
    springs(wall_pairs, nl.walls, nl.walls.w), springs(wall_pairs, nl.sq_walls, nl.sq_walls.w);
    file_.write("/restart/contacts", pairs, {pairs.size() / 3, 3});
    std::vector<double> walls;
    for (const Segment& g : sim_.scene().walls) walls.insert(walls.end(), {g.x0, g.y0, g.x1, g.y1});
    file_.write("/restart/walls", walls, {sim_.scene().walls.size(), 4}, "m");
    file_.write("/restart/wall_contacts", wall_pairs, {wall_pairs.size() / 3, 3});
  }

  /// Write the restart state, flush, and write the XDMF sidecar (dem.h5 -> dem.xmf).
  void close(bool with_restart = true) {
    if (with_restart) restart_state();
    file_.flush();
    std::filesystem::path xmf(file_.path());
    xmf.replace_extension(".xmf");
    cosim::xdmf::write_particles(xmf.string(), std::filesystem::path(file_.path()).filename().string(), n_, times_);
  }

 private:
  cosim::h5::File file_;
  const Simulation& sim_;
  int caisson_;
  std::size_t n_ = 0;
  double x0_ = 0, y0_ = 0, th0_ = 0;
  cosim::h5::Series* snapshots_ = nullptr;
  cosim::h5::Series* diagnostics_ = nullptr;
  cosim::h5::Series* caisson_series_ = nullptr;
  std::vector<double> state_, times_;

 public:
  /// A coupling window that may be repeated: its rows are held (hold), dropped when it is
  /// repeated (take_back), written when it is accepted (release).
  cosim::h5::HeldRows window_rows{file_, times_};
};

/// Rows are due every `interval` seconds of simulated time (0: every step), whatever the step.
struct RowClock {
  double interval, next;
  explicit RowClock(double i) : interval(i), next(i) {}
  bool due(double t, double dt) {
    if (interval <= 0) return true;
    if (t + 0.5 * dt < next) return false;
    while (next <= t + 0.5 * dt) next += interval;
    return true;
  }
};

/// How the run steps and what pressure the caisson's panels carry in each step: dem.dt steps and
/// no panels; or a record (--replay), linear in time, or window by window with its sub-steps.
class StepPlan {
 public:
  StepPlan(double end, double dt) : end_(end), dt_(dt) { steps_ = std::lround(std::ceil(end / dt - 1e-9)); }

  /// Replay `rec` into the panels of the caisson; refuses (c.fail) a record that does not cover
  /// [0, end] unless dem.replay.outside = "hold".
  void replay(const cosim::Case& c, InterfaceRecord rec, double allowed_dt, bool quiet) {
    const bool hold = c.text("dem.replay.outside") == "hold";
    rec_ = std::move(rec);
    const double first = rec_.windows() ? rec_.window_end.front() - rec_.window_dt.front() : rec_.time.front();
    const double last = rec_.windows() ? rec_.window_end.back() : rec_.time.back();
    const double tol = 1e-9 * std::max(1.0, end_);
    if (!hold && (first > tol || last < end_ - tol))
      c.fail("dem.replay.outside",
             fmt::format("the run spans 0 .. {} s (run.end_time) and the record of {} {} .. {} s: shorten the run, or "
                         "set dem.replay.outside = \"hold\" to hold its first and last pressures",
                         end_, rec_.file, first, last));
    if (!rec_.windows()) {
      cosim::log_line(kProgram, quiet,
                      fmt::format("replay {}: {} panels, {} rows from {:.6g} to {:.6g} s, linear in time{}", rec_.file,
                                  rec_.panel_count(), rec_.time.size(), first, last, hold ? ", held outside" : ""));
      interpolated_ = true;
      return;
    }
    // the windows inside [0, end], the one that holds `end`, then held steps of dem.dt beyond the record
    steps_ = 0;
    double t = 0, largest = 0;
    for (std::size_t k = 0; k < rec_.window_end.size() && t < end_ - tol; ++k) {
      const double h = rec_.window_dt[k] / double(rec_.substeps[k]);
      const long n = std::min(rec_.substeps[k], std::lround(std::ceil((end_ - t) / h - 1e-9)));
      steps_ += n, t = rec_.window_end[k], largest = std::max(largest, h), used_ = k + 1;
    }
    if (t < end_ - tol) steps_ += std::lround(std::ceil((end_ - t) / dt_ - 1e-9));
    if (largest > allowed_dt * (1 + 1e-12))
      throw cosim::InputError(fmt::format(
          "dem run --replay {}: a recorded sub-step of {:.4g} s is above dem.dt_safety x the critical step of this "
          "case, {:.4g} s: the record is not of this case's contact law, or the coupled run was unstable",
          rec_.file, largest, allowed_dt));
    cosim::log_line(kProgram, quiet,
                    fmt::format("replay {}: {} panels, {} coupling windows to {:.6g} s with their sub-steps (largest "
                                "{:.4g} s, dem.dt {:.4g} s), the pressure held over each window{}",
                                rec_.file, rec_.panel_count(), used_, last, largest, dt_,
                                t < end_ - tol ? fmt::format(", the last held to {} s", end_) : std::string()));
  }

  long steps() const { return steps_; }
  bool replaying() const { return !rec_.time.empty(); }

  /// Set the step and the panel pressures for the step that starts now.
  void before_step(Simulation& sim) {
    if (!replaying()) return;
    std::vector<double>& p = sim.panel_load().pressure;
    if (interpolated_) return interpolate_pressure(rec_, sim.time(), p);
    while (window_ < used_ && sub_ == rec_.substeps[window_]) ++window_, sub_ = 0;
    if (window_ >= used_) {  // beyond the record: hold the last row with dem.dt steps
      sim.set_dt(dt_);
      std::copy_n(rec_.row(rec_.time.size() - 1), p.size(), p.begin());
      return;
    }
    if (sub_ == 0) {
      sim.set_dt(rec_.window_dt[window_] / double(rec_.substeps[window_]));
      std::copy_n(rec_.row(window_), p.size(), p.begin());
    }
    ++sub_;
  }

 private:
  double end_, dt_;
  long steps_ = 0;
  InterfaceRecord rec_;
  bool interpolated_ = false;
  std::size_t window_ = 0, used_ = 0;
  long sub_ = 0;
};

/// Whether a history ever gives a force or a moment.
bool prescribes_force(const ForceHistory& h) {
  auto nonzero = [](const std::vector<double>& v) {
    return std::any_of(v.begin(), v.end(), [](double x) { return x != 0.0; });
  };
  return h.fx != 0 || h.fy != 0 || h.moment != 0 || nonzero(h.hx) || nonzero(h.hy) || nonzero(h.hm);
}

/// The case's caisson panels against the record's; refuses a mismatch saying what differs.
void check_panels(const CaseScene& cs, const InterfaceRecord& rec) {
  if (cs.caisson < 0)
    throw cosim::InputError("dem run --replay " + rec.file + ": the case has no [[dem.body]] with role = \"caisson\"");
  if (cs.panels.empty())
    throw cosim::InputError("dem run --replay " + rec.file +
                            ": the caisson is not a rectangle: give its outline in dem.panels.outline");
  const std::string diff = panel_mismatch(cs.panels, rec.panels, cs.panel_cell);
  if (!diff.empty())
    throw cosim::InputError(
        fmt::format("dem run --replay {}: its panels are not the case's caisson panels (from {}, "
                    "dem.panels.dx/dy, a cell {} m): {}",
                    rec.file, cs.panels_from, cs.panel_cell, diff));
}

/// The DEM's side of a coupled run (DESIGN.md section 2): check its own caisson panels against
/// the flume's (the handshake), then, window by window, hold the pressures it gets over
/// ceil(window / dem.dt) equal sub-steps that end at the window's end exactly, and hand back the
/// caisson's rigid state: each panel's velocity, x, y, theta, u, v, omega and the window's mean
/// acceleration. `after_step(k, dt, last)` is the run's per-step work (rows, checks). Implicit:
/// each window's first pass saves the window-start state (`save`: the simulation's and the run
/// loop's) and holds the rows; a repeated pass restores it (`restore`) and drops them; the next
/// window, or the run's end, accepts the last pass and writes them.
/// Checkpoints: every coupling.checkpoint_interval windows, at the start of the window after (when
/// the window before is accepted), `run_state(a)` and this loop's own state go to
/// RUN/checkpoints/dem-<window>.h5; a restart (`resume`) reads this loop's state from it.
template <class AfterStep, class Save, class Restore, class State>
void run_windows(const std::string& segment, const cosim::Case& c, const CaseScene& cs, Simulation& sim, Output& out,
                 AfterStep&& after_step, Save&& save, Restore&& restore, State&& run_state, cosim::Archive* resume,
                 const std::string& checkpoints, bool quiet) {
  const coupler::Endpoint::Settings settings = coupler::settings_from_case(c);
  coupler::Endpoint ep(segment, coupler::Side::Dem, 600.0);
  const double dem_dt = sim.dt(), end = c.real("run.end_time"), tol = 1e-9 * std::max(1.0, end);
  const auto k = std::size_t(cs.caisson);
  std::array<double, 3> start{sim.bodies().x[k], sim.bodies().y[k], sim.bodies().theta[k]};
  std::vector<double> own;
  for (const Panel& q : cs.panels) own.insert(own.end(), {q.x, q.y, q.nx, q.ny, q.length});
  long step = 0;
  // The flume's pressures of a window reflect the caisson's acceleration of the window before
  // (serial) or of the one before that (parallel): the accelerations handed over, newest first.
  std::array<std::array<double, 3>, 2> handed{};
  cosim::CheckpointClock checkpoint{static_cast<std::uint64_t>(c.integer("coupling.checkpoint_interval")), 0};
  auto loop_state = [&](cosim::Archive& a) {
    auto in = a.scope("windows");
    a.io("caisson_start", start), a.io("step", step), a.io("handed_newest", handed[0]);
    a.io("handed_before", handed[1]);
  };
  if (resume) {
    long w = 0;
    resume->io("window", w);
    checkpoint.last = std::uint64_t(w);
    loop_state(*resume);
  }
  const double x0 = start[0], y0 = start[1], theta0 = start[2];
  try {
    const auto theirs = ep.wait_panels();
    if (std::string m = ep.handshake(own, settings); !m.empty()) {
      std::vector<Panel> flume;
      for (std::size_t i = 0; i + 4 < theirs.size(); i += 5)
        flume.push_back({theirs[i], theirs[i + 1], theirs[i + 2], theirs[i + 3], theirs[i + 4]});
      const std::string diff = panel_mismatch(cs.panels, flume, cs.panel_cell, 5, "the flume");
      throw cosim::RunError("coupling handshake: " + m + (diff.empty() ? "" : " (" + diff + ")") +
                            "; the DEM's panels come from " + cs.panels_from);
    }
    cosim::log_line(kProgram, quiet,
                    fmt::format("coupled through {}: {} panels agree with the flume's; sub-steps of at most dem.dt "
                                "{:.4g} s",
                                segment, cs.panels.size(), dem_dt));
    PanelLoad& load = sim.panel_load();
    const std::vector<double>& am = c.reals("coupling.added_mass");
    const std::vector<double>& ow = c.reals("coupling.one_way_added_mass");
    if (am.size() != 3) c.fail("coupling.added_mass", "three values: x, y (kg), rotation (kg m^2)");
    if (ow.size() != 3) c.fail("coupling.one_way_added_mass", "three values: x, y (kg), rotation (kg m^2)");
    const bool two_way = settings.mode == 0, one_way_added = ow[0] > 0 || ow[1] > 0 || ow[2] > 0;
    if (two_way && one_way_added)
      c.fail("coupling.one_way_added_mass",
             "is for coupling.mode = \"one-way\" (two-way: the flume's pressures carry the added mass; "
             "coupling.added_mass is the explicit schemes' stabilisation)");
    Bodies& bw = sim.scene().bodies;
    if (two_way || one_way_added) {
      // two-way: the explicit schemes' added mass, with its lagged force (load.added); one-way: the
      // water's added mass as inertia alone (load.added stays 0: no lagged force). Without either
      // the flume's caisson stands still in one-way and the DEM's carries no added mass.
      const std::vector<double>& m = two_way ? am : ow;
      bw.added_mx.assign(bw.size(), 0.0), bw.added_my.assign(bw.size(), 0.0), bw.added_inertia.assign(bw.size(), 0.0);
      bw.added_mx[k] = m[0], bw.added_my[k] = m[1], bw.added_inertia[k] = m[2];
      if (two_way)
        load.added = {am[0], am[1], am[2]};
      else
        cosim::log_line(kProgram, quiet,
                        fmt::format("one-way: the caisson carries the water's added mass [{:g}, {:g}, {:g}] (kg, kg, "
                                    "kg m^2; coupling.one_way_added_mass) as inertia alone",
                                    ow[0], ow[1], ow[2]));
    }
    const bool implicit = settings.scheme == 2;
    long saved_step = 0;
    while (auto w = ep.next_window()) {
      if (checkpoint.due(w->seq, w->iteration)) {
        out.window_rows.release();  // the window before is accepted: its rows are the file's
        checkpoint.write(checkpoints, "dem", w->seq - 1, c.text_after_overrides(),
                         [&](cosim::Archive& a) { run_state(a), loop_state(a); });
      }
      if (implicit && w->iteration == 0) {
        out.window_rows.release();
        save();
        saved_step = step;
        out.window_rows.hold();
      } else if (implicit) {
        restore();
        step = saved_step;
        out.window_rows.take_back();
      }
      load.lagged_accel = handed[settings.scheme == 1 ? 0 : 1];
      if (implicit) {  // the flume's pressures of this pass carry the guess's acceleration
        const auto g = ep.caisson_in();
        load.lagged_accel = {g[6], g[7], g[8]};
      }
      const auto t0 = std::chrono::steady_clock::now();
      const auto p = ep.pressure_in();
      std::copy(p.begin(), p.end(), load.pressure.begin());
      const double window = w->t1 - w->t0;
      const long n = std::max(1L, std::lround(std::ceil(window / dem_dt - 1e-9)));
      sim.set_dt(window / double(n));
      const Bodies& b = sim.bodies();
      const double u0 = b.vx[k], v0 = b.vy[k], w0 = b.omega[k];
      for (long i = 0; i < n; ++i) {
        const double step_dt = sim.dt();
        sim.step();
        after_step(++step, step_dt, i == n - 1 && w->t1 >= end - tol);
        if (i % 64 == 63) ep.heartbeat();
      }
      // the caisson's rigid motion at the window's end: each panel's velocity u + omega x r
      const double c0 = std::cos(b.theta[k]), s0 = std::sin(b.theta[k]);
      const auto vel = ep.velocity_out();
      for (std::size_t i = 0; i < load.size(); ++i) {
        const double rx = c0 * load.dx[i] - s0 * load.dy[i], ry = s0 * load.dx[i] + c0 * load.dy[i];
        vel[2 * i] = b.vx[k] - b.omega[k] * ry, vel[2 * i + 1] = b.vy[k] + b.omega[k] * rx;
      }
      const auto st = ep.caisson_out();
      const double state[coupler::kCaissonValues] = {b.x[k] - x0,
                                                     b.y[k] - y0,
                                                     b.theta[k] - theta0,
                                                     b.vx[k],
                                                     b.vy[k],
                                                     b.omega[k],
                                                     (b.vx[k] - u0) / window,
                                                     (b.vy[k] - v0) / window,
                                                     (b.omega[k] - w0) / window};
      std::copy(std::begin(state), std::end(state), st.begin());
      handed[1] = handed[0], handed[0] = {state[6], state[7], state[8]};
      const double power = b.ext_fx[k] * b.vx[k] + b.ext_fy[k] * b.vy[k] + b.ext_m[k] * b.omega[k];  // F . v
      ep.finish_window(0.0, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                       static_cast<std::uint32_t>(n), power);
    }
    out.window_rows.release();  // the last window's last pass is accepted (or the run stopped in it)
    if (ep.state() != coupler::RunState::Finished)
      throw cosim::RunError(
          fmt::format("t = {:.6g} s: the coupler stopped the run (the other side failed, or a "
                      "signal); dem.h5 keeps what was computed",
                      sim.time()));
  } catch (const cosim::Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    if (ep.state() != coupler::RunState::Failed) ep.fail(e.what());
    throw;
  }
}

/// dem.panels.still_water: the hydrostatic pressure of [dem.water] on the caisson's panels, where it starts.
void still_water_load(const cosim::Case& c, const CaseScene& cs, Simulation& sim, bool quiet) {
  const Settings& st = sim.scene().settings;
  if (!std::isfinite(st.still_water_level))
    c.fail("dem.panels.still_water", "needs [dem.water] (the still-water level)");
  if (cs.caisson < 0) c.fail("dem.panels.still_water", "needs a [[dem.body]] with role = \"caisson\"");
  if (cs.body_panels.empty())
    c.fail("dem.panels.still_water", "the caisson is not a rectangle: give its outline in dem.panels.outline");
  PanelLoad& load = sim.panel_load();
  load = attach_panels(sim.bodies(), cs.caisson, cs.body_panels);
  still_water_pressure(load, sim.bodies(), st.still_water_level, st.water_density * std::hypot(st.gx, st.gy));
  double fx, fy, m;
  panel_force(load, sim.bodies(), st.thickness, fx, fy, m);
  cosim::log_line(kProgram, quiet,
                  fmt::format("still water at y {:.6g} m on the caisson's {} panels: Fx {:.6g} N, Fy {:.6g} N, M "
                              "{:.6g} N m (held)",
                              st.still_water_level, load.size(), fx, fy, m));
}

}  // namespace

int run_case(const cosim::RunOptions& o) {
  const cosim::Case c = cosim::load_case(o.case_file, o.overrides);
  cosim::h5::File::Rows keep;
  const std::unique_ptr<cosim::Archive> resume = cosim::open_restart(kProgram, o.restart, o.attach, keep);
  CaseScene cs = scene_from_case(c);
  for (const std::string& note : cs.notes) cosim::log_line(kProgram, o.quiet, note);
  const double allowed_dt = check_time_step(c, cs, o.quiet);
  check_start_overlaps(c, cs, o.quiet);
  const double end = c.real("run.end_time"), dt = cs.scene.settings.dt;
  StepPlan plan(end, dt);
  if (!o.replay.empty()) {
    if (c.has("dem.model_wave"))
      c.fail("dem.model_wave",
             "--replay " + o.replay + " gives the caisson its fluid force: leave out [dem.model_wave]");
    if (cs.caisson >= 0 && prescribes_force(cs.scene.bodies.forcing[std::size_t(cs.caisson)]))
      cosim::log_line(kProgram, false,
                      "warning: the case's prescribed force on the caisson (force, force_history or force_file) is "
                      "added to the replayed pressures");
    InterfaceRecord rec;
    try {
      rec = read_interface(o.replay);
    } catch (const cosim::InputError& e) {
      throw cosim::InputError(std::string("dem run --replay: ") + e.what());
    }
    check_panels(cs, rec);
    plan.replay(c, std::move(rec), allowed_dt, o.quiet);
  }
  const long steps = plan.steps();
  RowClock series_clock(c.real("dem.output.series_interval")), snapshot_clock(c.real("dem.output.snapshot_interval"));
  const double warn_at = cs.overlap_warning;

  Simulation sim(std::move(cs.scene));
  if (!o.attach.empty()) {
    if (cs.caisson < 0)
      c.fail("dem.body", "dem run --attach: a coupled run needs a [[dem.body]] with role = \"caisson\"");
    if (cs.panels.empty())
      c.fail("dem.panels.outline", "dem run --attach: the caisson is not a rectangle: give its outline");
    if (!o.replay.empty()) c.fail("dem", "dem run: --attach and --replay exclude each other");
  }
  // the panels attach where the caisson starts (a pack's settled pose); the flume's are as drawn
  if (plan.replaying() || !o.attach.empty())
    sim.panel_load() = attach_panels(sim.bodies(), cs.caisson, cs.body_panels);
  else if (c.flag("dem.panels.still_water"))
    still_water_load(c, cs, sim, o.quiet);
  if (const auto dir = std::filesystem::path(o.out).parent_path(); !dir.empty())
    std::filesystem::create_directories(dir);
  Output out(o.out, c, sim, cs.caisson, resume ? &keep : nullptr);
  cosim::Progress progress(kProgram, end, o.quiet);
  double worst = 0, worst_time = 0, worst_since_row = 0;
  bool warned = false, finite = true;
  double check_seconds = 0;
  long checks = 0;
  // What a checkpoint holds beside the simulation's state: the loop's watch and clocks, the output's rows.
  auto run_state = [&](cosim::Archive& a) {
    sim.checkpoint(a);
    out.checkpoint(a);
    auto in = a.scope("run");
    a.io("worst", worst), a.io("worst_time", worst_time), a.io("worst_since_row", worst_since_row);
    a.io("warned", warned), a.io("next_series", series_clock.next), a.io("next_snapshot", snapshot_clock.next);
    a.io("check_seconds", check_seconds), a.io("checks", checks);
  };
  if (resume) {
    run_state(*resume);  // the rows up to the checkpoint are in the file already
  } else {
    out.snapshot();
    out.series(0.0);
  }
  // A free stone that falls past every support (the walls' and the fixed particles' lowest
  // point, by 10 of its radii and at least 0.1 m) can never come back: the scene has no floor
  // where it left. It is parked there (fixed, at rest; flag kFallen), with a warning the first
  // time: left falling, it would run to y = -390 m in 11 s (the paper's case before its bed
  // reached the berm), make the kinetic energy meaningless and stretch the neighbour grid over
  // the whole fall, so that every stone shares a few huge cells (the DEM 3x slower).
  double floor_y = std::numeric_limits<double>::infinity();
  for (const Segment& w : sim.scene().walls) floor_y = std::min({floor_y, w.y0, w.y1});
  {
    const Particles& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.is_fixed(i) && p.body[i] < 0) floor_y = std::min(floor_y, p.y[i] - p.radius[i]);
  }
  bool fall_warned = false;
  auto park_fallen = [&] {
    if (!std::isfinite(floor_y)) return;  // no support at all: free flight is the scene
    Particles& p = sim.scene().particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.body[i] >= 0 || (p.flags[i] & kFixed)) continue;
      if (!(p.y[i] < floor_y - std::max(0.1, 10 * p.radius[i]))) continue;
      if (!fall_warned)
        cosim::log_line(
            kProgram, false,
            fmt::format("warning: t = {:.6g} s: particle {} (x {:.4g} m, y {:.4g} m, falling at {:.3g} m/s) "
                        "has fallen past every wall and fixed particle (the lowest at y = {:.4g} m): the "
                        "scene has no floor there; it is parked where it is (fixed, at rest), and so is "
                        "any other that falls; warned once, counted at the end",
                        sim.time(), i, p.x[i], p.y[i], -p.vy[i], floor_y));
      fall_warned = true;
      p.flags[i] |= kFixed | kFallen;
      p.inv_mass[i] = p.inv_inertia[i] = 0.0;
      p.vx[i] = p.vy[i] = p.omega[i] = 0.0;
    }
  };
  // After each step: overlap watch, the finite check, the rows that are due (and at the last step).
  auto after_step = [&](long k, double step_dt, bool last) {
    const double ov = sim.contacts().max_overlap_ratio;
    worst_since_row = std::max(worst_since_row, ov);
    if (ov > worst) worst = ov, worst_time = sim.time();
    if (ov > warn_at && !warned) {
      warned = true;
      cosim::log_line(kProgram, false,  // a warning is printed even with --quiet
                      fmt::format("warning: overlap {:.1f} % of the smaller diameter at t = {:.4g} s (above "
                                  "dem.overlap_warning = {:.0f} %): the contact springs are soft for this load",
                                  100 * ov, sim.time(), 100 * warn_at));
    }
    const bool series = series_clock.due(sim.time(), step_dt) || last;
    const bool snapshot = snapshot_clock.due(sim.time(), step_dt) || last;
    // Nothing non-finite reaches the file: the state is checked before every row is written
    // (and the kinetic energy, which overflows first, before a series row).
    bool state_finite = true;
    if (series || snapshot || k % kFiniteCheckEvery == 0) {
      const auto c0 = std::chrono::steady_clock::now();
      park_fallen();
      state_finite = sim.state_is_finite();
      check_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
      ++checks;
    }
    if (!state_finite) {
      finite = false;
      throw cosim::RunError(
          fmt::format("t = {:.6g} s, step {}: the state is not finite: {} (the file holds the "
                      "rows up to the last finite one)",
                      sim.time(), k, sim.first_non_finite()));
    }
    if (series && !std::isfinite(sim.kinetic_energy())) {
      finite = false;
      throw cosim::RunError(
          fmt::format("t = {:.6g} s, step {}: the kinetic energy overflows (speeds above 1e150 "
                      "m/s): a runaway (the file holds the rows up to the last finite one)",
                      sim.time(), k));
    }
    if (series) {
      out.series(worst_since_row);
      worst_since_row = 0;
    }
    if (snapshot) out.snapshot();
    out.flush_if_due();
    if (k % 64 == 0)
      progress.update(sim.time(), fmt::format("{} contacts, overlap {:.2f} %", sim.contacts().contacts, 100 * ov));
    cosim::check_interrupt();
  };
  // the run loop's own state, which a repeated coupling window takes back with the simulation
  Simulation::State saved;
  struct Watch {
    double worst, worst_time, worst_since_row;
    bool warned;
    RowClock series, snapshot;
  } saved_watch{0, 0, 0, false, series_clock, snapshot_clock};
  auto save = [&] {
    sim.save(saved);
    saved_watch = {worst, worst_time, worst_since_row, warned, series_clock, snapshot_clock};
  };
  auto restore = [&] {
    sim.restore(saved);
    worst = saved_watch.worst, worst_time = saved_watch.worst_time, worst_since_row = saved_watch.worst_since_row;
    series_clock = saved_watch.series, snapshot_clock = saved_watch.snapshot;  // a warning stays given
  };
  try {
    if (!o.attach.empty()) {
      run_windows(o.attach, c, cs, sim, out, after_step, save, restore, run_state, resume.get(),
                  (std::filesystem::path(o.out).parent_path() / "checkpoints").string(), o.quiet);
    } else {
      for (long k = 1; k <= steps; ++k) {
        plan.before_step(sim);
        const double step_dt = sim.dt();
        sim.step();
        after_step(k, step_dt, k == steps);
      }
    }
  } catch (...) {
    out.close(finite);  // what was computed stays readable (a non-finite state is no restart)
    throw;
  }
  out.close();
  progress.finish(sim.time(), fmt::format("{} steps, {} neighbour builds", sim.steps(), sim.neighbors().builds()));
  std::string phases;
  const PhaseTimes& pt = sim.phase_times();
  for (std::size_t k = 0; k < pt.seconds.size(); ++k)
    phases += fmt::format("{}{} {:.3g} s", k ? ", " : "", PhaseTimes::kNames[k], pt.seconds[k]);
  cosim::log_line(
      kProgram, o.quiet,
      fmt::format("time in the step's phases: {}; state checks {:.3g} s ({} checks)", phases, check_seconds, checks));
  const Simulation::SearchTotals& st = sim.search_totals();
  cosim::log_line(kProgram, o.quiet,
                  fmt::format("closed contacts x steps {}, contact forces {:.4g} us per closed contact",
                              st.contact_steps, 1e6 * pt.seconds[2] / std::max(1L, st.contact_steps)));
  if (st.searches > 0)
    cosim::log_line(kProgram, o.quiet,
                    fmt::format("superquadric contact-point searches {}: {:.3g} Newton iterations each, {} fell back "
                                "to sampling",
                                st.searches, double(st.iterations) / st.searches, st.fallbacks));
  {
    const auto& fl = sim.particles().flags;
    if (const long fallen = std::count_if(fl.begin(), fl.end(), [](std::uint8_t f) { return f & kFallen; }))
      cosim::log_line(kProgram, false,
                      fmt::format("{} particle{} fell out of the scene and {} parked below y = {:.4g} m", fallen,
                                  fallen == 1 ? "" : "s", fallen == 1 ? "was" : "were", floor_y));
  }
  cosim::log_line(kProgram, o.quiet && worst <= warn_at,
                  fmt::format("largest overlap {:.2f} % of the smaller diameter (t = {:.4g} s){}", 100 * worst,
                              worst_time, worst > warn_at ? ": above dem.overlap_warning" : ""));
  return cosim::kExitOk;
}

int pack_case(const cosim::RunOptions& o) {
  const cosim::Case c = cosim::load_case(o.case_file, o.overrides);
  PackSpec sp;
  Scene base = laws_from_case(c);
  sp.mound = mound_from_case(c);
  sp.d50 = c.real("dem.pack.d50"), sp.d_min = c.real("dem.pack.d_min"), sp.d_max = c.real("dem.pack.d_max");
  if (!(sp.d_min <= sp.d50 && sp.d50 <= sp.d_max))
    c.fail("dem.pack.d50",
           fmt::format("must lie in [dem.pack.d_min, dem.pack.d_max] = [{}, {}] m", sp.d_min, sp.d_max));
  sp.lognormal = c.text("dem.pack.grading") == "lognormal", sp.sigma_ln = c.real("dem.pack.sigma");
  sp.aspect_min = c.real("dem.pack.aspect_min"), sp.aspect_max = c.real("dem.pack.aspect_max");
  if (sp.aspect_min > sp.aspect_max)
    c.fail("dem.pack.aspect_min", fmt::format("above dem.pack.aspect_max = {}", sp.aspect_max));
  sp.n_min = c.real("dem.pack.n_min"), sp.n_max = c.real("dem.pack.n_max");
  if (sp.n_min > sp.n_max) c.fail("dem.pack.n_min", fmt::format("above dem.pack.n_max = {}", sp.n_max));
  sp.seed = static_cast<unsigned long>(c.integer("dem.pack.seed"));
  sp.fixed_layer = c.real("dem.pack.fixed_layer"), sp.rest_energy = c.real("dem.pack.rest_energy");
  sp.max_time = c.real("dem.pack.max_time"), sp.fill = c.real("dem.pack.fill");
  sp.caisson_rest_speed = c.real("dem.pack.caisson_rest_speed"), sp.damping = c.real("dem.pack.damping");
  sp.material = case_material(c, base, "dem.pack.material");
  sp.wall_material = case_material(c, base, "dem.pack.wall_material");
  for (std::size_t k = 0; k < c.count("dem.body"); ++k) {
    const cosim::Case b = c.item("dem.body", k);
    if (b.text("role") != "caisson") continue;
    if (c.count("dem.body") > 1)
      b.fail("role", "dem pack sets the caisson on the mound: give it as the only [[dem.body]]");
    if (b.text("shape") != "rectangle") b.fail("shape", "dem pack sets a rectangle caisson (x0, width, height)");
    PackCaisson& pc = sp.caisson;
    pc.present = true, pc.name = b.text("name"), pc.x0 = b.real("x0"), pc.width = b.real("width");
    pc.height = b.real("height"), pc.diameter = b.real("diameter"), pc.mass = b.real("mass");
    pc.drawn_y0 = b.real("y0");
    pc.material = case_material(b, base, "material");
    if (b.has("cog")) {
      if (b.reals("cog").size() != 2) b.fail("cog", "give [x, y]");
      pc.cog_dx = b.reals("cog")[0] - (pc.x0 + 0.5 * pc.width);
      pc.cog_dy = b.reals("cog")[1] - (b.real("y0") + 0.5 * pc.height);
    }
    if (b.has("inertia")) pc.inertia = b.real("inertia");
    pc.edges.clear();
    for (double e : c.reals("dem.panels.edges")) pc.edges.push_back(static_cast<int>(e));
    if (c.has("dem.panels.outline"))
      c.fail("dem.panels.outline", "dem pack cuts the rectangle caisson's panels: leave it out");
    pc.panel_dx = c.real("dem.panels.dx"), pc.panel_dy = c.real("dem.panels.dy");
  }
  {  // the time step against the smallest stone on the bed and on another stone
    CaseScene probe;
    probe.scene = base;
    probe.dt_policy = c.text("dem.dt_policy"), probe.dt_safety = c.real("dem.dt_safety");
    Scene& ps = probe.scene;
    ps.add_wall(-1, 0, 1, 0, sp.wall_material);
    ps.add_disc(0, 0.5 * sp.d_min, sp.d_min, sp.material);
    ps.add_disc(0, 1.5 * sp.d_min, sp.d_min, sp.material);
    check_time_step(c, probe, o.quiet);
    base.settings.dt = ps.settings.dt;
  }
  PackResult r = pack_mound(base, sp, [&](const std::string& m) { cosim::log_line(kProgram, o.quiet, m); });
  if (const auto dir = std::filesystem::path(o.out).parent_path(); !dir.empty())
    std::filesystem::create_directories(dir);
  Output out(o.out, c, *r.sim, r.caisson);
  out.snapshot();
  out.series(r.sim->contacts().max_overlap_ratio);
  out.pack_notes(r);
  out.close();
  cosim::log_line(kProgram, o.quiet,
                  fmt::format("pack: wrote {} ({} stones, {} fixed; the bed wall [{:.6g}, {:.6g}, {:.6g}, {:.6g}] "
                              "restarts its springs when a case gives it at these coordinates)",
                              o.out, r.stones, r.fixed, r.bed_x0, sp.mound.base_level, r.bed_x1, sp.mound.base_level));
  if (r.caisson >= 0) {
    const Bodies& b = r.sim->bodies();
    const auto k = std::size_t(r.caisson);
    cosim::log_line(kProgram, o.quiet,
                    fmt::format("pack: caisson settled at x {:.6g}, y {:.6g} m, theta {:.3g} rad (centre of gravity; "
                                "set at y {:.6g}, settled by {:.3g} mm{}): later runs from this file start there",
                                b.x[k], b.y[k], b.theta[k], r.caisson_y0 + 0.5 * sp.caisson.height + sp.caisson.cog_dy,
                                1e3 * (r.caisson_y0 + 0.5 * sp.caisson.height + sp.caisson.cog_dy - b.y[k]),
                                std::isfinite(base.settings.still_water_level) ? ", under its weight and still water"
                                                                               : ", under its weight"));
  }
  if (!r.at_rest)
    cosim::log_line(
        kProgram, false,
        fmt::format("warning: the pack is not at rest stone by stone after dem.pack.max_time = {} s: {:.3g} J per free "
                    "stone, the threshold {:.3g} J",
                    sp.max_time, r.energy_per_stone, r.rest_threshold));
  return cosim::kExitOk;
}

}  // namespace dem
