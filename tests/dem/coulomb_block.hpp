// The Coulomb sliding block (REFERENCES 4.1 and 4.3; Newmark 1965), integrated independently of
// the DEM for its tests: m x'' = P(t) - R(t) sign(x') while sliding, sticking while |P| <= R.
// Explicit steps of `dt` with the forces at mid-step; a step in which the velocity would change
// sign ends at rest (friction stops the block within it).
#pragma once
#include <algorithm>
#include <cmath>

namespace dem_test {

struct BlockPath {
  double final_x = 0, max_x = 0;
};

/// P(t) and R(t) are callables (N); the block starts at rest at x = 0 at t0 and runs to t_end.
template <class Push, class Resistance>
BlockPath coulomb_block(Push P, Resistance R, double mass, double t0, double t_end, double dt = 1e-6) {
  double x = 0, v = 0;
  BlockPath b;
  const long n = std::lround(std::ceil((t_end - t0) / dt - 1e-9));
  for (long k = 0; k < n; ++k) {
    const double t = t0 + (k + 0.5) * dt, p = P(t), r = R(t);
    double a = 0;
    if (v != 0.0 || std::abs(p) > r) a = (p - r * std::copysign(1.0, v != 0.0 ? v : p)) / mass;
    double v1 = v + a * dt;
    if (v != 0.0 && v1 * v < 0) v1 = 0.0;
    x += 0.5 * (v + v1) * dt, v = v1;
    b.max_x = std::max(b.max_x, x);
  }
  b.final_x = x;
  return b;
}

}  // namespace dem_test
