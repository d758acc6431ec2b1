#include "gravity.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dem {

void set_weight(Particles& p, Bodies& b, const Settings& s) {
  const std::size_t n = p.size();
  const double* __restrict mass = p.mass.data();
  const double* __restrict inv_mass = p.inv_mass.data();
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  if (std::isnan(s.still_water_level)) {
    for (std::size_t i = 0; i < n; ++i) {
      const double m = inv_mass[i] > 0.0 ? mass[i] : 0.0;  // fixed discs and body members: none
      fx[i] = m * s.gx;
      fy[i] = m * s.gy;
    }
  } else {
    const double buoy = s.water_density * std::numbers::pi * s.thickness;  // times R^2 gives rho_w V
    for (std::size_t i = 0; i < n; ++i) {
      double m = inv_mass[i] > 0.0 ? mass[i] : 0.0;
      if (m > 0.0 && p.y[i] < s.still_water_level) m -= buoy * p.radius[i] * p.radius[i];
      fx[i] = m * s.gx;
      fy[i] = m * s.gy;
    }
    // Superquadrics displace their own area, not pi R^2 of their bounding circle.
    const SuperquadricShapes& S = p.shapes;
    for (std::size_t k = 0; k < S.size(); ++k) {
      const auto i = static_cast<std::size_t>(S.particle[k]);
      if (!(inv_mass[i] > 0.0) || !(p.y[i] < s.still_water_level)) continue;
      const double dm = buoy * p.radius[i] * p.radius[i] - s.water_density * S.area[k] * s.thickness;
      fx[i] += dm * s.gx;
      fy[i] += dm * s.gy;
    }
  }
  std::fill(p.torque.begin(), p.torque.end(), 0.0);
  for (std::size_t k = 0; k < b.size(); ++k) {
    b.fx[k] = b.mass[k] * s.gx;
    b.fy[k] = b.mass[k] * s.gy;
    b.torque[k] = 0.0;
  }
}

}  // namespace dem
