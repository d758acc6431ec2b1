// The DEM's state in a checkpoint file (Simulation::checkpoint, NeighborList::checkpoint): what
// Simulation::save keeps for a repeated coupling window, less what the case gives. A simulation
// built from the same case then takes this state and steps on to the last bit: the same pairs in
// the same order (the contact forces add in list order), the same springs, warm starts and angle
// caches (test_coupled_restart).
#include <fmt/format.h>

#include "cosim/checkpoint.hpp"
#include "cosim/errors.hpp"
#include "simulation.hpp"

namespace dem {

namespace {

using Named = std::pair<const char*, std::vector<double>*>;

/// Arrays whose size the case fixes (one a disc, one a body): another case's checkpoint is refused.
void io_sized(cosim::Archive& a, std::initializer_list<Named> arrays) {
  for (auto [name, v] : arrays) {
    const std::size_t n = v->size();
    a.io(name, *v);
    if (!a.writing() && v->size() != n)
      throw cosim::InputError(fmt::format("{}: {} holds {} values, this case has {} (a checkpoint of another case?)",
                                          a.path(), name, v->size(), n));
  }
}

void io_pairs(cosim::Archive& a, const char* name, std::vector<int>& i, std::vector<int>& j, std::vector<double>& e_s) {
  auto in = a.scope(name);
  a.io("i", i), a.io("j", j), a.io("e_s", e_s);
  if (!a.writing() && (j.size() != i.size() || e_s.size() != i.size()))
    throw cosim::InputError(fmt::format("{}: the pair list {} is of unequal columns (damaged?)", a.path(), name));
}

void io_warm(cosim::Archive& a, const char* name, std::vector<sq::WarmStart>& w) {
  // the start's angle (cos, sin), its polar radius, and the turn it is ahead of the contact point
  std::vector<double> c, s, r, d;
  for (const sq::WarmStart& x : w) c.push_back(x.c), s.push_back(x.s), r.push_back(x.r), d.push_back(x.d);
  a.io(std::string(name) + "_c", c), a.io(std::string(name) + "_s", s), a.io(std::string(name) + "_r", r);
  if (a.writing() || a.has(std::string(name) + "_d")) a.io(std::string(name) + "_d", d);  // (older files: none)
  if (a.writing()) return;
  if (d.empty()) d.assign(c.size(), 0.0);
  if (r.size() != c.size() || s.size() != c.size() || d.size() != c.size())
    throw cosim::InputError(fmt::format("{}: the warm starts {} are of unequal columns (damaged?)", a.path(), name));
  w.resize(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) w[k] = {c[k], s[k], r[k], d[k]};
}

/// The open pairs' gaps (superquadric.hpp's Gap), one column per field; a file without them
/// (older) gives none, which is safe: those pairs are searched.
void io_gaps(cosim::Archive& a, const char* name, std::vector<sq::Gap>& gaps, std::size_t pairs) {
  static const char* const kFields[] = {"gap", "gap_xi", "gap_yi", "gap_ti", "gap_xj", "gap_yj", "gap_tj"};
  double sq::Gap::*const member[] = {&sq::Gap::g,  &sq::Gap::xi, &sq::Gap::yi, &sq::Gap::ti,
                                     &sq::Gap::xj, &sq::Gap::yj, &sq::Gap::tj};
  if (!a.writing()) {
    gaps.assign(pairs, sq::Gap{});
    if (!a.has("gap")) return;
  }
  for (int f = 0; f < 7; ++f) {
    std::vector<double> col;
    for (const sq::Gap& x : gaps) col.push_back(x.*member[f]);
    a.io(kFields[f], col);
    if (a.writing()) continue;
    if (col.size() != pairs)
      throw cosim::InputError(fmt::format("{}: the gaps of {} do not match its pairs (damaged?)", a.path(), name));
    for (std::size_t k = 0; k < pairs; ++k) gaps[k].*member[f] = col[k];
  }
}

}  // namespace

void NeighborList::checkpoint(cosim::Archive& a) {
  auto in = a.scope("neighbors");
  io_pairs(a, "discs", discs.i, discs.j, discs.e_s);
  io_pairs(a, "walls", walls.i, walls.w, walls.e_s);
  io_pairs(a, "sq_walls", sq_walls.i, sq_walls.w, sq_walls.e_s);
  for (auto [name, list] : {std::pair{"sq_sq", &sq_sq}, std::pair{"sq_disc", &sq_disc}}) {
    io_pairs(a, name, list->i, list->j, list->e_s);
    auto here = a.scope(name);
    io_warm(a, "start_i", list->start_i), io_warm(a, "start_j", list->start_j);
    io_gaps(a, name, list->gap, list->i.size());
  }
  a.io("builds", builds_), a.io("skin", skin_), a.io("x_ref", x_ref_), a.io("y_ref", y_ref_);
}

void Simulation::checkpoint(cosim::Archive& a) {
  auto in = a.scope("dem");
  Particles& p = scene_.particles;
  {
    auto here = a.scope("particles");
    io_sized(a, {{"x", &p.x},
                 {"y", &p.y},
                 {"theta", &p.theta},
                 {"vx", &p.vx},
                 {"vy", &p.vy},
                 {"omega", &p.omega},
                 {"fx", &p.fx},
                 {"fy", &p.fy},
                 {"torque", &p.torque}});
    // a stone parked after falling out of the scene is fixed from then on (not in checkpoints
    // written before)
    if (a.writing() || a.has("flags")) {
      a.io("flags", p.flags);
      io_sized(a, {{"inv_mass", &p.inv_mass}, {"inv_inertia", &p.inv_inertia}});
    }
  }
  Bodies& b = scene_.bodies;
  {
    auto here = a.scope("bodies");
    io_sized(a, {{"x", &b.x},
                 {"y", &b.y},
                 {"theta", &b.theta},
                 {"vx", &b.vx},
                 {"vy", &b.vy},
                 {"omega", &b.omega},
                 {"fx", &b.fx},
                 {"fy", &b.fy},
                 {"torque", &b.torque},
                 {"ext_fx", &b.ext_fx},
                 {"ext_fy", &b.ext_fy},
                 {"ext_m", &b.ext_m}});
  }
  // not the step: a coupled run sets it per window (window / sub-steps), from the case's dem.dt
  neighbors_.checkpoint(a);
  {
    auto here = a.scope("contacts");
    a.io("contacts", stats_.contacts), a.io("max_overlap_ratio", stats_.max_overlap_ratio);
    a.io("sq_searches", stats_.sq_searches), a.io("sq_iterations", stats_.sq_iterations);
    a.io("sq_fallbacks", stats_.sq_fallbacks);
    ThreadForces& t = thread_forces_;
    a.io("sq_cos", t.sq_cos), a.io("sq_sin", t.sq_sin), a.io("sq_theta_ref", t.sq_theta_ref);
    a.io("sq_cos_ref", t.sq_cos_ref), a.io("sq_sin_ref", t.sq_sin_ref);
    a.io("searches", search_totals_.searches), a.io("iterations", search_totals_.iterations);
    a.io("fallbacks", search_totals_.fallbacks), a.io("contact_steps", search_totals_.contact_steps);
  }
  {
    auto here = a.scope("panels");
    io_sized(a, {{"pressure", &panels_.pressure}});
    a.io("added", panels_.added), a.io("lagged_accel", panels_.lagged_accel);
  }
  a.io("t", t_), a.io("steps", steps_);
  // the phases' seconds so far, so that a continued run's summary (seconds per closed contact) is of
  // the whole run, as its counts are (not in checkpoints written before)
  if (a.writing() || a.has("phase_seconds")) a.io("phase_seconds", times_.seconds);
}

}  // namespace dem
