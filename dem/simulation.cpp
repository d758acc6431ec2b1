#include "simulation.hpp"

#include <algorithm>
#include <cmath>

#include "forcing.hpp"
#include "gravity.hpp"
#include "integrate.hpp"

namespace dem {

Simulation::Simulation(Scene scene) : scene_(std::move(scene)) {
  double r_max = 0;
  for (double r : scene_.particles.radius) r_max = std::max(r_max, r);
  skin_ = scene_.settings.skin > 0 ? scene_.settings.skin : 0.2 * r_max;
  if (!scene_.springs.empty() || !scene_.wall_springs.empty()) {
    std::vector<int> i, j, wi, w;
    std::vector<double> e_s, we_s;
    for (const Scene::Spring& s : scene_.springs) i.push_back(s.i), j.push_back(s.j), e_s.push_back(s.e_s);
    for (const Scene::Spring& s : scene_.wall_springs) wi.push_back(s.i), w.push_back(s.j), we_s.push_back(s.e_s);
    neighbors_.seed(scene_.particles, i, j, e_s, wi, w, we_s);
  }
}

void Simulation::save(State& into) const {
  into.scene = scene_, into.neighbors = neighbors_, into.stats = stats_, into.thread_forces = thread_forces_;
  into.panels = panels_, into.search_totals = search_totals_, into.t = t_, into.steps = steps_;
}

void Simulation::restore(const State& from) {
  scene_ = from.scene, neighbors_ = from.neighbors, stats_ = from.stats, thread_forces_ = from.thread_forces;
  panels_ = from.panels, search_totals_ = from.search_totals, t_ = from.t, steps_ = from.steps;
}

void Simulation::step() {
  using clock = std::chrono::steady_clock;
  auto mark = clock::now();
  auto lap = [&](int phase) {
    const auto now = clock::now();
    times_.seconds[phase] += std::chrono::duration<double>(now - mark).count();
    mark = now;
  };
  broad_phase(), lap(0);
  external_forces(), lap(1);
  contact_phase(), lap(2);
  integrate(), lap(3);
  t_ += scene_.settings.dt;
  ++steps_;
}

void Simulation::broad_phase() {
  if (neighbors_.needs_rebuild(scene_.particles)) neighbors_.build(scene_.particles, scene_.walls, skin_);
}

void Simulation::contact_phase() {
  stats_ = contact_forces(scene_.particles, scene_.walls, scene_.laws, neighbors_, scene_.settings.dt, thread_forces_,
                          scene_.settings.threads, scene_.settings.search_tolerance);
  search_totals_.searches += stats_.sq_searches, search_totals_.iterations += stats_.sq_iterations;
  search_totals_.fallbacks += stats_.sq_fallbacks, search_totals_.contact_steps += stats_.contacts;
}

void Simulation::external_forces() {
  set_weight(scene_.particles, scene_.bodies, scene_.settings);
  add_body_forcing(scene_.bodies, t_);
  if (panels_.active()) add_panel_forcing(panels_, scene_.bodies, scene_.settings.thickness);
}

void Simulation::integrate() {
  integrate_discs(scene_.particles, scene_.settings.dt);
  integrate_bodies(scene_.particles, scene_.bodies, scene_.settings.dt, t_);
}

namespace {
/// 0 when every value of the arrays is finite, NaN otherwise (inf * 0 and NaN * 0 are NaN).
template <class... Arrays>
double zero_if_finite(std::size_t n, const Arrays&... a) {
  double z = 0;
  for (std::size_t i = 0; i < n; ++i) z += ((a[i] * 0.0) + ...);
  return z;
}
}  // namespace

bool Simulation::state_is_finite() const {
  const Particles& p = scene_.particles;
  const Bodies& b = scene_.bodies;
  const double z = zero_if_finite(p.size(), p.x, p.y, p.theta, p.vx, p.vy, p.omega, p.fx, p.fy, p.torque) +
                   zero_if_finite(b.size(), b.x, b.y, b.theta, b.vx, b.vy, b.omega, b.fx, b.fy, b.torque);
  return z == 0.0;
}

std::string Simulation::first_non_finite() const {
  const Particles& p = scene_.particles;
  const std::vector<double>* fields[] = {&p.x, &p.y, &p.theta, &p.vx, &p.vy, &p.omega, &p.fx, &p.fy, &p.torque};
  const char* names[] = {"x", "y", "theta", "vx", "vy", "omega", "fx", "fy", "torque"};
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t f = 0; f < 9; ++f)
      if (!std::isfinite((*fields[f])[i]))
        return "particle " + std::to_string(i) +
               (p.body[i] >= 0 ? " (member of body '" + scene_.bodies.name[std::size_t(p.body[i])] + "')"
                               : std::string()) +
               ": " + names[f] + " = " + std::to_string((*fields[f])[i]);
  const Bodies& b = scene_.bodies;
  const std::vector<double>* bf[] = {&b.x, &b.y, &b.theta, &b.vx, &b.vy, &b.omega, &b.fx, &b.fy, &b.torque};
  for (std::size_t k = 0; k < b.size(); ++k)
    for (std::size_t f = 0; f < 9; ++f)
      if (!std::isfinite((*bf[f])[k]))
        return "body '" + b.name[k] + "': " + names[f] + " = " + std::to_string((*bf[f])[k]);
  return {};
}

double Simulation::kinetic_energy() const {
  const Particles& p = scene_.particles;
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.inv_mass[i] == 0.0) continue;
    e += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
    if (p.inv_inertia[i] > 0) e += 0.5 * p.omega[i] * p.omega[i] / p.inv_inertia[i];
  }
  const Bodies& b = scene_.bodies;
  for (std::size_t k = 0; k < b.size(); ++k)
    e += 0.5 * b.mass[k] * (b.vx[k] * b.vx[k] + b.vy[k] * b.vy[k]) + 0.5 * b.inertia[k] * b.omega[k] * b.omega[k];
  return e;
}

}  // namespace dem
