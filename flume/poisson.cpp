#include "poisson.hpp"

#include <fmt/format.h>

#include "parallel.hpp"
#include "smoother.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace flume {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

template <class T>
void BasicStencil<T>::resize(int nx_, int ny_) {
  nx = nx_;
  ny = ny_;
  d.assign(std::size_t(nx) * ny, T(0));
  e.assign(std::size_t(nx) * ny, T(0));
  n.assign(std::size_t(nx) * ny, T(0));
}

template <class T>
void BasicStencil<T>::apply(const T* x, T* y) const {
  for_rows(ny, long(nx) * ny, [&](int j) {
    const int row = j * nx;
    auto at = [&](int i) {
      const int c = row + i;
      T s = d[c] * x[c];
      if (i + 1 < nx) s -= e[c] * x[c + 1];
      if (i > 0) s -= e[c - 1] * x[c - 1];
      if (j + 1 < ny) s -= n[c] * x[c + nx];
      if (j > 0) s -= n[c - nx] * x[c - nx];
      y[c] = s;
    };
    if (j == 0 || j == ny - 1 || nx < 3) {
      for (int i = 0; i < nx; ++i) at(i);
      return;
    }
    at(0);
    // interior: all four neighbours exist, no branches (vectorises)
    const T* dd = d.data() + row;
    const T* ee = e.data() + row;
    const T* en = n.data() + row;
    const T* es = n.data() + row - nx;
    const T* xc = x + row;
    T* yc = y + row;
    for (int i = 1; i < nx - 1; ++i)
      yc[i] = dd[i] * xc[i] - ee[i] * xc[i + 1] - ee[i - 1] * xc[i - 1] - en[i] * xc[i + nx] - es[i] * xc[i - nx];
    at(nx - 1);
  });
}

template struct BasicStencil<double>;
template struct BasicStencil<float>;

namespace {
double dot(const std::vector<double>& a, const std::vector<double>& b) {
  const long m = long(a.size());
  const long chunk = 4096;
  const int nchunks = int((m + chunk - 1) / chunk);
  return sum_rows(nchunks, m, [&](int q) {
    double s = 0;
    const long k1 = std::min(m, (q + 1) * chunk);
    for (long k = q * chunk; k < k1; ++k) s += a[k] * b[k];
    return s;
  });
}

// Active cells (d > 0) of an operator.
double count_active(const Stencil& A) {
  return sum_rows(A.ny, long(A.nx) * A.ny, [&](int j) {
    long r = 0;
    for (int c = j * A.nx, c1 = c + A.nx; c < c1; ++c) r += A.d[c] > 0;
    return double(r);
  });
}

// Mean over the `active` cells; subtracted where the operator is singular.
template <class T>
void remove_mean(const BasicStencil<T>& A, T* x, double active) {
  // inactive entries are 0 on entry (b and r are zeroed there, the preconditioners leave them 0)
  const int nx = A.nx, ny = A.ny;
  const long N = long(nx) * ny;
  if (active == 0) return;
  const double mean = sum_rows(ny, N,
                               [&](int j) {
                                 double r = 0;
                                 for (int c = j * nx, c1 = c + nx; c < c1; ++c) r += x[c];
                                 return r;
                               }) /
                      active;
  for_rows(ny, N, [&](int j) {
    for (int c = j * nx, c1 = c + nx; c < c1; ++c) x[c] = A.d[c] > 0 ? T(x[c] - mean) : T(0);
  });
}

template <class T>
void fill_rows(T* x, int nx, int ny, T value) {
  for_rows(ny, long(nx) * ny, [&](int j) { std::fill(x + long(j) * nx, x + long(j + 1) * nx, value); });
}

}  // namespace

struct MultigridPreconditioner {
  virtual ~MultigridPreconditioner() = default;
  /// The coarse operators of `fine` (each solve: the coefficients follow the density).
  virtual void build(const Stencil& fine) = 0;
  /// z = one V-cycle applied to r.
  virtual void apply(const Stencil& fine, const double* r, double* z) = 0;
};

namespace {

// The V-cycle with its arithmetic in T. In single precision (T = float) the smoothing and the
// coarse corrections read and write half the bytes: a red-black sweep over the paper's grid size
// (953 x 60) takes 0.91 ns a cell against 1.79 in double (tests/flume/bench_poisson.cpp, one
// thread, the release build), and the solve to 1e-8 31 % less time at the same iterations or two
// more. CG stays in double: its residual, search directions, step lengths and the tolerance are as
// before; the preconditioner only has to approximate the inverse, and a float one differs from the
// double one by rounding (~1e-7 relative), which costs CG iterations only near tolerances of 1e-12
// (test Poisson.SinglePrecisionVCycleReachesWhatTheDoubleOneReaches; README, the pressure solve).
// The coarse operators are built in double either way and rounded once.
template <class T>
struct VCycle final : MultigridPreconditioner {
  static constexpr bool kSingle = !std::is_same_v<T, double>;
  struct Level {
    Stencil A;           // built in double; level 0: a copy of the fine operator's shape only
    BasicStencil<T> At;  // single precision: A rounded (level 0: the fine operator); double: unused
    std::vector<T> r, z, res, inv;
    double active = 0;  // active cells, for the mean of a singular coarsest level
  };
  std::vector<Level> levels;
  // Red-black sweeps before and after the coarse correction on each level. Measured on the
  // paper's case alone to 17.5 s (1,981 steps, tolerance 1e-8, double): 1 sweep 35.8 iterations a
  // step, the pressure solve 49.5 s; 2 sweeps 14.5, 31.1 s; 3 sweeps 9.9, 25.2 s; 4 sweeps 8.1, 25.5 s.
  static constexpr int kPre = 3, kCoarseSweeps = 10;

  const BasicStencil<T>& op(const Stencil& fine, std::size_t l) const {
    if constexpr (kSingle)
      return levels[l].At;
    else
      return l == 0 ? fine : levels[l].A;
  }

  // Coarse operators from the fine one: 2x2 aggregates, half the Galerkin product (piecewise-
  // constant prolongation overestimates the coarse operator by a factor of two in 2-D).
  void build(const Stencil& fine) override {
    if (levels.empty() || levels[0].A.nx != fine.nx || levels[0].A.ny != fine.ny) {
      levels.clear();
      int nx = fine.nx, ny = fine.ny;
      for (;;) {
        Level L;
        L.A.resize(nx, ny);
        if constexpr (kSingle) L.At.resize(nx, ny);
        L.r.assign(std::size_t(nx) * ny, T(0));
        L.z = L.r;
        L.res = L.r;
        L.inv = L.r;
        levels.push_back(std::move(L));
        if (nx * ny <= 32 || (nx <= 2 && ny <= 2)) break;
        nx = (nx + 1) / 2;
        ny = (ny + 1) / 2;
      }
    }
    {
      T* inv = levels[0].inv.data();
      for_rows(fine.ny, long(fine.nx) * fine.ny, [&](int j) {
        for (int c = j * fine.nx, c1 = c + fine.nx; c < c1; ++c) inv[c] = fine.d[c] > 0 ? T(1.0 / fine.d[c]) : T(0);
      });
    }
    for (std::size_t l = 1; l < levels.size(); ++l) {
      const Stencil& f = l == 1 ? fine : levels[l - 1].A;
      Stencil& c = levels[l].A;
      c.singular = fine.singular;
      T* inv = levels[l].inv.data();
      // one coarse row J gathers fine rows 2J and 2J+1: rows are independent
      for_rows(c.ny, long(f.nx) * f.ny, [&](int J) {
        for (int cc = J * c.nx, c1 = cc + c.nx; cc < c1; ++cc) c.d[cc] = c.e[cc] = c.n[cc] = 0.0;
        for (int j = 2 * J; j < std::min(2 * J + 2, f.ny); ++j)
          for (int i = 0; i < f.nx; ++i) {
            const int fc = i + f.nx * j;
            const int I = i / 2, cc = I + c.nx * J;
            c.d[cc] += f.d[fc];
            if (i + 1 < f.nx) {
              if ((i + 1) / 2 == I)
                c.d[cc] -= 2 * f.e[fc];  // inside the aggregate
              else
                c.e[cc] += f.e[fc];
            }
            if (j + 1 < f.ny) {
              if ((j + 1) / 2 == J)
                c.d[cc] -= 2 * f.n[fc];
              else
                c.n[cc] += f.n[fc];
            }
          }
        for (int k = J * c.nx, k1 = k + c.nx; k < k1; ++k) {
          c.d[k] = c.d[k] > 1e-300 ? 0.5 * c.d[k] : 0.0;
          c.e[k] *= 0.5;
          c.n[k] *= 0.5;
          inv[k] = c.d[k] > 0 ? T(1.0 / c.d[k]) : T(0);
        }
      });
    }
    if constexpr (kSingle)
      for (std::size_t l = 0; l < levels.size(); ++l) {
        const Stencil& from = l == 0 ? fine : levels[l].A;
        BasicStencil<T>& to = levels[l].At;
        to.singular = fine.singular;
        for_rows(from.ny, long(from.nx) * from.ny, [&](int j) {
          for (int c = j * from.nx, c1 = c + from.nx; c < c1; ++c)
            to.d[c] = T(from.d[c]), to.e[c] = T(from.e[c]), to.n[c] = T(from.n[c]);
        });
      }
    levels.back().active = count_active(levels.size() == 1 ? fine : levels.back().A);
  }

  void apply(const Stencil& fine, const double* r, double* z) override {
    if constexpr (kSingle) {
      Level& L = levels[0];
      const long N = long(fine.nx) * fine.ny;
      for_rows(fine.ny, N, [&](int j) {
        for (int c = j * fine.nx, c1 = c + fine.nx; c < c1; ++c) L.r[c] = T(r[c]);
      });
      vcycle(fine, 0, L.r.data(), L.z.data());
      for_rows(fine.ny, N, [&](int j) {
        for (int c = j * fine.nx, c1 = c + fine.nx; c < c1; ++c) z[c] = double(L.z[c]);
      });
    } else {
      vcycle(fine, 0, r, z);
    }
  }

  // Level 0 in single precision: r and z are levels[0].r and .z, and level 0's residual goes to
  // .res as on the coarse levels.
  void vcycle(const Stencil& fine, std::size_t l, const T* r, T* z) {
    const BasicStencil<T>& A = op(fine, l);
    const T* inv = levels[l].inv.data();
    fill_rows(z, A.nx, A.ny, T(0));
    if (l + 1 == levels.size()) {
      for (int s = 0; s < kCoarseSweeps; ++s) {
        gs_sweep(A, inv, r, z, 0);
      }
      for (int s = 0; s < kCoarseSweeps; ++s) {
        gs_sweep(A, inv, r, z, 1);
      }
      if (A.singular) remove_mean(A, z, levels[l].active);
      return;
    }
    for (int s = 0; s < kPre; ++s) gs_sweep(A, inv, r, z, 0);
    Level& L = levels[l];
    A.apply(z, L.res.data());
    Level& C = levels[l + 1];
    const long N = long(A.nx) * A.ny;
    // restriction: coarse row J sums fine rows 2J, 2J+1
    for_rows(C.A.ny, N, [&](int J) {
      T* cr = C.r.data() + long(J) * C.A.nx;
      std::fill(cr, cr + C.A.nx, T(0));
      for (int j = 2 * J; j < std::min(2 * J + 2, A.ny); ++j)
        for (int i = 0; i < A.nx; ++i) {
          const int c = i + A.nx * j;
          cr[i / 2] += r[c] - L.res[c];
        }
    });
    vcycle(fine, l + 1, C.r.data(), C.z.data());
    for_rows(A.ny, N, [&](int j) {
      const T* cz = C.z.data() + long(j / 2) * C.A.nx;
      for (int i = 0; i < A.nx; ++i) {
        const int c = i + A.nx * j;
        if (A.d[c] > 0) z[c] += cz[i / 2];
      }
    });
    for (int s = 0; s < kPre; ++s) gs_sweep(A, inv, r, z, 1);
  }
};

}  // namespace

double PoissonSolver::true_residual(const Stencil& A, const std::vector<double>& b, const std::vector<double>& p) {
  const long N = long(A.nx) * A.ny;
  A.apply(p.data(), q_.data());
  for_rows(A.ny, N, [&](int j) {
    for (int c = j * A.nx, c1 = c + A.nx; c < c1; ++c) r_[c] = b[c] - q_[c];
  });
  if (A.singular) remove_mean(A, r_.data(), active_);
  return dot(r_, r_);
}

double PoissonSolver::round_off_floor(const Stencil& A, const std::vector<double>& b,
                                      const std::vector<double>& p) const {
  const int nx = A.nx, ny = A.ny;
  const double s = sum_rows(ny, long(nx) * ny, [&](int j) {
    double acc = 0;
    for (int i = 0; i < nx; ++i) {
      const int c = i + nx * j;
      double t = std::abs(A.d[c] * p[c]) + std::abs(b[c]);
      if (i + 1 < nx) t += std::abs(A.e[c] * p[c + 1]);
      if (i > 0) t += std::abs(A.e[c - 1] * p[c - 1]);
      if (j + 1 < ny) t += std::abs(A.n[c] * p[c + nx]);
      if (j > 0) t += std::abs(A.n[c - nx] * p[c - nx]);
      acc += t * t;
    }
    return acc;
  });
  return std::numeric_limits<double>::epsilon() * std::sqrt(s);
}

PoissonSolver::PoissonSolver(std::string kind) : kind_(std::move(kind)) {
  if (kind_ != "mg-cg" && kind_ != "mg-cg-double" && kind_ != "jacobi-cg" && kind_ != "eigen-ic-cg")
    throw std::invalid_argument("unknown Poisson solver '" + kind_ + "' (mg-cg, mg-cg-double, jacobi-cg, eigen-ic-cg)");
  if (kind_ == "mg-cg") mg_ = std::make_unique<VCycle<float>>();
  if (kind_ == "mg-cg-double") mg_ = std::make_unique<VCycle<double>>();
}

PoissonSolver::~PoissonSolver() = default;

void PoissonSolver::precondition(const Stencil& A, const double* r, double* z) {
  if (mg_) {
    (in_double_ ? mg_double_ : mg_)->apply(A, r, z);
  } else {
    for_rows(A.ny, long(A.nx) * A.ny, [&](int j) {
      for (int c = j * A.nx, c1 = c + A.nx; c < c1; ++c) z[c] = A.d[c] > 0 ? r[c] / A.d[c] : 0.0;
    });
  }
  if (A.singular) remove_mean(A, z, active_);
}

SolveStats PoissonSolver::solve(const Stencil& A, std::vector<double>& b, std::vector<double>& p, double tol,
                                int max_iter) {
  const auto t0 = std::chrono::steady_clock::now();
  const int N = A.nx * A.ny;
  for_rows(A.ny, N, [&](int j) {
    for (int c = j * A.nx, c1 = c + A.nx; c < c1; ++c)
      if (A.d[c] <= 0) {
        b[c] = 0;
        p[c] = 0;
      }
  });
  active_ = A.singular ? count_active(A) : 0.0;
  if (A.singular) remove_mean(A, b.data(), active_);
  SolveStats st;
  const double bnorm = std::sqrt(dot(b, b));
  auto finish = [&] {
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return st;
  };

  if (kind_ == "eigen-ic-cg") {
    using SpMat = Eigen::SparseMatrix<double>;
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(std::size_t(N) * 5);
    for (int j = 0; j < A.ny; ++j)
      for (int i = 0; i < A.nx; ++i) {
        const int c = i + A.nx * j;
        trip.emplace_back(c, c, A.d[c] > 0 ? A.d[c] : 1.0);
        if (i + 1 < A.nx && A.e[c] != 0) {
          trip.emplace_back(c, c + 1, -A.e[c]);
          trip.emplace_back(c + 1, c, -A.e[c]);
        }
        if (j + 1 < A.ny && A.n[c] != 0) {
          trip.emplace_back(c, c + A.nx, -A.n[c]);
          trip.emplace_back(c + A.nx, c, -A.n[c]);
        }
      }
    SpMat M(N, N);
    M.setFromTriplets(trip.begin(), trip.end());
    Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>> cg;
    cg.setTolerance(tol);
    cg.setMaxIterations(max_iter);
    cg.compute(M);
    Eigen::Map<Eigen::VectorXd> bv(b.data(), N), pv(p.data(), N);
    Eigen::VectorXd x = cg.solveWithGuess(bv, pv);
    pv = x;
    st.iterations = int(cg.iterations());
    st.residual = bnorm > 0 ? (bv - M * pv).norm() / bnorm : 0.0;
    if (cg.info() != Eigen::Success && st.residual > tol)
      throw std::runtime_error("pressure solve (eigen-ic-cg) did not converge in " + std::to_string(max_iter) +
                               " iterations: residual " + std::to_string(st.residual));
    return finish();
  }

  r_.resize(N);
  z_.resize(N);
  q_.resize(N);
  s_.resize(N);
  double rr = true_residual(A, b, p);
  if (!std::isfinite(rr) || !std::isfinite(bnorm)) {
    st.finite = false;
    st.residual = std::numeric_limits<double>::quiet_NaN();
    return finish();
  }
  if (bnorm == 0.0 || std::sqrt(rr) <= tol * bnorm) {
    st.residual = bnorm > 0 ? std::sqrt(rr) / bnorm : 0.0;
    return finish();
  }
  in_double_ = false;
  if (mg_) mg_->build(A);
  // CG's start from the residual in r_ (first, and after a restart): s = z = M r; returns r . z
  auto start_from_residual = [&] {
    precondition(A, r_.data(), z_.data());
    for_rows(A.ny, N, [&](int j) {
      std::copy(z_.data() + long(j) * A.nx, z_.data() + long(j + 1) * A.nx, s_.data() + long(j) * A.nx);
    });
    return dot(r_, z_);
  };
  double rz = start_from_residual();
  double best = kInfinity;
  int best_it = 0;
  for (int it = 1; it <= max_iter; ++it) {
    A.apply(s_.data(), q_.data());
    const double alpha = rz / dot(s_, q_);
    rr = sum_rows(A.ny, N, [&](int j) {
      double s = 0;
      for (int c = j * A.nx, c1 = c + A.nx; c < c1; ++c) {
        p[c] += alpha * s_[c];
        r_[c] -= alpha * q_[c];
        s += r_[c] * r_[c];
      }
      return s;
    });
    st.iterations = it;
    st.residual = std::sqrt(rr) / bnorm;
    if (st.residual <= tol && st.went_double) {
      // CG went on from b - A p with the double V-cycle: its own residual may then run below
      // what b - A p can be; the solve is what b - A p says (converged, or at the floor)
      const double recursive = st.residual;
      const double r_true = std::sqrt(true_residual(A, b, p)) / bnorm;
      st.floor = round_off_floor(A, b, p) / bnorm;
      st.residual = std::max(recursive, r_true);
      st.at_floor = r_true > tol;
      if (r_true <= tol || r_true <= kFloorFactor * st.floor) return finish();
      throw std::runtime_error(
          fmt::format("pressure solve ({}) converged in its own residual {:.3g} but b - A p is {:.3g}, above "
                      "flume.solver.tolerance = {:.3g} and 10x the round-off floor {:.3g}",
                      kind_, recursive, r_true, tol, st.floor));
    }
    if (st.residual <= tol) return finish();
    if (!std::isfinite(st.residual)) {
      st.finite = false;
      return finish();
    }
    if (st.residual < 0.5 * best) {
      best = st.residual, best_it = it;
    } else if (it - best_it >= stall_iterations()) {
      // No halving for a while: look at b - A p. Measured on 8.4 million cells: CG's recursive
      // residual stops at 5.2e-10 while b - A p is 1.2e-9 and the round-off floor 2.9e-9: nothing
      // more is to be had, and below kFloorFactor x the floor the solve is done. Where the
      // recursive residual has drifted from b - A p (by more than 2x) CG restarts from b - A p.
      // Otherwise CG is only slow (an air pocket under water: a block of cells coupled a
      // thousand times more strongly to each other than to the water around them, whose mean
      // pressure no smoother reaches; 89 iterations to 1e-8 on the breaking crest at 30.36 s of
      // the paper's one-way run) and goes on: a restart would throw away what it has learnt.
      const double recursive = st.residual;
      const std::vector<double> r_kept = r_;
      rr = true_residual(A, b, p);
      st.residual = std::sqrt(rr) / bnorm;
      if (st.residual <= tol) return finish();
      st.floor = round_off_floor(A, b, p) / bnorm;
      if (st.residual <= kFloorFactor * st.floor && kind_ == "mg-cg" && !in_double_) {
        // The single-precision V-cycle limits how far CG gets: on the dam break at a/640 (8.4
        // million cells) it stalled at 9.1e-9 where the double one reaches 1.2e-9 (test
        // flume_fine_grid). Go on from b - A p with the double V-cycle.
        if (!mg_double_) mg_double_ = std::make_unique<VCycle<double>>();
        mg_double_->build(A);
        in_double_ = true;
        st.went_double = true;
        ++st.restarts;
        best = st.residual, best_it = it;
        rz = start_from_residual();
        continue;
      }
      if (st.residual <= kFloorFactor * st.floor) {
        st.at_floor = true;
        return finish();
      }
      best_it = it;
      if (st.residual <= 2 * recursive) {
        best = recursive;
        r_ = r_kept;  // CG's own residual, with the search direction it belongs to
      } else {
        ++st.restarts;
        best = st.residual;
        rz = start_from_residual();
        continue;
      }
    }
    precondition(A, r_.data(), z_.data());
    const double rz_new = dot(r_, z_);
    const double beta = rz_new / rz;
    rz = rz_new;
    for_rows(A.ny, N, [&](int j) {
      for (int c = j * A.nx, c1 = c + A.nx; c < c1; ++c) s_[c] = z_[c] + beta * s_[c];
    });
  }
  throw std::runtime_error(
      fmt::format("pressure solve ({}) did not converge in {} iterations: relative residual "
                  "{:.3g} above flume.solver.tolerance = {:.3g} (flume.solver.max_iterations)",
                  kind_, max_iter, st.residual, tol));
}

}  // namespace flume
