#include "pack.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

#include "panels.hpp"
#include "scenes.hpp"
#include "superquadric.hpp"

namespace dem {

double profile_height(const MoundProfile& m, double x) {
  if (x <= m.toe_x0() || x >= m.toe_x1()) return m.base_level;
  if (x < m.crest_x0) return m.front_slope > 0 ? m.base_level + (x - m.toe_x0()) / m.front_slope : m.crest_level;
  if (x <= m.crest_x1()) return m.crest_level;
  return m.back_slope > 0 ? m.base_level + (m.toe_x1() - x) / m.back_slope : m.crest_level;
}

namespace {

/// Whether (px, py) lies inside particle i.
bool inside(const Particles& p, std::size_t i, double px, double py) {
  const double dx = px - p.x[i], dy = py - p.y[i];
  if (dx * dx + dy * dy > p.radius[i] * p.radius[i]) return false;
  if (!p.shapes.is_sq(i)) return true;
  const auto q = static_cast<std::size_t>(p.shapes.of_particle[i]);
  const double c = std::cos(p.theta[i]), s = std::sin(p.theta[i]);
  const double u = c * dx + s * dy, v = -s * dx + c * dy;
  const double n = p.shapes.n[q];
  return std::pow(std::abs(u) / p.shapes.a[q], n) + std::pow(std::abs(v) / p.shapes.b[q], n) <= 1.0;
}

/// A free stone's shape and the scene's stones: appended to `s`.
struct Stone {
  double x, y, theta, a, b, n;
  std::uint8_t flags;
};

std::size_t add_stone(Scene& s, const Stone& t, int mat) {
  if (t.n == 2.0 && t.a == t.b) return s.add_disc(t.x, t.y, 2 * t.a, mat, t.flags);
  return s.add_superquadric(t.x, t.y, t.theta, t.a, t.b, t.n, mat, t.flags);
}

Stone stone_of(const Particles& p, std::size_t i) {
  Stone t{p.x[i], p.y[i], p.theta[i], p.radius[i], p.radius[i], 2.0, p.flags[i]};
  if (p.shapes.is_sq(i)) {
    const auto q = static_cast<std::size_t>(p.shapes.of_particle[i]);
    t.a = p.shapes.a[q], t.b = p.shapes.b[q], t.n = p.shapes.n[q];
  }
  return t;
}

Scene empty_like(const Scene& base) {
  Scene s;
  s.settings = base.settings;
  s.materials = base.materials;
  s.laws = base.laws;
  return s;
}

/// The kinetic energy (translation + rotation) of particle i, J per thickness.
double stone_energy(const Particles& p, std::size_t i) {
  double e = 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
  if (p.inv_inertia[i] > 0) e += 0.5 * p.omega[i] * p.omega[i] / p.inv_inertia[i];
  return e;
}

/// The kinetic energy of the free stones (not the bodies) per free stone, J per thickness.
double free_energy_per_stone(const Simulation& sim) {
  const Particles& p = sim.particles();
  double e = 0;
  long free = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.inv_mass[i] != 0.0) e += stone_energy(p, i), ++free;
  return free > 0 ? e / double(free) : 0.0;
}

/// The largest kinetic energy (J) of a free stone: a mean over the stones hides one that starts to
/// roll (on the paper's mound, one stone at 640 times the mean's threshold).
double largest_free_energy(const Simulation& sim) {
  const Particles& p = sim.particles();
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.inv_mass[i] != 0.0 && p.body[i] < 0) e = std::max(e, stone_energy(p, i));
  return e;
}

/// Step until the kinetic energy per free stone, averaged over a window of `hold` seconds (one
/// value per 1 ms of simulated time; hold 0: one value), is below `threshold` and `also()` holds
/// at the window's end, after a minimum of `min_time`, or `max_time` passed; `every_ms()` runs
/// once per 1 ms. Returns the time run; `rested` says whether it got there. With `each_stone`,
/// every free stone's own kinetic energy must stay below `threshold` at every value of the window
/// instead (the largest, not the mean: at rest stone by stone).
/// With `damping` beta > 0 every free velocity (stones, bodies and their members) is divided by
/// 1 + beta dt after each step: viscous damping -beta m v, which leaves the equilibrium as it is.
/// With `still_water` the caisson's panels carry the still-water pressure where it is, set before each step.
struct SettleHooks {
  std::function<void()> every_ms;
  std::function<bool()> also;
  double damping = 0;
  bool still_water = false;
  bool each_stone = false;
};

/// One step; with still water on the panels, their pressures first, where the caisson is now.
void step_once(Simulation& sim, bool still_water) {
  if (still_water) {
    const Settings& st = sim.scene().settings;
    still_water_pressure(sim.panel_load(), sim.bodies(), st.still_water_level,
                         st.water_density * std::hypot(st.gx, st.gy));
  }
  sim.step();
}

double settle(Simulation& sim, double threshold, double min_time, double max_time, double hold, bool& rested,
              const SettleHooks& hooks = {}) {
  const auto& [every_ms, also, damping, still_water, each_stone] = hooks;
  const double t0 = sim.time(), dt = sim.dt();
  const long every = std::max(1L, std::lround(1e-3 / dt));
  const long window = std::max(1L, std::lround(hold / 1e-3));
  const double keep = 1.0 / (1.0 + damping * dt);
  Particles& p = sim.scene().particles;
  Bodies& b = sim.scene().bodies;
  double sum = 0;
  long count = 0;
  for (long k = 1;; ++k) {
    step_once(sim, still_water);
    if (damping > 0) {
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.inv_mass[i] > 0 || p.body[i] >= 0) p.vx[i] *= keep, p.vy[i] *= keep, p.omega[i] *= keep;
      for (std::size_t j = 0; j < b.size(); ++j) b.vx[j] *= keep, b.vy[j] *= keep, b.omega[j] *= keep;
    }
    if (k % every) continue;
    if (every_ms) every_ms();
    const double t = sim.time() - t0;
    rested = false;
    if (t >= max_time) return t;
    const double e = each_stone ? largest_free_energy(sim) : free_energy_per_stone(sim);
    sum = each_stone ? std::max(sum, e) : sum + e, ++count;
    if (count < window) continue;
    const double energy = each_stone ? sum : sum / double(count);
    if (t >= min_time && energy < threshold && (!also || also())) return rested = true, t;
    sum = 0, count = 0;
  }
}

/// The deposit ends when the kinetic energy per stone first falls below this x the rest threshold
/// (what is above the profile goes; the rest settles again); the pack is at rest when its mean over
/// kHold seconds is below the threshold.
constexpr double kDepositFactor = 10.0, kHold = 0.05;
/// After the damped settling, the pack runs this long without the damping and must still be at rest.
constexpr double kCheck = 0.1;
/// Every stone at rest: over kCheck seconds undamped no point of a free stone moves farther than
/// this x d50 from where it started (checked each 1 ms).
constexpr double kCreep = 2e-3;

/// The caisson's base on the highest bounding circle of the stones under it.
void place_caisson(Scene& t, const PackSpec& sp, PackResult& res, const std::function<void(const std::string&)>& log) {
  const PackCaisson& c = sp.caisson;
  const Particles& p = t.particles;
  double y0 = sp.mound.crest_level;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.x[i] + p.radius[i] > c.x0 && p.x[i] - p.radius[i] < c.x0 + c.width) y0 = std::max(y0, p.y[i] + p.radius[i]);
  const double cx = c.x0 + 0.5 * c.width + c.cog_dx, cy = y0 + 0.5 * c.height + c.cog_dy;
  const double inertia = c.inertia > 0 ? c.inertia : c.mass * (c.width * c.width + c.height * c.height) / 12;
  res.caisson =
      add_rectangle_body(t, c.name, c.x0, y0, c.width, c.height, c.diameter, c.material, c.mass, cx, cy, inertia);
  res.caisson_y0 = y0;
  res.caisson_drawn = {cx, c.drawn_y0 + 0.5 * c.height + c.cog_dy, 0.0};
  log(fmt::format("pack: caisson '{}' ({} kg) set with its base at y {:.5g} m (the highest stone under it)", c.name,
                  c.mass, y0));
}

/// The caisson's panels where it was set (settle() gives them the still water where it is, each step).
PanelLoad caisson_panels(const Simulation& sim, const PackCaisson& c, const PackResult& res) {
  std::vector<double> px, py;
  rectangle_outline(c.x0, res.caisson_y0, c.width, c.height, px, py);
  return attach_panels(sim.bodies(), res.caisson, cut_outline(px, py, c.edges, c.panel_dx, c.panel_dy));
}

/// The simulation's scene as it is now, with the tangential springs of its contacts, to go on in a
/// new Simulation (the particles keep their indices; the search's warm starts are not kept).
Scene scene_now(const Simulation& sim) {
  Scene s = sim.scene();
  s.springs.clear(), s.wall_springs.clear();
  const NeighborList& nl = sim.neighbors();
  auto pairs = [&](const auto& list, const std::vector<int>& other, std::vector<Scene::Spring>& out) {
    for (std::size_t k = 0; k < list.size(); ++k)
      if (list.e_s[k] != 0.0) out.push_back({list.i[k], other[k], list.e_s[k]});
  };
  pairs(nl.discs, nl.discs.j, s.springs), pairs(nl.sq_sq, nl.sq_sq.j, s.springs);
  pairs(nl.sq_disc, nl.sq_disc.j, s.springs);
  pairs(nl.walls, nl.walls.w, s.wall_springs), pairs(nl.sq_walls, nl.sq_walls.w, s.wall_springs);
  return s;
}

/// 3b. Every stone at rest, not only the mound on average: one stone can rock on its rounded
/// corners like a rocking chair (no rolling resistance damps it; in the small test mound one rocked
/// 0.07 rad with a period of 0.2 s for seconds) or creep at its friction limit while the mean
/// energy is far below the threshold. Rounds of: kCheck seconds undamped, in which no point of a
/// free stone may move farther than kCreep d50 from its start (checked each 1 ms); else damped
/// (sp.damping) until every free stone's energy stays below the threshold for kHold, and checked
/// again; for at most sp.max_time (a stage of its own; the last check may end it up to kCheck
/// later). With a caisson, settle_caisson then judges the rest again (the stones' largest energy
/// and the caisson's speed). Viscous damping leaves the equilibria as they are; it only ends the
/// motion about them.
void settle_stones(Simulation& sim, const PackSpec& sp, PackResult& res,
                   const std::function<void(const std::string&)>& log) {
  const Particles& q = sim.particles();
  double spent = 0;
  for (int round = 1; spent < sp.max_time; ++round) {
    // the largest excursion of any point of a free stone from where it starts, each 1 ms (a
    // stone that rocks back to its start by the end is caught on the way): |dx| + |dtheta| R
    const std::vector<double> x = q.x, y = q.y, th = q.theta;
    const long steps = std::lround(kCheck / sim.dt()), every = std::max(1L, std::lround(1e-3 / sim.dt()));
    double moved = 0;
    std::size_t worst = 0;
    for (long n = 1; n <= steps; ++n) {
      sim.step();
      if (n % every && n < steps) continue;
      for (std::size_t i = 0; i < q.size(); ++i)
        if (q.inv_mass[i] > 0 && q.body[i] < 0)
          if (const double d = std::hypot(q.x[i] - x[i], q.y[i] - y[i]) + std::abs(q.theta[i] - th[i]) * q.radius[i];
              d > moved)
            moved = d, worst = i;
    }
    spent += double(steps) * sim.dt();
    res.at_rest = moved < kCreep * sp.d50;
    if (res.at_rest) {
      res.settle_time += spent;
      log(fmt::format(
          "pack: every stone at rest: no point of one moved more than {:.3g} mm in {} s undamped (allowed {:.3g})",
          1e3 * moved, kCheck, 1e3 * kCreep * sp.d50));
      return;
    }
    if (sp.damping == 0) break;
    log(fmt::format(
        "pack: round {}: a point of stone {} (x {:.4g}, y {:.4g} m) moved {:.3g} mm in {} s undamped (allowed "
        "{:.3g}): damped ({} 1/s) until every stone is at rest",
        round, worst, q.x[worst], q.y[worst], 1e3 * moved, kCheck, 1e3 * kCreep * sp.d50, sp.damping));
    if (spent >= sp.max_time) break;
    bool rested = false;
    spent +=
        settle(sim, res.rest_threshold, kHold, sp.max_time - spent, kHold, rested, {{}, {}, sp.damping, false, true});
  }
  res.settle_time += spent;
  log("pack: NOT every stone at rest within dem.pack.max_time");
}

/// 4. The caisson set on the settled mound and settled with it under its weight and the still
/// water: damped (sp.damping) until at rest, then kCheck seconds without damping, at whose end it
/// must still be at rest (else damped again, until sp.max_time).
void settle_caisson(std::unique_ptr<Simulation>& sim, const PackSpec& sp, PackResult& res,
                    const std::function<void(const std::string&)>& log) {
  Scene u = scene_now(*sim);
  place_caisson(u, sp, res, log);
  sim = std::make_unique<Simulation>(std::move(u));
  const Settings& st = sim->scene().settings;
  const bool water = std::isfinite(st.still_water_level);
  if (water) sim->panel_load() = caisson_panels(*sim, sp.caisson, res);
  const auto k = std::size_t(res.caisson);
  const Bodies& b = sim->bodies();
  // the farthest point of the caisson from its centre of gravity: a corner of the rectangle
  const double hx = 0.5 * sp.caisson.width + std::abs(sp.caisson.cog_dx);
  const double hy = 0.5 * sp.caisson.height + std::abs(sp.caisson.cog_dy), reach = std::hypot(hx, hy);
  const double y_set = b.y[k];
  const long window = std::lround(kHold / 1e-3);
  std::vector<double> speeds;  // the caisson's largest point speed per 1 ms, the last kHold seconds
  auto trace = [&] {
    const double t = sim->time();
    res.caisson_trace.insert(res.caisson_trace.end(), {t, b.x[k], b.y[k], b.theta[k], b.vx[k], b.vy[k], b.omega[k]});
    speeds.push_back(std::hypot(b.vx[k], b.vy[k]) + std::abs(b.omega[k]) * reach);
    if (long(speeds.size()) > window) speeds.erase(speeds.begin());
    if (std::lround(t * 1e3) % 100 == 0)
      log(fmt::format(
          "pack: t {:.2f} s: caisson dy {:+.4f} mm, theta {:+.4f} mrad, v ({:+.2e}, {:+.2e}) m/s, "
          "omega {:+.2e} rad/s; stones {:.3g} J each",
          t, 1e3 * (b.y[k] - y_set), 1e3 * b.theta[k], b.vx[k], b.vy[k], b.omega[k], free_energy_per_stone(*sim)));
  };
  auto still = [&] {
    return long(speeds.size()) == window && *std::max_element(speeds.begin(), speeds.end()) < sp.caisson_rest_speed;
  };
  const long every = std::max(1L, std::lround(1e-3 / sim->dt()));
  for (int round = 1; sim->time() < sp.max_time; ++round) {
    const double damped = settle(*sim, res.rest_threshold, kHold, sp.max_time - sim->time(), kHold, res.at_rest,
                                 {trace, still, sp.damping, water, true});
    if (sp.damping == 0) break;
    log(fmt::format("pack: {} with the settling damping {} 1/s after {:.3g} s (round {}); then {} s without it",
                    res.at_rest ? "at rest" : "NOT at rest", sp.damping, damped, round, kCheck));
    double sum = 0;
    long count = 0;
    const long steps = std::lround(kCheck / sim->dt());
    for (long n = 1; n <= steps; ++n) {
      step_once(*sim, water);
      if (n % every) continue;
      trace();
      if (double(n) * sim->dt() > kCheck - kHold) sum = std::max(sum, largest_free_energy(*sim)), ++count;
    }
    res.at_rest = count > 0 && sum < res.rest_threshold && still();
    if (res.at_rest) break;
    log(
        fmt::format("pack: moving again without the damping (the fastest stone {:.3g} J, the caisson's fastest point "
                    "{:.3g} m/s)",
                    sum, *std::max_element(speeds.begin(), speeds.end())));
  }
  res.settle_time += sim->time();
  res.caisson_speed = speeds.empty() ? 0.0 : *std::max_element(speeds.begin(), speeds.end());
  res.caisson_energy =
      0.5 * b.mass[k] * (b.vx[k] * b.vx[k] + b.vy[k] * b.vy[k]) + 0.5 * b.inertia[k] * b.omega[k] * b.omega[k];
  res.caisson_at_rest = res.at_rest;
  const double drop = y_set - b.y[k], g = std::hypot(st.gx, st.gy);
  log(
      fmt::format("pack: caisson settled by {:.4g} mm, turned {:+.4g} mrad; at the end its fastest point moves at "
                  "{:.3g} m/s at most over the last {} s (at rest below {:.3g}), kinetic energy {:.3g} J = {:.2g} of "
                  "m g x settlement",
                  1e3 * drop, 1e3 * b.theta[k], res.caisson_speed, kHold, sp.caisson_rest_speed, res.caisson_energy,
                  res.caisson_energy / (b.mass[k] * g * std::max(drop, 1e-12))));
}

}  // namespace

double trapezoid_porosity(const Particles& p, const MoundProfile& m, double h) {
  const double x0 = m.toe_x0(), x1 = m.toe_x1();
  const long nx = std::lround(std::ceil((x1 - x0) / h)), ny = std::lround(std::ceil(m.height() / h));
  // the particles near each column of cells, by their bounding circles
  long solid = 0, cells = 0;
  std::vector<std::size_t> near;
  for (long ix = 0; ix < nx; ++ix) {
    const double px = x0 + (ix + 0.5) * h, top = profile_height(m, px);
    near.clear();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.body[i] < 0 && std::abs(p.x[i] - px) <= p.radius[i]) near.push_back(i);
    for (long iy = 0; iy < ny; ++iy) {
      const double py = m.base_level + (iy + 0.5) * h;
      if (py > top) break;
      ++cells;
      for (std::size_t i : near)
        if (inside(p, i, px, py)) {
          ++solid;
          break;
        }
    }
  }
  return cells ? 1.0 - double(solid) / double(cells) : 0.0;
}

PackResult pack_mound(const Scene& base, const PackSpec& sp, const std::function<void(const std::string&)>& log) {
  const MoundProfile& m = sp.mound;
  const auto wall0 = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); };
  std::mt19937_64 rng(sp.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto draw_d = [&] {
    if (!sp.lognormal) return sp.d_min + (sp.d_max - sp.d_min) * unit(rng);
    std::normal_distribution<double> ln(std::log(sp.d50), sp.sigma_ln);
    for (;;)
      if (const double d = std::exp(ln(rng)); d >= sp.d_min && d <= sp.d_max) return d;
  };
  // Stones: area-equivalent diameter d, A = pi d^2 / 4 = a b k(n) with b = r a.
  std::vector<Stone> stones;
  double area_sum = 0, r_max = 0;
  const double x0 = m.toe_x0(), x1 = m.toe_x1(), width = x1 - x0;
  const double rho = base.materials[std::size_t(sp.material)].density;
  const double a50 = std::numbers::pi * sp.d50 * sp.d50 / 4;
  // stones to fill the toe-to-toe box to the crest at a porosity of 0.2, times `fill`
  const auto wanted = static_cast<std::size_t>(std::ceil(sp.fill * width * (m.height() + 0.5 * sp.d50) * 0.8 / a50));
  while (stones.size() < wanted) {
    const double d = draw_d(), r = sp.aspect_min + (sp.aspect_max - sp.aspect_min) * unit(rng);
    const double n = sp.n_min + (sp.n_max - sp.n_min) * unit(rng);
    const double k = sq::area(1.0, 1.0, n), A = std::numbers::pi * d * d / 4;
    const double a = std::sqrt(A / (k * r)), b = r * a;
    stones.push_back({0, 0, 2 * std::numbers::pi * unit(rng), a, b, n, 0});
    area_sum += A;
    r_max = std::max(r_max, (n == 2.0 && a == b) ? a : sq::bounding_radius(a, b, n));
  }
  // lattice above the bed, between the side walls
  const double pitch = 2.05 * r_max;
  const auto cols = std::max<long>(1, std::lround(std::floor(width / pitch)));
  for (std::size_t k = 0; k < stones.size(); ++k) {
    const long row = long(k) / cols, col = long(k) % cols;
    const double jitter = 0.02 * pitch * (unit(rng) - 0.5);
    stones[k].x = x0 + (col + 0.5) * (width / double(cols)) + jitter;
    stones[k].y = m.base_level + (row + 0.5) * pitch;
  }
  const double top = m.base_level + (double(stones.size()) / double(cols) + 1) * pitch;
  const double m50 = rho * base.settings.thickness * a50, g = std::hypot(base.settings.gx, base.settings.gy);
  PackResult res;
  res.generated = stones.size();
  res.rest_threshold = sp.rest_energy * m50 * g * sp.d50;
  res.bed_x0 = x0 - 2 * sp.d50, res.bed_x1 = x1 + 2 * sp.d50;
  log(fmt::format(
      "pack: {} stones (area-equivalent d {:.4g} .. {:.4g} m, {}; b/a {:.3g} .. {:.3g}; n {:.3g} .. {:.3g}; "
      "seed {}) on a {}-column lattice of pitch {:.4g} m between x {:.6g} and {:.6g} m, up to y {:.4g} m",
      stones.size(), sp.d_min, sp.d_max, sp.lognormal ? "log-normal" : "uniform", sp.aspect_min, sp.aspect_max,
      sp.n_min, sp.n_max, sp.seed, cols, pitch, x0, x1, top));

  // 1. deposit between side walls on the bed
  Scene s = empty_like(base);
  s.add_wall(x0, top + pitch, x0, m.base_level, sp.wall_material);
  s.add_wall(res.bed_x0, m.base_level, res.bed_x1, m.base_level, sp.wall_material);
  s.add_wall(x1, m.base_level, x1, top + pitch, sp.wall_material);
  for (const Stone& t : stones) add_stone(s, t, sp.material);
  auto sim = std::make_unique<Simulation>(std::move(s));
  const double fall = std::sqrt(2 * (top - m.base_level) / g);
  res.deposit_time = settle(*sim, kDepositFactor * res.rest_threshold, fall, sp.max_time, 0.0, res.at_rest);
  log(fmt::format("pack: deposited in {:.3g} s simulated ({:.3g} s wall), {:.3g} J per stone", res.deposit_time,
                  seconds(), free_energy_per_stone(*sim)));

  // 2. fix the bottom layer, trim to the profile, take the side walls away, settle again
  Scene t = empty_like(base);
  t.add_wall(res.bed_x0, m.base_level, res.bed_x1, m.base_level, sp.wall_material);
  const Particles& p = sim->particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.y[i] > profile_height(m, p.x[i])) continue;
    Stone st = stone_of(p, i);
    if (st.y < m.base_level + sp.fixed_layer * sp.d50) st.flags = kFixed, ++res.fixed;
    const std::size_t k = add_stone(t, st, sp.material);
    if (!(st.flags & kFixed))
      t.particles.vx[k] = p.vx[i], t.particles.vy[k] = p.vy[i], t.particles.omega[k] = p.omega[i];
  }
  res.stones = t.particles.size();
  log(fmt::format("pack: trimmed to the profile: {} stones kept ({} fixed in the bottom layer, centre below {:.4g} m)",
                  res.stones, res.fixed, m.base_level + sp.fixed_layer * sp.d50));
  // 3. the mound alone, to rest without damping (its slopes find their own rest), then stone by stone
  sim = std::make_unique<Simulation>(std::move(t));
  res.settle_time = settle(*sim, res.rest_threshold, kHold, sp.max_time, kHold, res.at_rest);
  log(fmt::format("pack: the trimmed mound {} after {:.3g} s simulated ({:.3g} s wall), {:.3g} J per free stone",
                  res.at_rest ? "at rest on average" : "still moving (on average)", res.settle_time, seconds(),
                  free_energy_per_stone(*sim)));
  settle_stones(*sim, sp, res, log);
  if (sp.caisson.present) settle_caisson(sim, sp, res, log);
  res.energy_per_stone = free_energy_per_stone(*sim);
  const Particles& q = sim->particles();
  for (std::size_t i = 0; i < q.size(); ++i)
    if (q.body[i] < 0) res.highest_above = std::max(res.highest_above, q.y[i] - profile_height(m, q.x[i]));
  res.porosity = trapezoid_porosity(q, m, sp.d50 / 20);
  log(fmt::format(
      "pack: settled in {:.3g} s simulated ({:.3g} s wall in all): {:.3g} J per free stone at the end (at rest stone "
      "by "
      "stone; the energy threshold {:.3g} J){}; 2-D area porosity of the trapezoid {:.3f} (the flume keeps 0.44); "
      "highest centre "
      "{:.3g} m "
      "above the profile",
      res.settle_time, seconds(), res.energy_per_stone, res.rest_threshold,
      res.at_rest ? "" : ": NOT at rest (raise dem.pack.max_time)", res.porosity, res.highest_above));
  res.sim = std::move(sim);
  return res;
}

}  // namespace dem
