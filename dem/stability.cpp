#include "stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace dem {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

double critical_dt(double m_eff, double k, double c) {
  if (k <= 0 || !(m_eff < kInf)) return kInf;
  const double zeta = c / (2.0 * std::sqrt(m_eff * k));
  return 2.0 * std::sqrt(m_eff / k) * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

StabilityReport stability_report(const Scene& s) {
  const int nm = static_cast<int>(s.materials.size());
  // Per material: lightest mover (normal and tangential effective mass) and whether it has
  // immobile members (fixed discs, walls) that a mover can hit.
  std::vector<double> m_n(nm, kInf), m_s(nm, kInf);
  std::vector<double> m_n_wall(nm, kInf), m_s_wall(nm, kInf);  // against an immobile partner (below)
  std::vector<char> present(nm, 0);
  std::vector<int> only_body(nm, -2);  // -2: no disc yet; -1: free discs or several bodies; else that body
  const Particles& p = s.particles;
  const Bodies& B = s.bodies;
  std::vector<double> body_reach(B.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.body[i] >= 0) {
      const auto b = static_cast<std::size_t>(p.body[i]);
      body_reach[b] = std::max(body_reach[b], std::hypot(B.member_dx[i], B.member_dy[i]) + p.radius[i]);
    }
  // A body on a flat wall rests on every member of that side at once: their springs act in
  // parallel on its mass, so each contact with an immobile partner sees the body's mass over their
  // number. Counted per body as the most members level with the outline on one of the four sides
  // of the body frame (within a hundredth of their radius). Against free stones each stone meets
  // one or two members and its own, lighter mass sets the pair's step: not counted there. Without it the caisson of 280
  // kg on 39 members of 0.02 m at 0.2 of the one-contact step gained energy and bounced
  // (cases/stability/stiff_contact.toml).
  std::vector<int> side_members(B.size(), 1);
  for (std::size_t b = 0; b < B.size(); ++b)
    for (const auto& [ex, ey] : {std::pair{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}}) {
      double reach = -kInf;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.body[i] == static_cast<int>(b))
          reach = std::max(reach, ex * B.member_dx[i] + ey * B.member_dy[i] + p.radius[i]);
      int n = 0;
      for (std::size_t i = 0; i < p.size(); ++i)
        n += p.body[i] == static_cast<int>(b) &&
             ex * B.member_dx[i] + ey * B.member_dy[i] + p.radius[i] >= reach - 0.01 * p.radius[i];
      side_members[b] = std::max(side_members[b], n);
    }
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int a = p.material[i];
    present[a] = 1;
    only_body[a] = (only_body[a] == -2 || only_body[a] == p.body[i]) && p.body[i] >= 0 ? p.body[i] : -1;
    double mn = kInf, ms = kInf, mn_w = kInf, ms_w = kInf;
    if (p.body[i] >= 0) {
      const auto b = static_cast<std::size_t>(p.body[i]);
      const double R = body_reach[b], N = side_members[b];
      mn = B.mass[b];
      ms = B.lock_rotation[b] ? mn : 1.0 / (1.0 / mn + R * R / B.inertia[b]);
      mn_w = mn / N;
      ms_w = ms / N;
    } else if (p.inv_mass[i] > 0) {
      mn = mn_w = 1.0 / p.inv_mass[i];
      ms = ms_w = 1.0 / (p.inv_mass[i] + p.radius[i] * p.radius[i] * p.inv_inertia[i]);
    }
    m_n[a] = std::min(m_n[a], mn);
    m_s[a] = std::min(m_s[a], ms);
    m_n_wall[a] = std::min(m_n_wall[a], mn_w);
    m_s_wall[a] = std::min(m_s_wall[a], ms_w);
  }
  for (const Segment& w : s.walls) present[w.material] = 1;

  StabilityReport rep;
  rep.dt_crit = kInf;
  auto combine = [](double x, double y) { return 1.0 / (1.0 / x + 1.0 / y); };  // 1/inf = 0
  for (int a = 0; a < nm; ++a)
    for (int b = a; b < nm; ++b) {
      if (!present[a] || !present[b] || (!(m_n[a] < kInf) && !(m_n[b] < kInf))) continue;
      if (a == b && only_body[a] >= 0) continue;  // members of one body never touch each other
      const PairLaw& L = s.laws(a, b);
      PairStability ps;
      ps.a = a, ps.b = b;
      ps.label = s.materials[a].name + "-" + s.materials[b].name;
      // Two movers of the lighter kind meet: combine; a mover meets an immobile partner (a wall, a
      // fixed disc): its mass, a body's over the members of one side (they touch a flat wall at once).
      const bool movers = m_n[a] < kInf && m_n[b] < kInf;
      ps.m_n = movers ? combine(m_n[a], m_n[b]) : std::min(m_n_wall[a], m_n_wall[b]);
      ps.m_s = movers ? combine(m_s[a], m_s[b]) : std::min(m_s_wall[a], m_s_wall[b]);
      ps.zeta_n = L.c_n / (2.0 * std::sqrt(ps.m_n * L.k_n));
      ps.zeta_s = L.k_s > 0 ? L.c_s / (2.0 * std::sqrt(ps.m_s * L.k_s)) : 0.0;
      ps.dt_n = critical_dt(ps.m_n, L.k_n, L.c_n);
      ps.dt_s = L.tangential == TangentialModel::None ? kInf : critical_dt(ps.m_s, L.k_s, L.c_s);
      const double omega = std::sqrt(L.k_n / ps.m_n), z = ps.zeta_n;
      ps.t_contact = z < 1 ? std::numbers::pi / (omega * std::sqrt(1 - z * z)) : kInf;
      ps.restitution = z < 1 ? std::exp(-std::numbers::pi * z / std::sqrt(1 - z * z)) : 0.0;
      rep.pairs.push_back(ps);
      if (ps.dt_crit() < rep.dt_crit) {
        rep.dt_crit = ps.dt_crit();
        rep.limiting = static_cast<int>(rep.pairs.size()) - 1;
      }
    }
  return rep;
}

}  // namespace dem
