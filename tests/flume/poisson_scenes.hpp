// Pressure operators shared by the pressure-solve tests.
#pragma once
#include <vector>

#include "flume/poisson.hpp"

namespace flume::test {

/// Water (rho 1000) under air (rho 1): 1/rho face coefficients on a unit grid, closed (singular)
/// or with p = 0 above the top row.
inline Stencil water_under_air(int nx, int ny, bool open_top) {
  Stencil A;
  A.resize(nx, ny);
  auto rho = [&](int j) { return j < ny / 2 ? 1000.0 : 1.0; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int c = i + nx * j;
      if (i + 1 < nx) {
        A.e[c] = 1.0 / rho(j);
        A.d[c] += A.e[c];
        A.d[c + 1] += A.e[c];
      }
      if (j + 1 < ny) {
        A.n[c] = 2.0 / (rho(j) + rho(j + 1));
        A.d[c] += A.n[c];
        A.d[c + nx] += A.n[c];
      }
    }
  if (open_top)
    for (int i = 0; i < nx; ++i) A.d[i + nx * (ny - 1)] += 2.0 / rho(ny - 1);
  A.singular = !open_top;
  return A;
}

/// Water to 0.6 of the height with air above, p = 0 above the top row, and `bubbles` pockets of
/// air (3 to 8 cells by 2 to 5) in the water at positions drawn from `seed`: each pocket's cells
/// are coupled a thousand times more strongly to each other than to the water around them.
/// Face coefficients 2 / (rho_a + rho_b) on a unit grid.
inline Stencil bubbly_water(int nx, int ny, int bubbles, unsigned seed) {
  std::vector<double> rho(std::size_t(nx) * ny, 1.0);
  for (int j = 0; j < ny * 6 / 10; ++j)
    for (int i = 0; i < nx; ++i) rho[std::size_t(i + nx * j)] = 1000.0;
  unsigned x = seed;
  auto next = [&](int n) {  // a small LCG: the scene is the same on every platform
    x = x * 1664525u + 1013904223u;
    return int((x >> 8) % unsigned(n));
  };
  for (int k = 0; k < bubbles; ++k) {
    const int w = 3 + next(6), h = 2 + next(4);
    const int i0 = 1 + next(nx - w - 2), j0 = 1 + next(ny * 6 / 10 - h - 2);
    for (int j = j0; j < j0 + h; ++j)
      for (int i = i0; i < i0 + w; ++i) rho[std::size_t(i + nx * j)] = 1.0;
  }
  Stencil A;
  A.resize(nx, ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int c = i + nx * j;
      if (i + 1 < nx) {
        A.e[c] = 2.0 / (rho[std::size_t(c)] + rho[std::size_t(c + 1)]);
        A.d[c] += A.e[c];
        A.d[c + 1] += A.e[c];
      }
      if (j + 1 < ny) {
        A.n[c] = 2.0 / (rho[std::size_t(c)] + rho[std::size_t(c + nx)]);
        A.d[c] += A.n[c];
        A.d[c + nx] += A.n[c];
      }
    }
  for (int i = 0; i < nx; ++i) A.d[i + nx * (ny - 1)] += 2.0;
  return A;
}

}  // namespace flume::test
