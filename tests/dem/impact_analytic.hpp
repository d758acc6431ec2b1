// Analytic normal impact of a linear spring-dashpot contact, m x'' + c x' + k x = 0 from
// x(0) = 0, x'(0) = v0 (REFERENCES 6.1; Schwager & Poeschel 2007, Granular Matter 9:465-469).
//   x(t) = v0/omega_d exp(-zeta omega t) sin(omega_d t),  omega = sqrt(k/m),
//   omega_d = omega sqrt(1 - zeta^2), zeta = c / (2 sqrt(m k)).
// "plain" (divider of eq. 19): the contact ends at x = 0, t_c = pi/omega_d,
//   e = exp(-pi zeta / sqrt(1 - zeta^2)).
// "no tension" (clamp): it ends when k x + c x' first reaches 0; found by bisection on x(t).
#pragma once
#include <cmath>
#include <numbers>

namespace dem::test {

struct Impact {
  double e, t_c;
};

inline Impact impact_plain(double m, double k, double c) {
  const double w = std::sqrt(k / m), z = c / (2 * std::sqrt(m * k));
  return {std::exp(-std::numbers::pi * z / std::sqrt(1 - z * z)), std::numbers::pi / (w * std::sqrt(1 - z * z))};
}

inline Impact impact_no_tension(double m, double k, double c) {
  const double w = std::sqrt(k / m), z = c / (2 * std::sqrt(m * k)), wd = w * std::sqrt(1 - z * z);
  auto x = [&](double t) { return std::exp(-z * w * t) * std::sin(wd * t) / wd; };  // v0 = 1
  auto v = [&](double t) { return std::exp(-z * w * t) * (std::cos(wd * t) - z * w / wd * std::sin(wd * t)); };
  auto force = [&](double t) { return k * x(t) + c * v(t); };
  // f(0+) = c v0 > 0; f first becomes zero between the velocity reversal and x = 0.
  double lo = 1e-12, hi = std::numbers::pi / wd;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (force(mid) > 0 ? lo : hi) = mid;
  }
  return {-v(lo), lo};
}

}  // namespace dem::test
