#include "neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

namespace {

bool immobile(const Particles& p, int i) { return (p.flags[i] & kFixed) && p.body[i] < 0; }

/// Squared distance from (px, py) to the segment s.
double segment_distance2(const Segment& s, double px, double py) {
  const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
  const double len2 = ex * ex + ey * ey;
  double u = len2 > 0 ? ((px - s.x0) * ex + (py - s.y0) * ey) / len2 : 0.0;
  u = std::clamp(u, 0.0, 1.0);
  const double dx = px - (s.x0 + u * ex), dy = py - (s.y0 + u * ey);
  return dx * dx + dy * dy;
}

/// The history of pair m of `now` from pair k of `old`: the spring, and the warm starts.
inline void copy_state(const DiscPairs& old, std::size_t k, DiscPairs& now, std::size_t m) { now.e_s[m] = old.e_s[k]; }
inline void copy_state(const WallPairs& old, std::size_t k, WallPairs& now, std::size_t m) { now.e_s[m] = old.e_s[k]; }
inline void copy_state(const SqPairs& old, std::size_t k, SqPairs& now, std::size_t m) {
  now.e_s[m] = old.e_s[k], now.start_i[m] = old.start_i[k], now.start_j[m] = old.start_j[k];
  now.gap[m] = old.gap[k];
}

/// Copy the history of pairs present in both sorted lists (merge walk on the pair key).
template <class List, class Other>
void carry_history(const List& old, List& now, const std::vector<int>& old_b, const Other& now_b) {
  std::size_t k = 0;
  for (std::size_t m = 0; m < now.size(); ++m) {
    while (k < old.size() && (old.i[k] < now.i[m] || (old.i[k] == now.i[m] && old_b[k] < now_b[m]))) ++k;
    if (k < old.size() && old.i[k] == now.i[m] && old_b[k] == now_b[m]) copy_state(old, k, now, m);
  }
}

void clear(DiscPairs& l) { l.i.clear(), l.j.clear(), l.e_s.clear(); }
void clear(WallPairs& l) { l.i.clear(), l.w.clear(), l.e_s.clear(); }
void clear(SqPairs& l) { l.i.clear(), l.j.clear(), l.e_s.clear(), l.start_i.clear(), l.start_j.clear(), l.gap.clear(); }
void reset_state(DiscPairs& l) { l.e_s.assign(l.size(), 0.0); }
void reset_state(WallPairs& l) { l.e_s.assign(l.size(), 0.0); }
void reset_state(SqPairs& l) {
  l.e_s.assign(l.size(), 0.0);
  l.start_i.assign(l.size(), sq::WarmStart{});
  l.start_j.assign(l.size(), sq::WarmStart{});
  l.gap.assign(l.size(), sq::Gap{});
}

}  // namespace

namespace {
/// The order of unsorted (i, other) rows sorted by (i, other), as build() keeps its lists.
std::vector<std::size_t> sorted_order(const std::vector<int>& i, const std::vector<int>& o) {
  std::vector<std::size_t> order(i.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return i[a] < i[b] || (i[a] == i[b] && o[a] < o[b]); });
  return order;
}
template <class List>
void push(List& l, std::vector<int>& other, int i, int o, double e_s) {
  l.i.push_back(i), other.push_back(o), l.e_s.push_back(e_s);
}
}  // namespace

void NeighborList::seed(const Particles& p, const std::vector<int>& i, const std::vector<int>& j,
                        const std::vector<double>& e_s, const std::vector<int>& wi, const std::vector<int>& w,
                        const std::vector<double>& we_s) {
  clear(discs), clear(walls), clear(sq_sq), clear(sq_disc), clear(sq_walls);
  const int n = static_cast<int>(p.size());
  for (std::size_t k : sorted_order(i, j)) {
    if (i[k] < 0 || j[k] < 0 || i[k] >= n || j[k] >= n) continue;  // rows beyond the particles are dropped
    const bool a = p.shapes.is_sq(std::size_t(i[k])), b = p.shapes.is_sq(std::size_t(j[k]));
    if (a && b)
      push(sq_sq, sq_sq.j, i[k], j[k], e_s[k]);
    else if (a || b)
      push(sq_disc, sq_disc.j, i[k], j[k], e_s[k]);
    else
      push(discs, discs.j, i[k], j[k], e_s[k]);
  }
  for (std::size_t k : sorted_order(wi, w)) {
    if (wi[k] < 0 || wi[k] >= n) continue;
    if (p.shapes.is_sq(std::size_t(wi[k])))
      push(sq_walls, sq_walls.w, wi[k], w[k], we_s[k]);
    else
      push(walls, walls.w, wi[k], w[k], we_s[k]);
  }
  sq_sq.start_i.assign(sq_sq.size(), sq::WarmStart{}), sq_sq.start_j = sq_sq.start_i;
  sq_disc.start_i.assign(sq_disc.size(), sq::WarmStart{}), sq_disc.start_j = sq_disc.start_i;
  sq_sq.gap.assign(sq_sq.size(), sq::Gap{}), sq_disc.gap.assign(sq_disc.size(), sq::Gap{});
}

bool NeighborList::needs_rebuild(const Particles& p) const {
  const std::size_t n = p.size();
  if (builds_ == 0 || x_ref_.size() != n) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  const double* x = p.x.data();
  const double* y = p.y.data();
  double worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[i] - x_ref_[i], dy = y[i] - y_ref_[i];
    worst = std::max(worst, dx * dx + dy * dy);
  }
  return worst > limit2;
}

void NeighborList::build(const Particles& p, const std::vector<Segment>& segs, double skin) {
  skin_ = skin;
  const int n = static_cast<int>(p.size());
  std::swap(old_discs_, discs);
  std::swap(old_walls_, walls);
  clear(discs), clear(walls);
  const SuperquadricShapes& shapes = p.shapes;
  const bool with_sq = !shapes.empty();  // a disc-only scene never touches the lists below
  if (with_sq) {
    std::swap(old_sq_sq_, sq_sq), std::swap(old_sq_disc_, sq_disc), std::swap(old_sq_walls_, sq_walls);
    clear(sq_sq), clear(sq_disc), clear(sq_walls);
  }
  x_ref_ = p.x;
  y_ref_ = p.y;
  ++builds_;
  if (n == 0) return;

  // Cell list: cells of side >= the largest pair reach 2 r_max + skin, so candidates of a disc
  // are in its own and the 8 neighbouring cells. Counting sort of discs into cells.
  double r_max = 0, x_lo = p.x[0], x_hi = p.x[0], y_lo = p.y[0], y_hi = p.y[0];
  for (int i = 0; i < n; ++i) {
    r_max = std::max(r_max, p.radius[i]);
    x_lo = std::min(x_lo, p.x[i]), x_hi = std::max(x_hi, p.x[i]);
    y_lo = std::min(y_lo, p.y[i]), y_hi = std::max(y_hi, p.y[i]);
  }
  double h = 2 * r_max + skin;
  // A scattered scene (a few discs far apart) would make a huge grid: keep cells <= 4 N + 64.
  while (((x_hi - x_lo) / h + 1) * ((y_hi - y_lo) / h + 1) > 4.0 * n + 64) h *= 2;
  const int nx = static_cast<int>((x_hi - x_lo) / h) + 1, ny = static_cast<int>((y_hi - y_lo) / h) + 1;
  cell_of_.resize(n);
  cell_start_.assign(static_cast<std::size_t>(nx) * ny + 1, 0);
  for (int i = 0; i < n; ++i) {
    const int cx = static_cast<int>((p.x[i] - x_lo) / h), cy = static_cast<int>((p.y[i] - y_lo) / h);
    cell_of_[i] = cy * nx + cx;
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  cell_items_.resize(n);
  {
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (int i = 0; i < n; ++i) cell_items_[fill[cell_of_[i]]++] = i;
  }

  for (int i = 0; i < n; ++i) {
    const int cx = cell_of_[i] % nx, cy = cell_of_[i] / nx;
    candidates_.clear();
    for (int oy = std::max(cy - 1, 0); oy <= std::min(cy + 1, ny - 1); ++oy)
      for (int ox = std::max(cx - 1, 0); ox <= std::min(cx + 1, nx - 1); ++ox) {
        const int c = oy * nx + ox;
        for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const int j = cell_items_[k];
          if (j <= i) continue;
          if (p.body[i] >= 0 && p.body[i] == p.body[j]) continue;  // inside one rigid body
          if (immobile(p, i) && immobile(p, j)) continue;
          const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
          const double reach = p.radius[i] + p.radius[j] + skin;
          if (dx * dx + dy * dy < reach * reach) candidates_.push_back(j);
        }
      }
    std::sort(candidates_.begin(), candidates_.end());
    const bool sq_i = with_sq && shapes.of_particle[i] >= 0;
    for (int j : candidates_) {
      const bool sq_j = with_sq && shapes.of_particle[j] >= 0;
      // i < j in every list (the pair key of carry_history); the kernel finds which is which
      if (!sq_i && !sq_j) {
        discs.i.push_back(i), discs.j.push_back(j);
      } else {
        SqPairs& q = sq_i && sq_j ? sq_sq : sq_disc;
        q.i.push_back(i), q.j.push_back(j);
      }
    }
    if (immobile(p, i)) continue;
    WallPairs& wl = sq_i ? sq_walls : walls;
    for (int w = 0; w < static_cast<int>(segs.size()); ++w) {
      const double reach = p.radius[i] + skin;
      if (segment_distance2(segs[w], p.x[i], p.y[i]) < reach * reach) {
        wl.i.push_back(i);
        wl.w.push_back(w);
      }
    }
  }
  reset_state(discs), reset_state(walls);
  carry_history(old_discs_, discs, old_discs_.j, discs.j);
  carry_history(old_walls_, walls, old_walls_.w, walls.w);
  if (with_sq) {
    reset_state(sq_sq), reset_state(sq_disc), reset_state(sq_walls);
    carry_history(old_sq_sq_, sq_sq, old_sq_sq_.j, sq_sq.j);
    carry_history(old_sq_disc_, sq_disc, old_sq_disc_.j, sq_disc.j);
    carry_history(old_sq_walls_, sq_walls, old_sq_walls_.w, sq_walls.w);
  }
}

}  // namespace dem
