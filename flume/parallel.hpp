// Loops over rows that go parallel (OpenMP) only when the work pays for a team: entering an
// OpenMP region costs microseconds even with an `if` clause, more than a coarse multigrid level's
// whole sweep, so small loops stay serial without touching the runtime.
#pragma once
#ifdef _OPENMP
#include <omp.h>
#endif

namespace flume {

/// Cells above which a loop is shared among threads.
inline constexpr long kParallelCells = 16384;

inline int thread_count() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

/// OpenMP threads for this process's loops; 0 leaves the runtime's choice.
inline void set_thread_count(int n) {
#ifdef _OPENMP
  if (n > 0) omp_set_num_threads(n);
#else
  (void)n;
#endif
}

/// fn(j) for j in [0, n); parallel when `cells` is large and more than one thread is allowed.
template <class Fn>
inline void for_rows(int n, long cells, Fn&& fn) {
#ifdef _OPENMP
  if (cells >= kParallelCells && omp_get_max_threads() > 1) {
#pragma omp parallel for schedule(static)
    for (int j = 0; j < n; ++j) fn(j);
    return;
  }
#endif
  (void)cells;
  for (int j = 0; j < n; ++j) fn(j);
}

/// sum of fn(j) for j in [0, n), the same way.
template <class Fn>
inline double sum_rows(int n, long cells, Fn&& fn) {
  double s = 0;
#ifdef _OPENMP
  if (cells >= kParallelCells && omp_get_max_threads() > 1) {
#pragma omp parallel for schedule(static) reduction(+ : s)
    for (int j = 0; j < n; ++j) s += fn(j);
    return s;
  }
#endif
  (void)cells;
  for (int j = 0; j < n; ++j) s += fn(j);
  return s;
}

}  // namespace flume
