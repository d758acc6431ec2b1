#include "flume.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <any>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "cosim/errors.hpp"
#include "parallel.hpp"
#include "wave_source.hpp"

namespace flume {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Limits besides the terms' own, in the order they follow the terms in limit_names().
enum ExtraLimit { kMaxDt = 0, kGrowth, kInitial, kStop, kFixed, kHold, kExtraCount };
const char* kExtraNames[kExtraCount] = {"max dt", "growth", "initial dt", "output time", "fixed dt", "hold"};
}  // namespace

// The solids cut into the apertures, the porous zones and the caisson (cut_geometry).
struct Flume::Geometry {
  Apertures ap;
  std::unique_ptr<Porous> porous;
  std::unique_ptr<Caisson> caisson;
};

Flume::Flume(const Config& config) : cfg_(config), poisson_(config.numerics.poisson_solver) {
  set_thread_count(cfg_.numerics.threads);
  grid_ = make_grid(cfg_.grid);
  try {
    Geometry geo = cut_geometry({0, 0});
    ap_ = std::move(geo.ap);
    porous_ = std::move(geo.porous);
    caisson_ = std::move(geo.caisson);
  } catch (const std::invalid_argument& e) {
    throw cosim::InputError(e.what());
  }
  if (caisson_) {
    // the cell a re-cut moves it by: its cells' width and height, when they are all one size
    const Grid& g = grid_;
    const int c0 = caisson_->cells().front();
    cell_h_ = {g.dx[std::size_t(c0 % g.nx)], g.dy[std::size_t(c0 / g.nx)]};
    cell_min_ = cell_h_;
    for (int c : caisson_->cells())
      for (int a = 0; a < 2; ++a) {
        const double h = a == 0 ? g.dx[std::size_t(c % g.nx)] : g.dy[std::size_t(c / g.nx)];
        cell_min_[a] = std::min(cell_min_[a], h);
        if (std::abs(h - cell_h_[a]) > 1e-9 * cell_h_[a]) cell_h_[a] = NAN;  // no re-cut along a
      }
  }
  // Faces on the sides of the domain are closed unless the side is open; a wall is a boundary
  // kind, not an aperture, so only the velocity there is fixed (below).
  const int nx = grid_.nx, ny = grid_.ny;
  f_.F.assign(grid_.cells(), 0.0);
  f_.p.assign(grid_.cells(), 0.0);
  f_.rho.assign(grid_.cells(), cfg_.air.rho);
  f_.mu.assign(grid_.cells(), cfg_.air.rho * cfg_.air.nu);
  f_.u.assign(grid_.nfx(), 0.0);
  f_.v.assign(grid_.nfy(), 0.0);
  f_.rho_u.assign(grid_.nfx(), cfg_.air.rho);
  f_.rho_v.assign(grid_.nfy(), cfg_.air.rho);
  au_.assign(grid_.nfx(), 0.0);
  av_.assign(grid_.nfy(), 0.0);
  b_.assign(grid_.cells(), 0.0);
  mx_.assign(grid_.nfx(), 0.0);
  my_.assign(grid_.nfy(), 0.0);
  A_.resize(nx, ny);
  face_volumes();

  for (int s = 0; s < 4; ++s) {
    sides_[s] = make_boundary(Side(s), cfg_, grid_);
    inflow_[s].assign(std::size_t(sides_[s]->faces().n), 0.0);
  }
  const bool fixed_pressure = std::any_of(sides_.begin(), sides_.end(), [](auto& b) { return b->fixes_pressure(); });
  for (const auto& b : sides_)
    if (b->has_net_flux() && !fixed_pressure)
      throw cosim::InputError(fmt::format(
          "the {} side ({}) lets water in and out, but no side is open: in a closed domain of incompressible water and "
          "air that cannot happen (set flume.boundary.top = \"open\")",
          side_name(b->faces().side), b->kind()));

  if (cfg_.has_wave && cfg_.wave.internal_source) {
    if (!fixed_pressure)
      throw cosim::InputError(
          "flume.wave.source_x: an internal source puts water in and takes it out, which a closed domain cannot take "
          "(set flume.boundary.top = \"open\")");
    try {
      wave_source_ = std::make_unique<WaveSource>(grid_, ap_, cfg_);
    } catch (const std::invalid_argument& e) {
      throw cosim::InputError(e.what());
    }
  }
  if (caisson_ && cfg_.caisson.motion != "fixed" && !fixed_pressure)
    throw cosim::InputError(
        "flume.caisson: a moving caisson displaces water and air, which a closed domain of incompressible fluids "
        "cannot take (set flume.boundary.top = \"open\")");

  terms_.push_back(make_advection());
  terms_.push_back(make_viscosity());
  terms_.push_back(make_gravity());
  if (!cfg_.damping.empty()) terms_.push_back(make_damping(grid_, cfg_.damping));
  for (const auto& t : terms_) limit_names_.emplace_back(t->name());
  for (const char* n : kExtraNames) limit_names_.emplace_back(n);

  vof_ = std::make_unique<Vof>(grid_, ap_, cfg_.numerics.vof_clip);
  mark_plain_cells();
  init_water();
  update_properties();
  init_pressure();
  log_.volume = water_volume();

  if (cfg_.numerics.dt_fixed > 0) {
    const auto lim = stability_limits();
    for (std::size_t k = 0; k < lim.size(); ++k)
      if (cfg_.numerics.dt_fixed > lim[k]) {
        std::ostringstream m;
        m << "fixed dt " << cfg_.numerics.dt_fixed << " s is above the stability limit of " << limit_names_[k] << ": "
          << lim[k] << " s";
        throw cosim::InputError(m.str());
      }
  }
}

void Flume::cut_at(std::array<int, 2> shift) {
  if (shift != shift_) install_geometry(cut_geometry(shift), shift);
}

std::vector<Panel> Flume::drawn_panels() const {
  if (!caisson_) return {};
  if (shift_ == std::array<int, 2>{0, 0}) return caisson_->panels();
  return cut_geometry({0, 0}).caisson->panels();
}

void Flume::mark_plain_cells() {
  if (!cfg_.numerics.density_filter) return;  // its fast path only; no filter, no map
  const int nx = grid_.nx, ny = grid_.ny;
  filter_plain_.assign(grid_.cells(), 0);
  for (int j = 1; j < ny - 1; ++j)
    for (int i = 1; i < nx - 1; ++i) {
      bool all = true;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) all = all && ap_.Vc[grid_.c(i + di, j + dj)] > 0;
      filter_plain_[grid_.c(i, j)] = all;
    }
}

// ---------------------------------------------------------------------------------------------
// The geometry: the solids cut into the apertures, the porous zones, the caisson, with the
// caisson's outline shifted by whole cells (a re-cut).

Flume::Geometry Flume::cut_geometry(std::array<int, 2> shift) const {
  Geometry geo;
  std::vector<Polygon> solids = cfg_.obstacles;
  CaissonSpec spec = cfg_.caisson;
  const bool moved = shift[0] != 0 || shift[1] != 0;
  if (spec.present && moved) {
    // a vertex on a face goes to the face shift cells on, exactly (so the outline stays on faces)
    auto move = [&](const std::vector<double>& f, double v, int n, double h) {
      const double tol = 1e-9 * std::max(1.0, std::abs(v));
      const auto it = std::lower_bound(f.begin(), f.end(), v - tol);
      const long k = long(it - f.begin());
      if (it != f.end() && std::abs(*it - v) <= tol) {
        if (k + n < 0 || k + n >= long(f.size()))
          throw std::invalid_argument(fmt::format("the outline would leave the grid (its vertex at {:g} m)", v));
        return f[std::size_t(k + n)];
      }
      return n == 0 ? v : v + n * h;
    };
    for (auto& v : spec.polygon)
      v = {move(grid_.xf, v[0], shift[0], cell_h_[0]), move(grid_.yf, v[1], shift[1], cell_h_[1])};
    if (spec.has_cog)
      for (int a = 0; a < 2; ++a)
        if (shift[std::size_t(a)]) spec.cog[std::size_t(a)] += shift[std::size_t(a)] * cell_h_[std::size_t(a)];
  }
  if (spec.present) solids.push_back(spec.polygon);
  if (!cfg_.bed_x.empty())
    solids.push_back(bed_polygon(cfg_.bed_x, cfg_.bed_y, grid_.xf.front(), grid_.xf.back(), grid_.yf.front()));
  geo.ap = cut_cells(grid_, solids);
  if (!cfg_.porous.empty())
    geo.porous =
        std::make_unique<Porous>(grid_, cfg_.porous, solids, cfg_.water.nu, geo.ap, moved ? &spec.polygon : nullptr);
  if (spec.present) {
    try {
      geo.caisson = std::make_unique<Caisson>(grid_, geo.ap, spec);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("flume.caisson: ") + e.what());
    }
  }
  return geo;
}

void Flume::install_geometry(Geometry&& geo, std::array<int, 2> shift) {
  ap_ = std::move(geo.ap);  // the VOF reads the flume's apertures by reference
  porous_ = std::move(geo.porous);
  caisson_ = std::move(geo.caisson);
  shift_ = shift;
  face_volumes();
  mark_plain_cells();
  if (wave_source_) wave_source_ = std::make_unique<WaveSource>(grid_, ap_, cfg_);
  courant_rate_ = courant_limit_rate_ = -1;
}

bool Flume::follow_caisson(const std::array<double, 3>& displacement) {
  if (!caisson_ || !cfg_.caisson.recut) return false;
  std::array<int, 2> to = shift_;
  for (int a = 0; a < 2; ++a) {
    const double d = displacement[std::size_t(a)], h = cell_h_[std::size_t(a)];
    if (!std::isfinite(h)) {  // cells of more than one size along a: refused by recut() once it departs
      if (std::abs(d) > cfg_.caisson.max_displacement * cell_min_[std::size_t(a)]) to[std::size_t(a)] += d > 0 ? 1 : -1;
    } else if (std::abs(d - shift_[std::size_t(a)] * h) > cfg_.caisson.max_displacement * h) {
      to[std::size_t(a)] = int(std::lround(d / h));
    }
  }
  if (to == shift_) return false;
  recut(to[0] - shift_[0], to[1] - shift_[1]);
  return true;
}

void Flume::recut(int di, int dj) {
  if (!caisson_) throw std::logic_error("Flume::recut without a caisson");
  if (di == 0 && dj == 0) return;
  const std::array<int, 2> to{shift_[0] + di, shift_[1] + dj};
  auto refuse = [&](const std::string& why) {
    throw cosim::RunError(
        fmt::format("t = {:.6g} s: the caisson is to be re-cut by ({:+d}, {:+d}) cells, to ({:+.4g}, {:+.4g}) m from "
                    "its drawn outline, but {}",
                    t_, di, dj, to[0] * cell_h_[0], to[1] * cell_h_[1], why));
  };
  for (int a = 0; a < 2; ++a)
    if ((a == 0 ? di : dj) != 0 && !std::isfinite(cell_h_[std::size_t(a)]))
      refuse(
          fmt::format("its cells are not all one {} ({:.4g} m the smallest): a re-cut moves it by whole cells of "
                      "one size (put it in a block of uniform spacing, or keep flume.caisson.recut = false)",
                      a == 0 ? "width" : "height", cell_min_[std::size_t(a)]));
  Geometry geo;
  try {
    geo = cut_geometry(to);
  } catch (const std::invalid_argument& e) {
    refuse(e.what());
  }
  // the panels the coupling's handshake fixed: the same count, sides, lengths and spacings
  const auto &a = caisson_->panels(), &b = geo.caisson->panels();
  if (a.size() != b.size())
    refuse(
        fmt::format("it would have {} panels instead of {} (the uniform cells end there, or it meets another "
                    "solid): the coupling's handshake fixed them",
                    b.size(), a.size()));
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].nx != b[k].nx || a[k].ny != b[k].ny || std::abs(a[k].length - b[k].length) > 1e-9 * a[k].length ||
        std::abs(a[k].delta - b[k].delta) > 1e-9 * a[k].delta)
      refuse(
          fmt::format("its panel {} ({}) would be {:.4g} m long, {:.4g} m from its cell's centre, instead of {:.4g} "
                      "and {:.4g} m: the cells beside it are not the uniform ones",
                      k, b[k].side, b[k].length, b[k].delta, a[k].length, a[k].delta));
  const Grid& g = grid_;
  const std::vector<double> Vc0 = ap_.Vc, Ax0 = ap_.Ax, Ay0 = ap_.Ay;
  const double V0 = water_volume();
  Recut r;
  r.t = t_;
  r.step = {di, dj};
  r.shift = to;
  r.sources = source_total_ - source_at_recut_;
  install_geometry(std::move(geo), to);
  f_.p_last.clear();  // the cut's cells changed: the next solve starts from p alone
  // cells it covers: no water
  std::vector<unsigned char> filled(std::size_t(g.cells()), 0);
  std::vector<int> opened;
  for (int c = 0; c < g.cells(); ++c) {
    const std::size_t k = std::size_t(c);
    if (Vc0[k] > 0 && ap_.Vc[k] == 0) {
      r.removed += f_.F[k] * Vc0[k] * g.dx[std::size_t(c % g.nx)] * g.dy[std::size_t(c / g.nx)];
      f_.F[k] = 0;
      f_.p[k] = 0;
    }
    filled[k] = Vc0[k] > 0 && ap_.Vc[k] > 0;
    if (Vc0[k] == 0 && ap_.Vc[k] > 0) opened.push_back(c);
  }
  // cells it left: F and p from the open neighbour on the side away from it (the one it moved
  // from), those nearest the water first; p hydrostatic from a neighbour above or below
  const int si = di > 0 ? -1 : di < 0 ? 1 : 0, sj = dj > 0 ? -1 : dj < 0 ? 1 : 0;
  const double gy = -cfg_.gravity[1];
  auto fill_from = [&](int c, int n) {
    const std::size_t k = std::size_t(c), m = std::size_t(n);
    f_.F[k] = f_.F[m];
    f_.p[k] = f_.p[m] + f_.rho[m] * gy * (g.yc[std::size_t(n / g.nx)] - g.yc[std::size_t(c / g.nx)]);
    filled[k] = 1;
  };
  for (bool progress = true; progress;) {
    progress = false;
    for (int c : opened) {
      if (filled[std::size_t(c)]) continue;
      const int i = c % g.nx, j = c / g.nx;
      auto ok = [&](int ii, int jj) {
        return ii >= 0 && ii < g.nx && jj >= 0 && jj < g.ny && filled[std::size_t(g.c(ii, jj))];
      };
      if (si != 0 && ok(i + si, j))
        fill_from(c, g.c(i + si, j));
      else if (sj != 0 && ok(i, j + sj))
        fill_from(c, g.c(i, j + sj));
      else
        continue;
      progress = true;
    }
  }
  for (int c : opened)  // none on the side away from it: any open neighbour, else air
    if (!filled[std::size_t(c)]) {
      const int i = c % g.nx, j = c / g.nx;
      const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      f_.F[std::size_t(c)] = 0;
      for (const auto& q : nb)
        if (q[0] >= 0 && q[0] < g.nx && q[1] >= 0 && q[1] < g.ny && filled[std::size_t(g.c(q[0], q[1]))]) {
          fill_from(c, g.c(q[0], q[1]));
          break;
        }
    }
  for (int c : opened)
    r.added +=
        f_.F[std::size_t(c)] * ap_.Vc[std::size_t(c)] * g.dx[std::size_t(c % g.nx)] * g.dy[std::size_t(c / g.nx)];
  // faces: closed ones still, new ones at the caisson's velocity (a rigid motion about its CoG)
  const auto vel = cfg_.caisson.motion == "coupled" ? caisson_vel_ : caisson_->velocity(t_);
  const auto& G = caisson_->cog();
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i <= g.nx; ++i) {
      const std::size_t k = std::size_t(g.fx(i, j));
      if (ap_.Ax[k] == 0)
        f_.u[k] = 0;
      else if (Ax0[k] == 0)
        f_.u[k] = vel[0] - vel[2] * (g.yc[std::size_t(j)] - G[1]);
    }
  for (int j = 0; j <= g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t k = std::size_t(g.fy(i, j));
      if (ap_.Ay[k] == 0)
        f_.v[k] = 0;
      else if (Ay0[k] == 0)
        f_.v[k] = vel[1] + vel[2] * (g.xc[std::size_t(i)] - G[0]);
    }
  update_properties();
  // the last step's sources (the next VOF step adds their water) move with their panels
  const auto& P = caisson_->panels();
  if (cfg_.caisson.motion != "fixed" && src_cell_.size() >= P.size())
    for (std::size_t k = 0, o = src_cell_.size() - P.size(); k < P.size(); ++k) src_cell_[o + k] = P[k].cell;
  // The velocities projected onto the new cells (divergence-free but for the walls' sources), the
  // pressure of that projection dropped: the jump of the cut is the grid's, not a force on the
  // water, so the next step's pressure (and the panels') is the flow's, not the jump's impulse.
  if (dt_prev_ > 0) {
    const std::vector<double> p = f_.p;
    const StepLog keep = log_;
    project(dt_prev_);
    correct(dt_prev_);
    f_.p = p;
    log_ = keep;
    courant_rate_ = courant_limit_rate_ = -1;
  }
  const double dV = water_volume() - V0;
  recut_total_ += dV;
  recut_pending_ += dV;
  source_at_recut_ = source_total_;
  ++recuts_;
  last_recut_ = r;
}

// ---------------------------------------------------------------------------------------------
// The window-start state of a coupling window that may be repeated. What is left out is
// rebuilt by every step before it is read: the face and porous coefficients, the mass fluxes, the
// predictor's accelerations, the solver's work arrays and multigrid levels, the VOF's fluxes.

struct Flume::SavedState {
  Fields f;
  double t = 0, dt_prev = 0, next_stop = 0;
  bool first = true;
  std::vector<double> hold_t, hold_limit;
  double inflow_total = 0, source_total = 0, divergence_total = 0, overtopping_total = 0;
  std::array<double, 3> caisson_vel{}, caisson_acc{}, wall_vel{};
  double caisson_t0 = 0;
  bool caisson_carry = true;
  std::vector<int> src_cell;  // the last step's sources: the next step's VOF adds their water
  std::vector<double> src_rate;
  StepLog log;
  std::array<std::vector<double>, 4> sides;
  // the caisson's cut: a repeated window that re-cut it starts again from the cut it started with
  struct Cut {
    std::array<int, 2> shift{0, 0};
    int recuts = 0;
    double total = 0, pending = 0, source_at = 0;
    Recut last;
  } cut;
};

Flume::~Flume() = default;

void Flume::save_state() {
  if (!saved_) saved_ = std::make_unique<SavedState>();
  SavedState& s = *saved_;
  s.f = f_;
  s.t = t_, s.dt_prev = dt_prev_, s.next_stop = next_stop_, s.first = first_;
  s.hold_t = hold_t_, s.hold_limit = hold_limit_;
  s.inflow_total = inflow_total_, s.source_total = source_total_, s.divergence_total = divergence_total_;
  s.overtopping_total = overtopping_total_;
  s.caisson_vel = caisson_vel_, s.caisson_acc = caisson_acc_, s.caisson_t0 = caisson_t0_, s.wall_vel = wall_vel_;
  s.caisson_carry = caisson_carry_;
  s.src_cell = src_cell_, s.src_rate = src_rate_;
  s.log = log_;
  for (int k = 0; k < 4; ++k) s.sides[k] = sides_[k]->state();
  s.cut = {shift_, recuts_, recut_total_, recut_pending_, source_at_recut_, last_recut_};
}

void Flume::restore_state() {
  if (!saved_) throw std::logic_error("Flume::restore_state before save_state");
  const SavedState& s = *saved_;
  if (s.cut.shift != shift_) install_geometry(cut_geometry(s.cut.shift), s.cut.shift);
  shift_ = s.cut.shift, recuts_ = s.cut.recuts, recut_total_ = s.cut.total, recut_pending_ = s.cut.pending;
  source_at_recut_ = s.cut.source_at, last_recut_ = s.cut.last;
  f_ = s.f;
  t_ = s.t, dt_prev_ = s.dt_prev, next_stop_ = s.next_stop, first_ = s.first;
  hold_t_ = s.hold_t, hold_limit_ = s.hold_limit;
  inflow_total_ = s.inflow_total, source_total_ = s.source_total, divergence_total_ = s.divergence_total;
  overtopping_total_ = s.overtopping_total;
  caisson_vel_ = s.caisson_vel, caisson_acc_ = s.caisson_acc, caisson_t0_ = s.caisson_t0, wall_vel_ = s.wall_vel;
  caisson_carry_ = s.caisson_carry;
  src_cell_ = s.src_cell, src_rate_ = s.src_rate;
  log_ = s.log;
  for (int k = 0; k < 4; ++k) sides_[k]->set_state(s.sides[k]);
  courant_rate_ = courant_limit_rate_ = -1;
}

// ---------------------------------------------------------------------------------------------
// The step.

void Flume::step() {
  const auto t0 = std::chrono::steady_clock::now();
  if (caisson_ && cfg_.caisson.recut && caisson_->moves() && cfg_.caisson.motion != "coupled")
    follow_caisson(caisson_->displacement(t_));
  log_.recut = recut_pending_;
  recut_pending_ = 0;
  const double dt = limit_dt();
  log_.max_courant = courant_rate() * dt;
  for (auto& b : sides_) b->begin_step(*this, t_, dt);
  if (porous_) porous_->begin_step(f_.u, f_.v, dt);
  advect_vof(dt);
  mass_fluxes(dt);
  update_properties();
  predict(dt);
  update_sources(t_ + dt);
  // The pressure solve starts from p extrapolated linearly from the two steps before: at a
  // coupled run's short steps it changes smoothly, and the guess saves about a sixth of the
  // iterations (the paper's case: 12.7 -> 10.7 a step at 1 ms). Only the guess: the solve's
  // tolerance is the same. A singular (closed) system keeps its mean, the two steps' being equal.
  p_step_ = f_.p;
  if (f_.p_last.size() == f_.p.size() && log_.dt > 0) {
    const double r = dt / log_.dt;
    double* p = f_.p.data();
    const double *p1 = p_step_.data(), *p0 = f_.p_last.data();
    for_span(long(f_.p.size()), long(f_.p.size()), [&](long k0, long k1) {
      for (long k = k0; k < k1; ++k) p[k] += r * (p1[k] - p0[k]);
    });
  }
  project(dt);
  f_.p_last.swap(p_step_);
  correct(dt);
  courant_rate_ = courant_limit_rate_ = -1;  // new velocities
  t_ += dt;
  ++log_.step;
  log_.t = t_;
  log_.dt = dt;
  log_.volume = water_volume();
  // F enters the volume, and u*, p and rho the pressure solve's residual (checked there): a NaN or
  // Inf anywhere in the state shows in one of the two within a step, at no extra cost.
  if (!std::isfinite(log_.volume))
    throw cosim::RunError(
        fmt::format("t = {:.6g} s, step {}: the state is not finite: {}", t_, log_.step, first_non_finite()));
  log_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<double> Flume::stability_limits() const {
  std::vector<double> lim;
  for (const auto& t : terms_) lim.push_back(t->max_dt(*this));
  return lim;
}

// flume.time.dt_hold. Why: the surface steps as symplectic Euler does (VOF with u^n, then the
// pressure of the new surface), which keeps a modified energy E_h = E - omega^2 h x v of an
// oscillator for a fixed step h; a step that changes by dh changes it by -omega^2 dh x v. Where
// the step follows the air's speed over a standing wave, it swings at twice the wave's frequency,
// in phase with x v, and the wave grows: measured in a 12 m tank against a wall (airy H 0.01 m,
// T 1.5 s, 0.02 x 0.01 m cells) the step swung 17 % at 2 omega and the incident wave grew 5 % over
// 8.8 m; with the step fixed at 0.0135 or 0.009 s, or held here, it keeps its height (README).
// The envelope: the 10 % quantile of the smallest limit over the window, each step weighted by
// its length (a spike of short steps weighs little, the trough of a wave cycle does).
double Flume::held_step(double t, double limit) {
  const double window = cfg_.numerics.dt_hold;
  hold_t_.push_back(t);
  hold_limit_.push_back(limit);
  std::size_t drop = 0;
  while (drop + 1 < hold_t_.size() && hold_t_[drop] < t - window) ++drop;
  if (drop > 0) {
    hold_t_.erase(hold_t_.begin(), hold_t_.begin() + long(drop));
    hold_limit_.erase(hold_limit_.begin(), hold_limit_.begin() + long(drop));
  }
  const std::size_t m = hold_t_.size();
  if (m < 2) return limit;
  // weights: each step's length; the newest weighs as the one before it
  auto& w = hold_sorted_;  // reused: no allocation a step
  w.resize(m);
  for (std::size_t k = 0; k + 1 < m; ++k) w[k] = {hold_limit_[k], hold_t_[k + 1] - hold_t_[k]};
  w[m - 1] = {hold_limit_[m - 1], w[m - 2].second};
  double total = 0;
  for (const auto& e : w) total += e.second;
  std::sort(w.begin(), w.end());
  double acc = 0;
  for (const auto& e : w) {
    acc += e.second;
    if (acc >= 0.1 * total) return e.first;
  }
  return w.back().first;
}

double Flume::limit_dt() {
  const Numerics& n = cfg_.numerics;
  std::vector<double> lim = stability_limits();
  const std::size_t nt = lim.size();
  double dt;
  int which;
  if (n.dt_fixed > 0) {
    for (std::size_t k = 0; k < nt; ++k)
      if (n.dt_fixed > lim[k] * (1 + 1e-12)) {
        std::ostringstream m;
        m << "t = " << t_ << " s: fixed dt " << n.dt_fixed << " s is above the stability limit of " << limit_names_[k]
          << ": " << lim[k] << " s (use adaptive dt: flume.time.dt = 0)";
        throw cosim::RunError(m.str());
      }
    dt = n.dt_fixed;
    which = int(nt) + kFixed;
  } else {
    lim.push_back(n.dt_max);
    // the limits the step would follow (stability and dt_max): the hold's record
    const double follow = *std::min_element(lim.begin(), lim.end());
    lim.push_back(first_ ? kInf : n.dt_growth * dt_prev_);
    lim.push_back(first_ ? n.dt_initial : kInf);
    const auto it = std::min_element(lim.begin(), lim.end());
    dt = *it;
    which = int(it - lim.begin());
    if (n.dt_hold > 0) {
      const double held = held_step(t_, follow);
      if (held < dt) dt = held, which = int(nt) + kHold;
    }
  }
  if (!(dt > 0) || !std::isfinite(dt)) throw cosim::RunError("no stable time step at t = " + std::to_string(t_) + " s");
  if (n.dt_fixed <= 0 && dt < n.dt_min) {
    // say where: the fastest face
    double umax = 0, xm = 0, ym = 0;
    for (int j = 0; j < grid_.ny; ++j)
      for (int i = 0; i <= grid_.nx; ++i)
        if (std::abs(f_.u[grid_.fx(i, j)]) > umax) {
          umax = std::abs(f_.u[grid_.fx(i, j)]);
          xm = grid_.xf[i];
          ym = grid_.yc[j];
        }
    for (int j = 0; j <= grid_.ny; ++j)
      for (int i = 0; i < grid_.nx; ++i)
        if (std::abs(f_.v[grid_.fy(i, j)]) > umax) {
          umax = std::abs(f_.v[grid_.fy(i, j)]);
          xm = grid_.xc[i];
          ym = grid_.yf[j];
        }
    std::ostringstream m;
    m << "t = " << t_ << " s: dt " << dt << " s (set by " << limit_names_[std::size_t(which)]
      << ") fell below flume.time.dt_min = " << n.dt_min << " s; fastest face |u| = " << umax << " m/s at x = " << xm
      << " m, y = " << ym << " m: a runaway, not a flow";
    throw cosim::RunError(m.str());
  }
  dt_prev_ = dt;
  first_ = false;
  if (next_stop_ > t_ && t_ + dt > next_stop_ - 1e-12 * std::max(1.0, next_stop_)) {
    dt = next_stop_ - t_;
    which = int(nt) + kStop;
  }
  log_.limit = which;
  return dt;
}

void Flume::advect_vof(double dt) {
  for (int s = 0; s < 4; ++s) sides_[s]->inflow_fraction(*this, inflow_[s]);
  log_.vof_clipped = vof_->advect(f_.F, f_.u, f_.v, dt, log_.step % 2 == 0, &inflow_);
  // the water through the sides, from the sweeps' own fluxes (the budget closes to round-off)
  const auto& phx = vof_->water_flux_x();
  const auto& phy = vof_->water_flux_y();
  double in = 0;
  for (int j = 0; j < grid_.ny; ++j) in += phx[grid_.fx(0, j)] - phx[grid_.fx(grid_.nx, j)];
  for (int i = 0; i < grid_.nx; ++i) in += phy[grid_.fy(i, 0)] - phy[grid_.fy(i, grid_.ny)];
  log_.inflow = in;
  inflow_total_ += in;
  if (caisson_) {
    double over = 0;
    for (int k : caisson_->overtopping_faces()) over += phx[std::size_t(k)];
    log_.overtopping = over;
    overtopping_total_ += over;
  }
  // The water the last step's volume sources add now: the sweeps' dilation term in those cells,
  // c dt (net outflow of u^n), with c = F > 1/2 at the start of the step (Weymouth & Yue). The
  // pressure solve leaves a divergence of its tolerance times |b| in the other cells, whose
  // dilation water is booked apart (StepLog::divergence), so that the budget closes to round-off.
  double src = 0;
  if (!src_cell_.empty()) {
    const auto& ind = vof_->indicator();
    const Grid& g = grid_;
    auto water = [&](int c) {
      if (!ind[std::size_t(c)]) return 0.0;
      const int i = c % g.nx, j = c / g.nx;
      const int w = g.fx(i, j), e = g.fx(i + 1, j), s = g.fy(i, j), n = g.fy(i, j + 1);
      return dt * ((ap_.Ax[e] * f_.u[e] - ap_.Ax[w] * f_.u[w]) * g.dy[j] +
                   (ap_.Ay[n] * f_.v[n] - ap_.Ay[s] * f_.v[s]) * g.dx[i]);
    };
    double all = sum_rows(g.ny, g.cells(), [&](int j) {
      double r = 0;
      for (int c = j * g.nx, c1 = c + g.nx; c < c1; ++c)
        if (ap_.Vc[std::size_t(c)] > 0) r += water(c);
      return r;
    });
    for (int c : src_cell_) src += water(c);
    log_.divergence = all - src;
    divergence_total_ += all - src;
  }
  log_.source = src;
  source_total_ += src;
}

// The caisson's walls as volume sources for the step ending at t_next: a panel whose wall moves
// into the fluid at w . n puts w . n L (m^2/s) into the cell beside it (the net-flux mechanism;
// a later internal wave source adds its cells here).
std::string Flume::wave_source_text() const { return wave_source_ ? wave_source_->describe() : std::string(); }

std::string Flume::constructed_text() const {
  std::string terms;
  for (const auto& t : terms_) terms += fmt::format("{}{}", terms.empty() ? "" : ", ", t->name());
  // where the damping zones lie (one may be given in wavelengths)
  for (std::size_t k = 0; k < cfg_.damping.size(); ++k)
    terms += fmt::format("{}x {:.4g} to {:.4g} m{}", k ? ", " : " (zones at ", cfg_.damping[k].x0, cfg_.damping[k].x1,
                         k + 1 == cfg_.damping.size() ? ")" : "");
  std::string porous = "none";
  if (porous_) {
    porous = fmt::format("{} zone{} (", cfg_.porous.size(), cfg_.porous.size() == 1 ? "" : "s");
    for (std::size_t k = 0; k < cfg_.porous.size(); ++k) porous += (k ? ", " : "") + cfg_.porous[k].law;
    porous += ")";
  }
  const std::string caisson =
      caisson_ ? fmt::format("{} panels, motion {}", caisson_->panels().size(), cfg_.caisson.motion) : "none";
  return fmt::format(
      "constructed: momentum terms {}; porous model: {}; caisson: {}; internal wave source: {}; density filter: {}",
      terms, porous, caisson, wave_source_ ? "yes" : "none", cfg_.numerics.density_filter ? "yes" : "none");
}

void Flume::update_sources(double t_next) {
  src_cell_.clear();
  src_rate_.clear();
  if (wave_source_) wave_source_->add(t_next, src_cell_, src_rate_);
  if (!caisson_ || cfg_.caisson.motion == "fixed") return;
  if (cfg_.caisson.motion == "coupled")
    for (int i = 0; i < 3; ++i)
      wall_vel_[i] = caisson_vel_[i] + (caisson_carry_ ? caisson_acc_[i] * (t_next - caisson_t0_) : 0.0);
  else
    wall_vel_ = caisson_->velocity(t_next);
  caisson_->normal_velocity(wall_vel_, panel_wn_);
  const auto& panels = caisson_->panels();
  for (std::size_t k = 0; k < panels.size(); ++k) {
    src_cell_.push_back(panels[k].cell);
    src_rate_.push_back(panel_wn_[k] * panels[k].length);
  }
}

void Flume::panel_pressures(std::vector<double>& out) const {
  if (!caisson_) {
    out.clear();
    return;
  }
  std::array<double, 2> acc{0, 0};
  if (cfg_.caisson.motion == "coupled") {
    acc = {caisson_acc_[0], caisson_acc_[1]};
  } else if (cfg_.caisson.motion != "fixed") {
    const auto a = caisson_->acceleration(t_);
    acc = {a[0], a[1]};
  }
  caisson_->pressures(f_.p, f_.rho, cfg_.gravity, acc, out);
}

void Flume::mass_fluxes(double dt) {
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny;
  const bool mass = mass_consistent();
  const double ra = mass ? cfg_.air.rho : 1.0, dr = mass ? cfg_.water.rho - cfg_.air.rho : 0.0;
  const auto& phx = vof_->water_flux_x();
  const auto& phy = vof_->water_flux_y();
  const long cells = long(nx) * ny;
  for_rows(ny, cells, [&](int j) {
    for (int i = 0; i <= nx; ++i) {
      const int k = g.fx(i, j);
      mx_[k] = ra * ap_.Ax[k] * g.dy[j] * f_.u[k] + dr * phx[k] / dt;
    }
  });
  for_rows(ny + 1, cells, [&](int j) {
    for (int i = 0; i < nx; ++i) {
      const int k = g.fy(i, j);
      my_[k] = ra * ap_.Ay[k] * g.dx[i] * f_.v[k] + dr * phy[k] / dt;
    }
  });
}

void Flume::face_volumes() {
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny;
  vu_.assign(g.nfx(), 0.0);
  vv_.assign(g.nfy(), 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double wl = i > 0 ? ap_.Vc[g.c(i - 1, j)] * g.dx[i - 1] : 0.0;
      const double wr = i < nx ? ap_.Vc[g.c(i, j)] * g.dx[i] : 0.0;
      vu_[g.fx(i, j)] = std::max(0.5 * (wl + wr), 0.2 * g.dxu[i]) * g.dy[j];
    }
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double wb = j > 0 ? ap_.Vc[g.c(i, j - 1)] * g.dy[j - 1] : 0.0;
      const double wt = j < ny ? ap_.Vc[g.c(i, j)] * g.dy[j] : 0.0;
      vv_[g.fy(i, j)] = std::max(0.5 * (wb + wt), 0.2 * g.dyv[j]) * g.dx[i];
    }
}

void Flume::update_properties() {
  const double rw = cfg_.water.rho, ra = cfg_.air.rho;
  const double mw = rw * cfg_.water.nu, ma = ra * cfg_.air.nu;
  const int nx = grid_.nx, ny = grid_.ny;
  const std::vector<double>* Fp = &f_.F;
  if (cfg_.numerics.density_filter) {
    // weights (1 2 1) x (1 2 1) / 16. A neighbour outside the grid or solid is mirrored: the cell
    // in its row and our column, else in our row and its column, else the cell itself; so a level
    // surface stays level up to the walls and still water stays in balance.
    Ff_.resize(grid_.cells());
    auto open = [&](int ii, int jj) { return ii >= 0 && ii < nx && jj >= 0 && jj < ny && ap_.Vc[grid_.c(ii, jj)] > 0; };
    const auto& F = f_.F;
    for_rows(ny, long(nx) * ny, [&](int j) {
      for (int i = 0; i < nx; ++i) {
        const int c = grid_.c(i, j);
        if (i > 0 && i < nx - 1 && j > 0 && j < ny - 1 && filter_plain_[c]) {  // all neighbours open
          Ff_[c] = (4 * F[c] + 2 * (F[c - 1] + F[c + 1] + F[c - nx] + F[c + nx]) + F[c - nx - 1] + F[c - nx + 1] +
                    F[c + nx - 1] + F[c + nx + 1]) /
                   16;
          continue;
        }
        double s = 0;
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            int ii = i + di, jj = j + dj;
            if (!open(ii, jj)) {
              if (open(i, jj))
                ii = i;
              else if (open(ii, j))
                jj = j;
              else
                ii = i, jj = j;
            }
            s += (2 - std::abs(di)) * (2 - std::abs(dj)) * f_.F[grid_.c(ii, jj)];
          }
        Ff_[grid_.c(i, j)] = s / 16;
      }
    });
    Fp = &Ff_;
  }
  const bool eddy = !f_.nut.empty();
  for_rows(ny, long(nx) * ny, [&](int j) {
    for (int c = j * nx, c1 = c + nx; c < c1; ++c) {
      const double F = (*Fp)[c];
      f_.rho[c] = F * rw + (1 - F) * ra;
      f_.mu[c] = F * mw + (1 - F) * ma;
      if (eddy) f_.mu[c] += f_.rho[c] * f_.nut[c];
    }
  });
  // Face densities: the mass of the face's control volume (half of each adjacent cell's open
  // area) over its area, so that they change by exactly the mass fluxes (mass_fluxes()).
  const Grid& g = grid_;
  auto face_rho = [&](int a, int b, double wa, double wb) {
    const double w = wa + wb;
    return w > 0 ? (wa * f_.rho[a] + wb * f_.rho[b]) / w : 0.5 * (f_.rho[a] + f_.rho[b]);
  };
  for_rows(ny, long(nx) * ny, [&](int j) {
    for (int i = 0; i <= nx; ++i) {
      const int l = g.c(std::max(i - 1, 0), j), r = g.c(std::min(i, nx - 1), j);
      const double wl = i > 0 ? ap_.Vc[l] * g.dx[i - 1] : 0.0, wr = i < nx ? ap_.Vc[r] * g.dx[i] : 0.0;
      f_.rho_u[g.fx(i, j)] = face_rho(l, r, wl, wr);
    }
  });
  for_rows(ny + 1, long(nx) * ny, [&](int j) {
    for (int i = 0; i < nx; ++i) {
      const int b = g.c(i, std::max(j - 1, 0)), t = g.c(i, std::min(j, ny - 1));
      const double wb = j > 0 ? ap_.Vc[b] * g.dy[j - 1] : 0.0, wt = j < ny ? ap_.Vc[t] * g.dy[j] : 0.0;
      f_.rho_v[g.fy(i, j)] = face_rho(b, t, wb, wt);
    }
  });
}

void Flume::predict(double dt) {
  const long cells = grid_.cells();
  for_span(long(au_.size()), cells, [&](long k0, long k1) { std::fill(au_.begin() + k0, au_.begin() + k1, 0.0); });
  for_span(long(av_.size()), cells, [&](long k0, long k1) { std::fill(av_.begin() + k0, av_.begin() + k1, 0.0); });
  if (!porous_) {
    for (const auto& t : terms_) t->add(*this, au_, av_);
  } else {
    // the terms scaled by gamma / lambda in the pores apart (porous.hpp); the sum is the same outside
    au_rest_.assign(au_.size(), 0.0);
    av_rest_.assign(av_.size(), 0.0);
    for (const auto& t : terms_)
      if (t->scaled_in_pores())
        t->add(*this, au_rest_, av_rest_);
      else
        t->add(*this, au_, av_);
  }
  // the clear-water predictor everywhere (with porous zones the two parts summed here); the
  // faces in the pores are then redone from it (Porous::predict)
  const double* ru = porous_ ? au_rest_.data() : nullptr;
  const double* rv = porous_ ? av_rest_.data() : nullptr;
  for_span(long(f_.u.size()), cells, [&](long k0, long k1) {
    for (long k = k0; k < k1; ++k) f_.u[k] += dt * (au_[k] + (ru ? ru[k] : 0.0));
  });
  for_span(long(f_.v.size()), cells, [&](long k0, long k1) {
    for (long k = k0; k < k1; ++k) f_.v[k] += dt * (av_[k] + (rv ? rv[k] : 0.0));
  });
  if (porous_) {
    porous_->predict(f_.u, au_rest_, dt, true);
    porous_->predict(f_.v, av_rest_, dt, false);
  }
  apply_velocity_boundaries(f_.u, f_.v);
}

// Normal velocity on the sides: 0 on a wall (a moving wall, later, sets its own), the inner
// neighbour's on an open side (zero gradient; the projection then lets the flow through).
void Flume::apply_velocity_boundaries(std::vector<double>& u, std::vector<double>& v) const {
  for (const auto& b : sides_) b->normal_velocity(*this, b->faces().vertical() ? u : v);
  const long cells = grid_.cells();
  for_span(long(u.size()), cells, [&](long k0, long k1) {
    for (long k = k0; k < k1; ++k)
      if (ap_.Ax[k] == 0.0) u[k] = 0.0;
  });
  for_span(long(v.size()), cells, [&](long k0, long k1) {
    for (long k = k0; k < k1; ++k)
      if (ap_.Ay[k] == 0.0) v[k] = 0.0;
  });
}

void Flume::project(double dt) {
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny;
  const bool open_l = sides_[kLeft]->fixes_pressure(), open_r = sides_[kRight]->fixes_pressure();
  const bool open_b = sides_[kBottom]->fixes_pressure(), open_t = sides_[kTop]->fixes_pressure();
  // Each cell gathers its four faces (rows independent): k_f = A len / (rho_f d) couples it to
  // the neighbour, or to p = 0 outside an open side; b = the net inflow of u*.
  // in a porous zone the correction's gradient carries beta = s / (1 + dt R) (porous.hpp)
  const double* bx = porous_ ? porous_->beta_x().data() : nullptr;
  const double* by = porous_ ? porous_->beta_y().data() : nullptr;
  auto kx = [&](int i, int j) {
    const int k = g.fx(i, j);
    return ap_.Ax[k] * g.dy[j] * (bx ? bx[k] : 1.0) / (f_.rho_u[k] * g.dxu[i]);
  };
  auto ky = [&](int i, int j) {
    const int k = g.fy(i, j);
    return ap_.Ay[k] * g.dx[i] * (by ? by[k] : 1.0) / (f_.rho_v[k] * g.dyv[j]);
  };
  for_rows(ny, long(nx) * ny, [&](int j) {
    double ke_before = 0;  // the east face's coefficient of the cell before: this cell's west face's
    for (int i = 0; i < nx; ++i) {
      const int c = g.c(i, j);
      const int w = g.fx(i, j), e = g.fx(i + 1, j), s = g.fy(i, j), n = g.fy(i, j + 1);
      b_[c] =
          (ap_.Ax[w] * f_.u[w] - ap_.Ax[e] * f_.u[e]) * g.dy[j] + (ap_.Ay[s] * f_.v[s] - ap_.Ay[n] * f_.v[n]) * g.dx[i];
      const double kw = i > 0 ? ke_before : ap_.Ax[w] == 0.0 || !open_l ? 0.0 : kx(i, j);
      const double ke = ap_.Ax[e] == 0.0 || (i == nx - 1 && !open_r) ? 0.0 : kx(i + 1, j);
      ke_before = ke;
      const double ks = ap_.Ay[s] == 0.0 || (j == 0 && !open_b) ? 0.0 : ky(i, j);
      const double kn = ap_.Ay[n] == 0.0 || (j == ny - 1 && !open_t) ? 0.0 : ky(i, j + 1);
      A_.d[c] = kw + ke + ks + kn;
      A_.e[c] = i < nx - 1 ? ke : 0.0;
      A_.n[c] = j < ny - 1 ? kn : 0.0;
    }
  });
  bool fixed_level = false;
  for (int j = 0; j < ny && !fixed_level; ++j)
    fixed_level = (open_l && ap_.Ax[g.fx(0, j)] > 0) || (open_r && ap_.Ax[g.fx(nx, j)] > 0);
  for (int i = 0; i < nx && !fixed_level; ++i)
    fixed_level = (open_b && ap_.Ay[g.fy(i, 0)] > 0) || (open_t && ap_.Ay[g.fy(i, ny)] > 0);
  // the volume sources: the cell's net outflow is to be their rate
  double net_source = 0;
  for (std::size_t m = 0; m < src_cell_.size(); ++m) {
    b_[std::size_t(src_cell_[m])] += src_rate_[m];
    net_source += src_rate_[m];
  }
  // b = -div(u*)/dt: the cell's net inflow over dt
  for_span(long(b_.size()), long(nx) * ny, [&](long k0, long k1) {
    for (long k = k0; k < k1; ++k) b_[k] /= dt;
  });
  A_.singular = !fixed_level;
  if (A_.singular && std::abs(net_source) > 1e-12)
    throw cosim::RunError(fmt::format(
        "t = {:.6g} s: the volume sources put {:.3g} m^2/s into a closed domain, where incompressible water and air "
        "cannot take it (the pressure equation has no solution; open a side)",
        t_, net_source));
  SolveStats st;
  try {
    st = poisson_.solve(A_, b_, f_.p, cfg_.numerics.poisson_tol, cfg_.numerics.poisson_max_iter);
  } catch (const std::runtime_error& e) {
    throw cosim::RunError(fmt::format("t = {:.6g} s, step {}: {}", t_, log_.step + 1, e.what()));
  }
  if (!st.finite)
    throw cosim::RunError(fmt::format("t = {:.6g} s, step {}: the pressure equation is not finite: {}", t_,
                                      log_.step + 1, first_non_finite()));
  log_.poisson_iterations = st.iterations;
  log_.poisson_residual = st.residual;
  log_.poisson_seconds = st.seconds;
  log_.poisson_at_floor = st.at_floor;
  log_.poisson_floor = st.floor;
}

void Flume::correct(double dt) {
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny;
  const auto& p = f_.p;
  const long cells = long(nx) * ny;
  const double* bx = porous_ ? porous_->beta_x().data() : nullptr;
  const double* by = porous_ ? porous_->beta_y().data() : nullptr;
  for_rows(ny, cells, [&](int j) {
    for (int i = 0; i <= nx; ++i) {
      const int k = g.fx(i, j);
      if (ap_.Ax[k] == 0.0) continue;
      double pl, pr;
      if (i > 0 && i < nx) {
        pl = p[g.c(i - 1, j)];
        pr = p[g.c(i, j)];
      } else if (sides_[i == 0 ? kLeft : kRight]->fixes_pressure()) {
        pl = i == 0 ? 0.0 : p[g.c(nx - 1, j)];
        pr = i == 0 ? p[g.c(0, j)] : 0.0;
      } else {
        continue;
      }
      f_.u[k] -= dt * (bx ? bx[k] : 1.0) * (pr - pl) / (f_.rho_u[k] * g.dxu[i]);
    }
  });
  for_rows(ny + 1, cells, [&](int j) {
    for (int i = 0; i < nx; ++i) {
      const int k = g.fy(i, j);
      if (ap_.Ay[k] == 0.0) continue;
      double pb, pt;
      if (j > 0 && j < ny) {
        pb = p[g.c(i, j - 1)];
        pt = p[g.c(i, j)];
      } else if (sides_[j == 0 ? kBottom : kTop]->fixes_pressure()) {
        pb = j == 0 ? 0.0 : p[g.c(i, ny - 1)];
        pt = j == 0 ? p[g.c(i, 0)] : 0.0;
      } else {
        continue;
      }
      f_.v[k] -= dt * (by ? by[k] : 1.0) * (pt - pb) / (f_.rho_v[k] * g.dyv[j]);
    }
  });
}

// ---------------------------------------------------------------------------------------------
// Set-up and diagnostics.

void Flume::init_water() {
  const Grid& g = grid_;
  const InitialWater& w = cfg_.water_init;
  constexpr int kSamples = 64;  // sub-cell samples of a curved initial surface
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const int c = g.c(i, j);
      const double A = g.dx[i] * g.dy[j];
      double water = 0;  // water area in the whole rectangle
      if (w.has_level) {
        const int ns = w.amplitude == 0 ? 1 : kSamples;
        for (int s = 0; s < ns; ++s) {
          const double x = g.xf[i] + (s + 0.5) * g.dx[i] / ns;
          const double eta = w.level + w.amplitude * std::cos(2 * M_PI * (x - w.x_crest) / w.wavelength);
          water += std::clamp(eta - g.yf[j], 0.0, g.dy[j]) * g.dx[i] / ns;
        }
      }
      for (const auto& b : w.boxes) {
        const double ox = std::max(0.0, std::min(b[1], g.xf[i + 1]) - std::max(b[0], g.xf[i]));
        const double oy = std::max(0.0, std::min(b[3], g.yf[j + 1]) - std::max(b[2], g.yf[j]));
        water += ox * oy;
      }
      water = std::min(water, A);
      const double Vc = ap_.Vc[c];
      // the solid of a cut cell lies below the water (a bed), so the open part holds water - solid
      f_.F[c] = Vc > 0 ? std::clamp((water - (1 - Vc) * A) / (Vc * A), 0.0, 1.0) : 0.0;
      if (f_.F[c] < cfg_.numerics.vof_clip) f_.F[c] = 0;
      if (f_.F[c] > 1 - cfg_.numerics.vof_clip) f_.F[c] = 1;
    }
}

// Hydrostatic pressure in the discrete form the projection balances: p = 0 on the top face,
// p_{j-1} = p_j + rho_f |g| dy between centres. The first solve then starts converged for water
// at rest.
void Flume::init_pressure() {
  const Grid& g = grid_;
  const double gy = -cfg_.gravity[1];
  // Below a solid (the caisson over its porous mound) the column's water is the neighbouring
  // column's: the pressure continues from the open cell beside it at the same height.
  for (int i = 0; i < g.nx; ++i) {
    double p = 0;
    bool below_solid = false;
    for (int j = g.ny - 1; j >= 0; --j) {
      p += f_.rho_v[g.fy(i, j + 1)] * gy * g.dyv[j + 1];
      if (ap_.Vc[g.c(i, j)] == 0) {
        below_solid = true;
        f_.p[g.c(i, j)] = 0.0;
        continue;
      }
      if (below_solid && i > 0 && ap_.Vc[g.c(i - 1, j)] > 0) {
        p = f_.p[g.c(i - 1, j)];
        below_solid = false;
      }
      f_.p[g.c(i, j)] = p;
    }
  }
}

double Flume::water_volume() const {
  const Grid& g = grid_;
  return sum_rows(g.ny, g.cells(), [&](int j) {
    double s = 0;
    for (int i = 0; i < g.nx; ++i) {
      const int c = g.c(i, j);
      s += f_.F[c] * ap_.Vc[c] * g.dx[i];
    }
    return s * g.dy[j];
  });
}

double Flume::courant(double dt, double air_weight) const {
  const Grid& g = grid_;
  const auto& F = f_.F;
  const bool weigh = air_weight != 1.0;  // else the faces' phase is not looked up
  auto air = [&](int c) { return weigh && F[c] < kAirF; };
  // The open fraction of a tiny cut cell is floored so that it does not stop the run (clipping,
  // which is logged, catches what it lets through).
  auto vol = [&](int i, int j, double h) { return std::max(ap_.Vc[g.c(i, j)], 0.2) * h; };
  const double cx = max_rows(g.ny, g.cells(), 0.0, [&](int j) {
    double co = 0;
    for (int i = 0; i <= g.nx; ++i) {
      const int k = g.fx(i, j);
      const double a = std::abs(f_.u[k]) * ap_.Ax[k];
      if (a == 0) continue;
      double h = kInf;
      bool in_air = true;
      if (i > 0) h = std::min(h, vol(i - 1, j, g.dx[i - 1])), in_air = in_air && air(g.c(i - 1, j));
      if (i < g.nx) h = std::min(h, vol(i, j, g.dx[i])), in_air = in_air && air(g.c(i, j));
      co = std::max(co, (in_air ? air_weight : 1.0) * a / h);
    }
    return co;
  });
  const double cy = max_rows(g.ny + 1, g.cells(), 0.0, [&](int j) {
    double co = 0;
    for (int i = 0; i < g.nx; ++i) {
      const int k = g.fy(i, j);
      const double a = std::abs(f_.v[k]) * ap_.Ay[k];
      if (a == 0) continue;
      double h = kInf;
      bool in_air = true;
      if (j > 0) h = std::min(h, vol(i, j - 1, g.dy[j - 1])), in_air = in_air && air(g.c(i, j - 1));
      if (j < g.ny) h = std::min(h, vol(i, j, g.dy[j])), in_air = in_air && air(g.c(i, j));
      co = std::max(co, (in_air ? air_weight : 1.0) * a / h);
    }
    return co;
  });
  return std::max(cx, cy) * dt;
}

bool Flume::state_is_finite() const {
  auto zero_if_finite = [](const std::vector<double>& a) {
    return sum_rows(int((a.size() + 4095) / 4096), long(a.size()), [&](int q) {
      double z = 0;
      for (std::size_t k = std::size_t(q) * 4096, k1 = std::min(a.size(), k + 4096); k < k1; ++k) z += a[k] * 0.0;
      return z;
    });
  };
  return zero_if_finite(f_.F) + zero_if_finite(f_.p) + zero_if_finite(f_.u) + zero_if_finite(f_.v) == 0.0;
}

std::string Flume::first_non_finite() const {
  const Grid& g = grid_;
  for (const auto& [name, a] : {std::pair{"F", &f_.F}, std::pair{"p", &f_.p}, std::pair{"rho", &f_.rho}})
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        if (!std::isfinite((*a)[g.c(i, j)]))
          return fmt::format("{} = {} in the cell i {}, j {} (x {:.6g} m, y {:.6g} m)", name, (*a)[g.c(i, j)], i, j,
                             g.xc[i], g.yc[j]);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i <= g.nx; ++i)
      if (!std::isfinite(f_.u[g.fx(i, j)]))
        return fmt::format("u = {} at the x-face i {}, j {} (x {:.6g} m, y {:.6g} m)", f_.u[g.fx(i, j)], i, j, g.xf[i],
                           g.yc[j]);
  for (int j = 0; j <= g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      if (!std::isfinite(f_.v[g.fy(i, j)]))
        return fmt::format("v = {} at the y-face i {}, j {} (x {:.6g} m, y {:.6g} m)", f_.v[g.fy(i, j)], i, j, g.xc[i],
                           g.yf[j]);
  return {};
}

void Flume::cell_velocity(std::vector<double>& uc, std::vector<double>& vc) const {
  uc.resize(grid_.cells());
  vc.resize(grid_.cells());
  for (int j = 0; j < grid_.ny; ++j)
    for (int i = 0; i < grid_.nx; ++i) {
      const int c = grid_.c(i, j);
      uc[c] = 0.5 * (f_.u[grid_.fx(i, j)] + f_.u[grid_.fx(i + 1, j)]);
      vc[c] = 0.5 * (f_.v[grid_.fy(i, j)] + f_.v[grid_.fy(i, j + 1)]);
    }
}

}  // namespace flume
