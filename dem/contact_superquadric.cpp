// Narrow phase of the pairs with a superquadric, Amamori et al. eqs. (21)-(32): the contact
// geometry of superquadric.hpp (contact points deepest in the other's potential, virtual contact
// circles, eqs. 23-30), then the same composed contact law as discs (contact_kernel.hpp) with
// the rotation part of the relative displacement taken with the arms from each centre to the
// point the force acts at (eqs. 31-32):
//   v_rel = (v_i + omega_i x r_i) - (v_j + omega_j x r_j),  r = m - x (m: the midpoint of the
//   two contact points), v_n = v_rel . n (overlap rate), v_s = v_rel . t, t = (-n_y, n_x);
//   F_i = -f_n n - f_s t, torque_i = r_i x F_i; F_j = -F_i, torque_j = r_j x F_j.
// One force at one point, equal and opposite: momentum and angular momentum are conserved.
//
// Per pair: the bounding circles (the neighbour list's radius, the shape's farthest point) are
// the broad phase and the first, cheapest separating test; the second is the bounding boxes
// along the line of the centres (a separating axis: a|u_x| + b|u_y| summed over both below
// |x_j - x_i|), then the warm-started search. Exponents 2 and 4 take integer powers (templates on the exponent class);
// any other n takes std::pow.
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "contact_kernel.hpp"
#include "superquadric.hpp"

namespace dem::contact {

namespace {

using sq::ContactGeometry;
using sq::Shape;

/// f(N) with N the exponent class of n as a compile-time constant (2, 4, or 0: any n).
template <class F>
inline bool by_class(double n, F f) {
  if (n == 2.0) return f(std::integral_constant<int, 2>{});
  if (n == 4.0) return f(std::integral_constant<int, 4>{});
  return f(std::integral_constant<int, 0>{});
}

/// An upper bound of the support function h(v) = max over the shape of v . p in the shape's
/// frame: h = ||(a v_x, b v_y)||_m, m = n / (n - 1) >= 1, is at most the 1-norm
/// a |v_x| + b |v_y| (the bounding box's support): no transcendental function, and a separating
/// axis by it is one by the shape. Homogeneous of degree 1 in v: v need not be a unit vector.
inline double support_bound(const Shape& s, double vx, double vy) { return s.a * std::abs(vx) + s.b * std::abs(vy); }

template <int Ni, int Nj>
bool sq_sq_geometry(const Shape& si, double xi, double yi, double ci, double s_i, const Shape& sj, double xj, double yj,
                    double cj, double s_j, sq::WarmStart& w_i, sq::WarmStart& w_j, ContactGeometry& g,
                    sq::SearchCounters& count, double tol, double& open) {
  // separating axis along the line of the centres, D = x_j - x_i = d u: h_i(u) + h_j(-u) < d,
  // times d (the bounds are homogeneous): no root and no division
  const double dx = xj - xi, dy = yj - yi;
  const double hi = support_bound(si, ci * dx + s_i * dy, -s_i * dx + ci * dy);
  const double hj = support_bound(sj, cj * dx + s_j * dy, -s_j * dx + cj * dy);
  if (hi + hj < dx * dx + dy * dy) {
    w_i = w_j = sq::WarmStart{};  // not followed while apart
    return false;
  }
  return sq::contact_sq_sq<Ni, Nj>(si, xi, yi, ci, s_i, sj, xj, yj, cj, s_j, w_i, w_j, g, &count, tol, &open);
}

/// Dispatch on the pair's exponent classes (a switch, inlined: no indirect call per contact).
bool sq_sq_dispatch(int k, const Shape& si, double xi, double yi, double ci, double s_i, const Shape& sj, double xj,
                    double yj, double cj, double s_j, sq::WarmStart& w_i, sq::WarmStart& w_j, ContactGeometry& g,
                    sq::SearchCounters& n, double tol, double& open) {
#define DEM_SQ_CASE(A, B, NA, NB) \
  case 3 * (A) + (B):             \
    return sq_sq_geometry<NA, NB>(si, xi, yi, ci, s_i, sj, xj, yj, cj, s_j, w_i, w_j, g, n, tol, open);
  switch (k) {
    DEM_SQ_CASE(0, 0, 0, 0)
    DEM_SQ_CASE(0, 1, 0, 2)
    DEM_SQ_CASE(0, 2, 0, 4)
    DEM_SQ_CASE(1, 0, 2, 0)
    DEM_SQ_CASE(1, 1, 2, 2)
    DEM_SQ_CASE(1, 2, 2, 4)
    DEM_SQ_CASE(2, 0, 4, 0)
    DEM_SQ_CASE(2, 1, 4, 2)
    default:
      return sq_sq_geometry<4, 4>(si, xi, yi, ci, s_i, sj, xj, yj, cj, s_j, w_i, w_j, g, n, tol, open);
  }
#undef DEM_SQ_CASE
}

/// The law and the forces of one closed contact between particle i and particle j (j < 0: a
/// wall of material mat_j, which does not move). `size` is the pair's smaller half-size (m).
inline void apply(Context& c, int i, int j, int mat_j, const ContactGeometry& g, double size, double& e_s) {
  Particles& p = c.p;
  const double nx = g.nx, ny = g.ny;
  const double rix = g.mx - p.x[i], riy = g.my - p.y[i];
  double dvx = p.vx[i] - p.omega[i] * riy, dvy = p.vy[i] + p.omega[i] * rix;
  double rjx = 0, rjy = 0;
  if (j >= 0) {
    rjx = g.mx - p.x[j], rjy = g.my - p.y[j];
    dvx -= p.vx[j] - p.omega[j] * rjy, dvy -= p.vy[j] + p.omega[j] * rjx;
  }
  const double v_n = dvx * nx + dvy * ny, v_s = -dvx * ny + dvy * nx;
  const int nm = c.laws.materials();
  double f_n, f_s;
  if (!contact_law(c.laws.data()[p.material[i] * nm + mat_j], g.delta, v_n, v_s, c.dt, e_s, f_n, f_s)) return;
  const double Fx = -f_n * nx + f_s * ny, Fy = -f_n * ny - f_s * nx;
  p.fx[i] += Fx, p.fy[i] += Fy, p.torque[i] += rix * Fy - riy * Fx;
  if (j >= 0) p.fx[j] -= Fx, p.fy[j] -= Fy, p.torque[j] -= rjx * Fy - rjy * Fx;
  ++c.stats.contacts;
  if (g.delta > 2.0 * size * c.stats.max_overlap_ratio)  // the division only for a new largest
    c.stats.max_overlap_ratio = std::max(c.stats.max_overlap_ratio, g.delta / (2.0 * size));
}

/// The farthest any point of particle i has moved from the pose (x0, y0, t0): at most
/// |x - x0| + |y - y0| + |theta - t0| R, R its bounding radius (whatever moved it: steps of any
/// size, damping, parking).
inline double moved_since(const Particles& p, int i, double x0, double y0, double t0) {
  return std::abs(p.x[i] - x0) + std::abs(p.y[i] - y0) + std::abs(p.theta[i] - t0) * p.radius[i];
}

/// Largest dem.search_tolerance at which open pairs are given gaps: their potential g is then
/// within about 1e-12 of the least one on i's surface (the search's error goes as the
/// tolerance squared).
constexpr double kGapTolerance = 1e-3;

/// The gap of the open pair (i, j) from the least potential g >= 0 of j on i's surface, at their
/// poses now: open_gap (superquadric.hpp) less a margin for the round-off of the positions and of
/// the turned cos and sin (1e-15 of the coordinates and radii); none for a body's member or when
/// the margin leaves nothing.
sq::Gap gap_of(const Particles& p, int i, int j, const Shape& sj, int cls_j, double g) {
  if (p.body[i] >= 0 || p.body[j] >= 0) return {};
  const double G = cls_j == 2 ? sq::open_gap<4>(sj, g) : cls_j == 1 ? sq::open_gap<2>(sj, g) : sq::open_gap<0>(sj, g);
  const double margin =
      1e-15 * (std::abs(p.x[i]) + std::abs(p.y[i]) + std::abs(p.x[j]) + std::abs(p.y[j]) + p.radius[i] + p.radius[j]);
  if (!(G > margin)) return {};
  return {G - margin, p.x[i], p.y[i], p.theta[i], p.x[j], p.y[j], p.theta[j]};
}

/// What the superquadric kernels read: the particles, their shapes, cos and sin of their angles.
struct View {
  const Particles& p;
  const SuperquadricShapes& S;
  const double *cs, *sn, *ia, *ib;
  const int* cls;  // the exponent class index of each superquadric (SuperquadricShapes::cls)
  explicit View(const Context& c)
      : p(c.p),
        S(c.p.shapes),
        cs(c.scratch.sq_cos.data()),
        sn(c.scratch.sq_sin.data()),
        ia(c.p.shapes.ia.data()),
        ib(c.p.shapes.ib.data()),
        cls(c.p.shapes.cls.data()) {}
  /// The shape of the superquadric k, with the step's inverses of its half-axes.
  Shape shape(std::size_t k) const { return Shape{S.a[k], S.b[k], S.n[k], ia[k], ib[k]}; }
};

void add_counts(Context& c, const sq::SearchCounters& n) {
  c.stats.sq_searches += n.calls, c.stats.sq_iterations += n.iterations, c.stats.sq_fallbacks += n.fallbacks;
}

}  // namespace

void superquadric_orientations(Context& c) {
  // cos and sin of each angle, turned from the last exact pair by the change of angle (a short
  // Taylor series below 0.02 rad, superquadric.hpp), so that a step's usual small rotations
  // take no sincos; never accumulated: each value is one turn from an exact reference.
  const Particles& p = c.p;
  const SuperquadricShapes& S = p.shapes;
  ThreadForces& t = c.scratch;
  if (t.sq_theta_ref.size() != S.size()) {
    t.sq_theta_ref.assign(S.size(), std::numeric_limits<double>::quiet_NaN());
    t.sq_cos_ref.resize(S.size()), t.sq_sin_ref.resize(S.size());
    t.sq_cos.resize(S.size()), t.sq_sin.resize(S.size());
  }
  auto one = [&](std::size_t k) {
    const double th = p.theta[static_cast<std::size_t>(S.particle[k])], d = th - t.sq_theta_ref[k];
    if (!(std::abs(d) < 2e-2)) {
      t.sq_theta_ref[k] = th, t.sq_cos_ref[k] = std::cos(th), t.sq_sin_ref[k] = std::sin(th);
      t.sq_cos[k] = t.sq_cos_ref[k], t.sq_sin[k] = t.sq_sin_ref[k];
      return;
    }
    double cs = t.sq_cos_ref[k], sn = t.sq_sin_ref[k];
    sq::detail::turn(cs, sn, d);
    t.sq_cos[k] = cs, t.sq_sin[k] = sn;
  };
  std::size_t k = 0;
#if defined(__SSE2__)
  // two at a time where both turns are short (the usual step): the same operations in two lanes
  for (; k + 1 < S.size(); k += 2) {
    const double th0 = p.theta[static_cast<std::size_t>(S.particle[k])];
    const double th1 = p.theta[static_cast<std::size_t>(S.particle[k + 1])];
    const double d0 = th0 - t.sq_theta_ref[k], d1 = th1 - t.sq_theta_ref[k + 1];
    if (!(std::abs(d0) < 2e-2 && std::abs(d1) < 2e-2)) {
      one(k), one(k + 1);
      continue;
    }
    sq::detail::V2 cs{t.sq_cos_ref[k], t.sq_cos_ref[k + 1]}, sn{t.sq_sin_ref[k], t.sq_sin_ref[k + 1]};
    sq::detail::turn_pair(cs, sn, sq::detail::V2{d0, d1});
    t.sq_cos[k] = cs[0], t.sq_cos[k + 1] = cs[1], t.sq_sin[k] = sn[0], t.sq_sin[k + 1] = sn[1];
  }
#endif
  for (; k < S.size(); ++k) one(k);
}

void sq_sq(Context& c) {
  const View v(c);
  const Particles& p = v.p;
  const SuperquadricShapes& S = v.S;
  const double *cs = v.cs, *sn = v.sn;
  SqPairs& L = c.nl.sq_sq;
  sq::SearchCounters count;
  for (std::size_t k = 0; k < L.size(); ++k) {
    const int i = L.i[k], j = L.j[k];
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], rs = p.radius[i] + p.radius[j];
    if (dx * dx + dy * dy >= rs * rs) {  // bounding circles apart
      L.e_s[k] = 0.0, L.start_i[k] = L.start_j[k] = sq::WarmStart{}, L.gap[k] = sq::Gap{};
      continue;
    }
    if (sq::Gap& G = L.gap[k]; G.g > 0.0) {  // found apart by a gap that their motion since has not used up
      if (moved_since(p, i, G.xi, G.yi, G.ti) + moved_since(p, j, G.xj, G.yj, G.tj) < G.g) continue;
      G = sq::Gap{};
    }
    const auto a = static_cast<std::size_t>(S.of_particle[i]), b = static_cast<std::size_t>(S.of_particle[j]);
    const Shape si = v.shape(a), sj = v.shape(b);
    ContactGeometry g;
    double open = -1.0;
    if (!sq_sq_dispatch(3 * v.cls[a] + v.cls[b], si, p.x[i], p.y[i], cs[a], sn[a], sj, p.x[j], p.y[j], cs[b], sn[b],
                        L.start_i[k], L.start_j[k], g, count, c.sq_tolerance, open)) {
      L.e_s[k] = 0.0;
      if (open >= 0.0 && c.sq_tolerance <= kGapTolerance) L.gap[k] = gap_of(p, i, j, sj, v.cls[b], open);
      continue;
    }
    apply(c, i, j, p.material[j], g, std::min({si.a, si.b, sj.a, sj.b}), L.e_s[k]);
  }
  add_counts(c, count);
}

void sq_disc(Context& c) {
  const View v(c);
  const Particles& p = v.p;
  const SuperquadricShapes& S = v.S;
  const double *cs = v.cs, *sn = v.sn;
  SqPairs& L = c.nl.sq_disc;
  sq::SearchCounters count;
  for (std::size_t k = 0; k < L.size(); ++k) {
    // the superquadric first: i, with the disc j
    const bool first = S.of_particle[L.i[k]] >= 0;
    const int i = first ? L.i[k] : L.j[k], j = first ? L.j[k] : L.i[k];
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], rs = p.radius[i] + p.radius[j];
    const double d2 = dx * dx + dy * dy;
    if (d2 >= rs * rs) {
      L.e_s[k] = 0.0, L.start_i[k] = sq::WarmStart{};
      continue;
    }
    const auto a = static_cast<std::size_t>(S.of_particle[i]);
    const Shape si = v.shape(a);
    const double R = p.radius[j];
    ContactGeometry g;
    const bool closed = by_class(si.n, [&](auto N) {
      // separating axis: h_i(u) + R < d, times d (support_bound is homogeneous): no division
      const double d = std::sqrt(d2);
      if (d > 0 && support_bound(si, cs[a] * dx + sn[a] * dy, -sn[a] * dx + cs[a] * dy) + R * d < d2) {
        L.start_i[k] = sq::WarmStart{};
        return false;
      }
      return sq::contact_sq_disc<N>(si, p.x[i], p.y[i], cs[a], sn[a], p.x[j], p.y[j], R, L.start_i[k], g, &count,
                                    c.sq_tolerance);
    });
    if (!closed) {
      L.e_s[k] = 0.0;
      continue;
    }
    apply(c, i, j, p.material[j], g, std::min({si.a, si.b, R}), L.e_s[k]);
  }
  add_counts(c, count);
}

void sq_segment(Context& c) {
  const View v(c);
  const Particles& p = v.p;
  const SuperquadricShapes& S = v.S;
  const double *cs = v.cs, *sn = v.sn;
  WallPairs& L = c.nl.sq_walls;
  for (std::size_t k = 0; k < L.size(); ++k) {
    const int i = L.i[k];
    const Segment& w = c.walls[static_cast<std::size_t>(L.w[k])];
    // the closest point q of the segment to the centre gives the wall's normal, as for a disc
    double qx, qy;
    const double u = w.closest(p.x[i], p.y[i], qx, qy), dx = qx - p.x[i], dy = qy - p.y[i];
    const double d2 = dx * dx + dy * dy, R = p.radius[i];
    if (d2 >= R * R || d2 == 0.0 || (u <= 0.0 && w.shared_start)) {
      L.e_s[k] = 0.0;
      continue;
    }
    const double d = std::sqrt(d2), nx = dx / d, ny = dy / d;
    const auto a = static_cast<std::size_t>(S.of_particle[i]);
    const Shape si = v.shape(a);
    ContactGeometry g;
    const bool closed = by_class(
        si.n, [&](auto N) { return sq::contact_sq_wall<N>(si, p.x[i], p.y[i], cs[a], sn[a], qx, qy, nx, ny, g); });
    if (!closed) {
      L.e_s[k] = 0.0;
      continue;
    }
    apply(c, i, -1, w.material, g, std::min(si.a, si.b), L.e_s[k]);
  }
}

}  // namespace dem::contact
