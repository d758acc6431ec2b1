// The multigrid smoother: red-black Gauss-Seidel on the 5-point operator of poisson.hpp, the
// two colours of a sweep fused into one pass over the rows (and row bands when threaded).
// Units follow the operator: z and r as p and b. In the precision of the operator (T: the
// multigrid's single-precision copy, or double).
#pragma once
#include "parallel.hpp"
#include "poisson.hpp"

namespace flume {

// Red-black Gauss-Seidel on the cells of one colour ((i + j) % 2 == colour) of row j; inv is
// 1/diagonal, 0 on inactive cells (which so stay 0).
template <class T>
inline void gs_row(const BasicStencil<T>& A, const T* inv, const T* r, T* z, int j, int colour) {
  const int nx = A.nx, ny = A.ny;
  const int row = j * nx;
  auto at = [&](int i) {
    const int c = row + i;
    T s = r[c];
    if (i + 1 < nx) s += A.e[c] * z[c + 1];
    if (i > 0) s += A.e[c - 1] * z[c - 1];
    if (j + 1 < ny) s += A.n[c] * z[c + nx];
    if (j > 0) s += A.n[c - nx] * z[c - nx];
    z[c] = s * inv[c];
  };
  const int i0 = (j + colour) & 1;
  if (j == 0 || j == ny - 1 || nx < 3) {
    for (int i = i0; i < nx; i += 2) at(i);
    return;
  }
  if (i0 == 0) at(0);
  const T* e = A.e.data() + row;
  const T* nn = A.n.data() + row;
  const T* ns = A.n.data() + row - nx;
  const T* rr = r + row;
  const T* iv = inv + row;
  T* zz = z + row;
  const int i_first = i0 == 0 ? 2 : 1;
  for (int i = i_first; i < nx - 1; i += 2)
    zz[i] = (rr[i] + e[i] * zz[i + 1] + e[i - 1] * zz[i - 1] + nn[i] * zz[i + nx] + ns[i] * zz[i - nx]) * iv[i];
  if (((nx - 1 + j + colour) & 1) == 0) at(nx - 1);
}

// One full red-black sweep, colour `first` then the other, fused into one pass over the rows:
// colour `first` on row j, then the other colour on row j-1, whose four neighbours are all of
// colour `first` and already updated, while row j's first-colour update still saw the old
// second colour of rows j-1..j+1. The result is that of two half sweeps exactly, with each
// array read once instead of twice. In row bands (one per thread) the second colour of a band's
// edge rows needs the neighbour band's first colour: those rows wait for one barrier.
template <class T>
inline void gs_sweep(const BasicStencil<T>& A, const T* inv, const T* r, T* z, int first) {
  const int ny = A.ny, second = 1 - first;
  auto band = [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j) {
      gs_row(A, inv, r, z, j, first);
      if (j - 1 > j0) gs_row(A, inv, r, z, j - 1, second);  // j - 1 is inside the band
    }
  };
  auto edges = [&](int j0, int j1) {
    if (j1 <= j0) return;
    gs_row(A, inv, r, z, j0, second);
    if (j1 - 1 > j0) gs_row(A, inv, r, z, j1 - 1, second);
  };
#ifdef _OPENMP
  if (long(A.nx) * ny >= kParallelCells && omp_get_max_threads() > 1) {
#pragma omp parallel
    {
      const auto [j0, j1] = static_band(ny, omp_get_thread_num(), omp_get_num_threads());
      band(j0, j1);
#pragma omp barrier
      edges(j0, j1);
    }
    return;
  }
#endif
  band(0, ny);
  edges(0, ny);
}

}  // namespace flume
