#include "probes.hpp"

#include <cmath>
#include <limits>

namespace flume {

double surface_elevation(const Flume& fl, double x, double still_level) {
  const Grid& g = fl.grid();
  const auto& F = fl.fields().F;
  const auto& Vc = fl.apertures().Vc;
  const int i = g.column_of(x);
  double h = g.yf[0];
  for (int j = 0; j < g.ny; ++j) {
    const int c = g.c(i, j);
    h += ((1 - Vc[c]) + F[c] * Vc[c]) * g.dy[j];
  }
  return h - still_level;
}

double surge_front(const Flume& fl) {
  const Grid& g = fl.grid();
  const auto& F = fl.fields().F;
  int last = -1;
  while (last + 1 < g.nx && F[g.c(last + 1, 0)] >= 0.5) ++last;
  if (last < 0) return 0.0;
  if (last == g.nx - 1) return g.xf[g.nx] - g.xf[0];
  const double f0 = F[g.c(last, 0)], f1 = F[g.c(last + 1, 0)];
  const double x0 = g.xc[last], x1 = g.xc[last + 1];
  return x0 + (x1 - x0) * (f0 - 0.5) / (f0 - f1) - g.xf[0];
}

namespace {
double interp(const std::vector<FrontPoint>& s, double T) {
  if (s.empty() || T < s.front().T || T > s.back().T) return std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k + 1 < s.size(); ++k)
    if (T <= s[k + 1].T) {
      const double w = s[k + 1].T > s[k].T ? (T - s[k].T) / (s[k + 1].T - s[k].T) : 0.0;
      return s[k].Z + w * (s[k + 1].Z - s[k].Z);
    }
  return s.back().Z;
}
}  // namespace

double front_rms(const std::vector<FrontPoint>& sim, const std::vector<FrontPoint>& ref, double shift) {
  double s2 = 0;
  for (const FrontPoint& r : ref) {
    const double e = (interp(sim, r.T - shift) - r.Z) / r.Z;
    s2 += e * e;
  }
  return std::sqrt(s2 / double(ref.size()));
}

std::vector<double> best_front_shift(const std::vector<FrontPoint>& sim, const std::vector<FrontPoint>& ref,
                                     double s_min, double s_max, double ds) {
  double best_s = s_min, best = std::numeric_limits<double>::infinity();
  for (double s = s_min; s <= s_max + 1e-12; s += ds) {
    const double e = front_rms(sim, ref, s);
    if (e < best) {
      best = e;
      best_s = s;
    }
  }
  return {best_s, best};
}

}  // namespace flume
