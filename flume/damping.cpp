// Damping zones (sponge layers): the velocity relaxes towards rest between x0 and x1 (x1 < x0:
// a zone on the left of the flume, strongest at its left end),
//
//   a = -s(x) u,   s(x) = S ((x - x0) / (x1 - x0))^2   (1/s),   on u (x-faces) and v (y-faces),
//
// so a wave running into the zone loses its energy gradually instead of reflecting from the end
// wall (the smooth rise keeps the zone's own reflection small). Constructed only when a case
// names a zone (`[[flume.damping]]`). Stability: explicit, a decay u (1 - s dt) that stays
// monotone for dt <= 1 / S_max.
#include <algorithm>
#include <cmath>
#include <vector>

#include "flume.hpp"
#include "parallel.hpp"

namespace flume {

namespace {
class Damping final : public MomentumTerm {
 public:
  Damping(const Grid& g, const std::vector<DampingZone>& zones) {
    su_.assign(std::size_t(g.nfx()), 0.0);
    sv_.assign(std::size_t(g.nfy()), 0.0);
    auto s = [&](double x) {
      double r = 0;
      for (const DampingZone& z : zones) {
        // x1 < x0: the zone lies on [x1, x0] and rises towards the left
        const bool in = z.x1 > z.x0 ? (x > z.x0 && x <= z.x1) : (x < z.x0 && x >= z.x1);
        if (in) r = std::max(r, z.strength * std::pow((x - z.x0) / (z.x1 - z.x0), 2));
      }
      return r;
    };
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i <= g.nx; ++i) su_[std::size_t(g.fx(i, j))] = s(g.xf[std::size_t(i)]);
    for (int j = 0; j <= g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) sv_[std::size_t(g.fy(i, j))] = s(g.xc[std::size_t(i)]);
    for (const DampingZone& z : zones) s_max_ = std::max(s_max_, z.strength);
  }
  const char* name() const override { return "damping zone"; }
  double max_dt(const Flume&) const override { return s_max_ > 0 ? 1.0 / s_max_ : INFINITY; }
  void add(const Flume& fl, std::vector<double>& au, std::vector<double>& av) override {
    const Fields& f = fl.fields();
    const long cells = fl.grid().cells();
    for_span(long(au.size()), cells, [&](long k0, long k1) {
      for (long k = k0; k < k1; ++k) au[k] -= su_[k] * f.u[k];
    });
    for_span(long(av.size()), cells, [&](long k0, long k1) {
      for (long k = k0; k < k1; ++k) av[k] -= sv_[k] * f.v[k];
    });
  }

 private:
  std::vector<double> su_, sv_;  // s at every face (1/s); 0 outside the zones
  double s_max_ = 0;
};
}  // namespace

std::unique_ptr<MomentumTerm> make_damping(const Grid& g, const std::vector<DampingZone>& zones) {
  return std::make_unique<Damping>(g, zones);
}

}  // namespace flume
