#include "start_overlap.hpp"

#include <algorithm>
#include <cmath>

#include "neighbor_list.hpp"
#include "superquadric.hpp"

namespace dem {

std::vector<StartOverlap> start_overlaps(const Scene& s, double limit, std::size_t restarted) {
  const Particles& p = s.particles;
  std::vector<StartOverlap> out;
  if (p.size() == 0) return out;
  double r_max = 0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  NeighborList nl;  // candidates within a small skin: every touching pair is among them
  nl.build(p, s.walls, 0.01 * r_max);
  auto from_case = [&](int i) { return std::size_t(i) >= restarted; };
  for (std::size_t k = 0; k < nl.discs.size(); ++k) {
    const int i = nl.discs.i[k], j = nl.discs.j[k];
    if (!from_case(i) && !from_case(j)) continue;
    const double d = std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]);
    const double delta = p.radius[i] + p.radius[j] - d;
    const double ratio = delta / (2.0 * std::min(p.radius[i], p.radius[j]));
    if (ratio > limit) out.push_back({i, j, -1, delta, ratio});
  }
  for (std::size_t k = 0; k < nl.walls.size(); ++k) {
    const int i = nl.walls.i[k], w = nl.walls.w[k];
    if (!from_case(i)) continue;
    double qx, qy;
    s.walls[std::size_t(w)].closest(p.x[i], p.y[i], qx, qy);
    const double delta = p.radius[i] - std::hypot(qx - p.x[i], qy - p.y[i]);
    const double ratio = delta / (2.0 * p.radius[i]);
    if (ratio > limit) out.push_back({i, -1, w, delta, ratio});
  }
  // superquadric pairs: the overlap of their virtual contact circles (superquadric.hpp), against
  // twice the smaller half-axis of the pair
  const SuperquadricShapes& S = p.shapes;
  auto shape = [&](int i) {
    const auto q = static_cast<std::size_t>(S.of_particle[i]);
    return sq::Shape{S.a[q], S.b[q], S.n[q]};
  };
  auto half = [&](int i) {
    const sq::Shape q = shape(i);
    return std::min(q.a, q.b);
  };
  auto add = [&](int i, int j, int w, double delta, double size) {
    if (delta / (2.0 * size) > limit) out.push_back({i, j, w, delta, delta / (2.0 * size)});
  };
  for (const SqPairs* L : {&nl.sq_sq, &nl.sq_disc})
    for (std::size_t k = 0; k < L->size(); ++k) {
      int i = L->i[k], j = L->j[k];
      if (!from_case(i) && !from_case(j)) continue;
      if (!S.is_sq(std::size_t(i))) std::swap(i, j);  // i the superquadric
      const sq::Shape si = shape(i);
      const double ci = std::cos(p.theta[i]), s_i = std::sin(p.theta[i]);
      sq::WarmStart phi_i, phi_j;
      sq::ContactGeometry g{};
      if (S.is_sq(std::size_t(j))) {
        const sq::Shape sj = shape(j);
        if (sq::contact_sq_sq<0, 0>(si, p.x[i], p.y[i], ci, s_i, sj, p.x[j], p.y[j], std::cos(p.theta[j]),
                                    std::sin(p.theta[j]), phi_i, phi_j, g))
          add(i, j, -1, g.delta, std::min(half(i), half(j)));
      } else if (sq::contact_sq_disc<0>(si, p.x[i], p.y[i], ci, s_i, p.x[j], p.y[j], p.radius[j], phi_i, g)) {
        add(i, j, -1, g.delta, std::min(half(i), p.radius[j]));
      }
    }
  for (std::size_t k = 0; k < nl.sq_walls.size(); ++k) {
    const int i = nl.sq_walls.i[k], w = nl.sq_walls.w[k];
    if (!from_case(i)) continue;
    double qx, qy;
    s.walls[std::size_t(w)].closest(p.x[i], p.y[i], qx, qy);
    const double d = std::hypot(qx - p.x[i], qy - p.y[i]);
    if (!(d > 0)) continue;
    sq::ContactGeometry g{};
    if (sq::contact_sq_wall<0>(shape(i), p.x[i], p.y[i], std::cos(p.theta[i]), std::sin(p.theta[i]), qx, qy,
                               (qx - p.x[i]) / d, (qy - p.y[i]) / d, g))
      add(i, -1, w, g.delta, half(i));
  }
  std::sort(out.begin(), out.end(), [](const StartOverlap& a, const StartOverlap& b) { return a.ratio > b.ratio; });
  return out;
}

}  // namespace dem
