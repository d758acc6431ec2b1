#include "contact_forces.hpp"

#include <algorithm>
#include <cmath>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "contact_kernel.hpp"

namespace dem {

namespace {

using namespace contact;

/// Disc-disc pairs k in [begin, end): delta_n = R_i + R_j - |x_j - x_i| (eq. 9),
/// n = (x_j - x_i)/|x_j - x_i|; forces and torques added to fx, fy, tq (the particles' own
/// accumulators, or one thread's).
void disc_disc_range(const Context& c, std::size_t begin, std::size_t end, double* __restrict fx, double* __restrict fy,
                     double* __restrict tq, long& contacts, double& worst) {
  const Particles& p = c.p;
  DiscPairs& L = c.nl.discs;
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict om = p.omega.data();
  const double* __restrict r = p.radius.data();
  const int* __restrict mat = p.material.data();
  const int nm = c.laws.materials();
  const PairLaw* laws = c.laws.data();
  for (std::size_t k = begin; k < end; ++k) {
    const int i = L.i[k], j = L.j[k];
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double rs = r[i] + r[j];
    const double d2 = dx * dx + dy * dy;
    if (d2 >= rs * rs) {
      L.e_s[k] = 0.0;
      continue;
    }
    // Two centres at one point have no line between them: push along +x (i to the left of j),
    // a fixed choice so that the run stays deterministic. A run refuses such a start
    // (start_overlap.hpp); this only keeps a step that reaches it finite.
    const double d = std::sqrt(d2);
    const double nx = d > 0 ? dx / d : 1.0, ny = d > 0 ? dy / d : 0.0;
    const double delta = rs - d;
    const double dvx = vx[i] - vx[j], dvy = vy[i] - vy[j];
    const double v_n = dvx * nx + dvy * ny;                                 // overlap rate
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
}

/// Serial: straight into the particles' accumulators. With OpenMP: each thread takes a block of
/// pairs and its own accumulators, summed afterwards (no atomics, deterministic for a given
/// thread count).
void disc_disc(Context& c) {
  Particles& p = c.p;
  const std::size_t n = c.nl.discs.size();
  long contacts = 0;
  double worst = 0.0;
  if (c.threads <= 1 || n < 4096) {
    disc_disc_range(c, 0, n, p.fx.data(), p.fy.data(), p.torque.data(), contacts, worst);
  } else {
    const std::size_t np = p.size();
    const int T = c.threads;
    c.scratch.resize(T, np);
#pragma omp parallel num_threads(T) reduction(+ : contacts) reduction(max : worst)
    {
#ifdef _OPENMP
      const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#else
      const int t = 0, nt = 1;
#endif
      double* fx = c.scratch.fx[t].data();
      double* fy = c.scratch.fy[t].data();
      double* tq = c.scratch.torque[t].data();
      std::fill_n(fx, np, 0.0), std::fill_n(fy, np, 0.0), std::fill_n(tq, np, 0.0);
      disc_disc_range(c, n * t / nt, n * (t + 1) / nt, fx, fy, tq, contacts, worst);
#pragma omp barrier
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < np; ++i)
        for (int u = 0; u < nt; ++u) {
          p.fx[i] += c.scratch.fx[u][i];
          p.fy[i] += c.scratch.fy[u][i];
          p.torque[i] += c.scratch.torque[u][i];
        }
    }
  }
  c.stats.contacts += contacts;
  c.stats.max_overlap_ratio = std::max(c.stats.max_overlap_ratio, worst);
}

/// Disc-segment: the closest point q of the segment to the disc's centre; n = (q - x_i)/|q - x_i|,
/// delta_n = R_i - |q - x_i|. The wall does not move and has no rotation term. A contact at a
/// polyline vertex is counted by the segment that ends there only.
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
    if (d2 >= ri * ri || d2 == 0.0 || (u <= 0.0 && s.shared_start)) {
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
// [ShapeKind][ShapeKind]: the kernel for each shape pair's candidate list (nullptr: no such list;
// a superquadric-disc pair is one list, in the superquadric's row).
constexpr ListKernel kKernels[kShapeKinds][kShapeKinds] = {
    /* Disc         */ {disc_disc, nullptr, disc_segment},
    /* Superquadric */ {sq_disc, sq_sq, sq_segment},
    /* Segment      */ {nullptr, nullptr, nullptr},  // walls never touch walls
};
constexpr const char* kKernelNames[kShapeKinds][kShapeKinds] = {
    {"disc-disc", nullptr, "disc-wall"},
    {"superquadric-disc", "superquadric-superquadric", "superquadric-wall"},
    {nullptr, nullptr, nullptr},
};

/// The rows of the kernel table a scene runs: a disc-only scene the disc row only (no
/// superquadric code, DESIGN.md section 3).
int shape_rows(const Particles& p) { return p.shapes.empty() ? 1 : kShapeKinds; }

}  // namespace

void ThreadForces::resize(int threads, std::size_t n) {
  fx.resize(static_cast<std::size_t>(threads)), fy.resize(fx.size()), torque.resize(fx.size());
  for (std::size_t t = 0; t < fx.size(); ++t) fx[t].resize(n), fy[t].resize(n), torque[t].resize(n);
}

ContactStats contact_forces(Particles& p, const std::vector<Segment>& walls, const PairLaws& laws, NeighborList& nl,
                            double dt, ThreadForces& scratch, int threads, double sq_tolerance) {
  Context c{p, walls, laws, nl, dt, scratch, threads, sq_tolerance, {}};
  const int kinds = shape_rows(p);
  if (kinds > 1) superquadric_orientations(c);
  for (int a = 0; a < kinds; ++a)
    for (int b = 0; b < kShapeKinds; ++b)
      if (kKernels[a][b]) kKernels[a][b](c);
  return c.stats;
}

std::string contact_kernels_text(const Particles& p) {
  const int kinds = shape_rows(p);
  std::string names;
  for (int a = 0; a < kinds; ++a)
    for (int b = 0; b < kShapeKinds; ++b)
      if (kKernels[a][b]) names += (names.empty() ? "" : ", ") + std::string(kKernelNames[a][b]);
  const std::string sq =
      kinds > 1 ? std::to_string(p.shapes.size()) + " superquadrics, their angle caches" : std::string("none");
  return "contact kernels: " + names + "; superquadric code: " + sq;
}

}  // namespace dem
