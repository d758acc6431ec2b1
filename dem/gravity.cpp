#include "gravity.hpp"

#include <cmath>
#include <numbers>

namespace dem {

void add_weight(Particles& p, Bodies& b, const Settings& s) {
  const std::size_t n = p.size();
  const bool water = !std::isnan(s.still_water_level);
  const double buoy = s.water_density * std::numbers::pi * s.thickness;  // times R^2 gives rho_w V
  for (std::size_t i = 0; i < n; ++i) {
    if (p.inv_mass[i] == 0.0) continue;  // fixed discs and body members
    double m = p.mass[i];
    if (water && p.y[i] < s.still_water_level) m -= buoy * p.radius[i] * p.radius[i];
    p.fx[i] += m * s.gx;
    p.fy[i] += m * s.gy;
  }
  for (std::size_t k = 0; k < b.size(); ++k) {
    b.fx[k] += b.mass[k] * s.gx;
    b.fy[k] += b.mass[k] * s.gy;
  }
}

}  // namespace dem
