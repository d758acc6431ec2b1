#include "contact_forces.hpp"

#include <algorithm>
#include <cmath>

#include "law/dashpot.hpp"
#include "law/divider.hpp"
#include "law/normal_linear.hpp"
#include "law/tangential_slider.hpp"

namespace dem {

namespace {

/// The composed contact law for one closed contact: normal spring, normal dashpot, divider,
/// tangential spring with slider. delta: overlap (m); v_n: overlap rate (m/s); v_s: tangential
/// slip rate at the contact (m/s). Returns false when the contact is open (eq. 19).
inline bool contact_law(const PairLaw& L, double delta, double v_n, double v_s, double dt, double& e_s,
                        double& f_n, double& f_s) {
  // NormalModel::Hertz is refused when the case is read (a slot): only the linear law runs here.
  const double e_n = law::normal_linear(L.k_n, delta);
  if (law::divider_open(e_n)) {
    e_s = 0.0;
    return false;
  }
  f_n = e_n + law::dashpot(L.c_n, v_n);
  if (law::divider_clamp(L.divider, f_n)) {
    e_s = 0.0;
    f_s = 0.0;
    return true;
  }
  f_s = L.tangential == TangentialModel::LinearSlider
            ? law::tangential_slider(L.k_s, L.c_s, L.friction, e_n, v_s, dt, e_s)
            : 0.0;
  return true;
}

struct Context {
  Particles& p;
  const std::vector<Segment>& walls;
  const PairLaws& laws;
  NeighborList& nl;
  double dt;
  ContactStats stats;
};

/// Disc-disc: delta_n = R_i + R_j - |x_j - x_i| (eq. 9), n = (x_j - x_i)/|x_j - x_i|.
void disc_disc(Context& c) {
  Particles& p = c.p;
  DiscPairs& L = c.nl.discs;
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict om = p.omega.data();
  const double* __restrict r = p.radius.data();
  const int* __restrict mat = p.material.data();
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict tq = p.torque.data();
  const int nm = c.laws.materials();
  const PairLaw* laws = c.laws.data();
  long contacts = 0;
  double worst = 0.0;
  const std::size_t n = L.size();
  for (std::size_t k = 0; k < n; ++k) {
    const int i = L.i[k], j = L.j[k];
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double rs = r[i] + r[j];
    const double d2 = dx * dx + dy * dy;
    if (d2 >= rs * rs) {
      L.e_s[k] = 0.0;
      continue;
    }
    const double d = std::sqrt(d2);
    const double nx = dx / d, ny = dy / d;
    const double delta = rs - d;
    const double dvx = vx[i] - vx[j], dvy = vy[i] - vy[j];
    const double v_n = dvx * nx + dvy * ny;                           // overlap rate
    const double v_s = -dvx * ny + dvy * nx + r[i] * om[i] + r[j] * om[j];  // eq. (12) per dt
    double f_n, f_s;
    if (!contact_law(laws[mat[i] * nm + mat[j]], delta, v_n, v_s, c.dt, L.e_s[k], f_n, f_s)) continue;
    // F_i = -f_n n - f_s t with t = (-n_y, n_x)
    const double Fx = -f_n * nx + f_s * ny, Fy = -f_n * ny - f_s * nx;
    fx[i] += Fx, fy[i] += Fy, tq[i] -= f_s * r[i];
    fx[j] -= Fx, fy[j] -= Fy, tq[j] -= f_s * r[j];
    ++contacts;
    worst = std::max(worst, delta / (2.0 * std::min(r[i], r[j])));
  }
  c.stats.contacts += contacts;
  c.stats.max_overlap_ratio = std::max(c.stats.max_overlap_ratio, worst);
}

/// Disc-segment: the closest point q of the segment to the disc's centre; n = (q - x_i)/|q - x_i|,
/// delta_n = R_i - |q - x_i|. The wall does not move and has no rotation term.
void disc_segment(Context& c) {
  Particles& p = c.p;
  WallPairs& L = c.nl.walls;
  const int nm = c.laws.materials();
  for (std::size_t k = 0; k < L.size(); ++k) {
    const int i = L.i[k];
    const Segment& s = c.walls[static_cast<std::size_t>(L.w[k])];
    const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
    const double len2 = ex * ex + ey * ey;
    const double u = len2 > 0 ? std::clamp(((p.x[i] - s.x0) * ex + (p.y[i] - s.y0) * ey) / len2, 0.0, 1.0) : 0.0;
    const double dx = s.x0 + u * ex - p.x[i], dy = s.y0 + u * ey - p.y[i];
    const double d2 = dx * dx + dy * dy;
    const double ri = p.radius[i];
    if (d2 >= ri * ri || d2 == 0.0) {
      L.e_s[k] = 0.0;
      continue;
    }
    const double d = std::sqrt(d2);
    const double nx = dx / d, ny = dy / d;
    const double delta = ri - d;
    const double v_n = p.vx[i] * nx + p.vy[i] * ny;
    const double v_s = -p.vx[i] * ny + p.vy[i] * nx + ri * p.omega[i];
    double f_n, f_s;
    if (!contact_law(c.laws.data()[p.material[i] * nm + s.material], delta, v_n, v_s, c.dt, L.e_s[k], f_n, f_s))
      continue;
    p.fx[i] += -f_n * nx + f_s * ny;
    p.fy[i] += -f_n * ny - f_s * nx;
    p.torque[i] -= f_s * ri;
    ++c.stats.contacts;
    c.stats.max_overlap_ratio = std::max(c.stats.max_overlap_ratio, delta / (2.0 * ri));
  }
}

using ListKernel = void (*)(Context&);
// [ShapeKind][ShapeKind]: the kernel for each shape pair's candidate list (nullptr: no such list).
constexpr ListKernel kKernels[kShapeKinds][kShapeKinds] = {
    /* Disc    */ {disc_disc, disc_segment},
    /* Segment */ {nullptr, nullptr},  // walls never touch walls
};

}  // namespace

ContactStats contact_forces(Particles& p, const std::vector<Segment>& walls, const PairLaws& laws,
                            NeighborList& nl, double dt) {
  Context c{p, walls, laws, nl, dt, {}};
  for (int a = 0; a < kShapeKinds; ++a)
    for (int b = 0; b < kShapeKinds; ++b)
      if (kKernels[a][b]) kKernels[a][b](c);
  return c.stats;
}

}  // namespace dem
