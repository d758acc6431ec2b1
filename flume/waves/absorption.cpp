// Active absorption filters; equations in absorption.hpp.
#include "flume/waves/absorption.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "flume/waves/dispersion.hpp"
#include "flume/waves/wavemaker.hpp"

namespace flume::waves {

double evanescent_elevation_factor(double omega, double h, double g, int modes) {
  // y = kappa_n h solves nu cos y + y sin y = 0 (nu + y tan y = 0 without its poles) on
  // ((n - 1/2) pi, n pi); safeguarded Newton from the large-n estimate n pi - nu / (n pi).
  const double nu = omega * omega * h / g;
  double sum = 0;
  for (int n = 1; n <= modes; ++n) {
    double lo = (n - 0.5) * M_PI, hi = n * M_PI, y = hi - nu / (n * M_PI);
    if (!(y > lo && y < hi)) y = 0.5 * (lo + hi);
    for (int it = 0; it < 100; ++it) {
      const double f = nu * std::cos(y) + y * std::sin(y);
      // f > 0 towards lo when n is odd; keep the bracket
      const bool f_like_lo = (n % 2 == 1) ? f > 0 : f < 0;
      (f_like_lo ? lo : hi) = y;
      const double df = (1 - nu) * std::sin(y) + y * std::cos(y);
      double next = y - f / df;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::abs(next - y) < 1e-15 * y) {
        y = next;
        break;
      }
      y = next;
    }
    const double kappa = y / h;
    sum += (std::sin(y) / kappa) / (0.5 * h + std::sin(2 * y) / (4 * kappa)) * std::cos(y) / kappa;
  }
  // Tail: the terms tend to -2 nu h / (pi n)^3; sum_{n > M} n^-3 ~ 1 / (2 M^2) + 1 / (2 M^3).
  const double M = modes;
  sum += -2 * nu * h / (M_PI * M_PI * M_PI) * (1 / (2 * M * M) - 1 / (2 * M * M * M));
  return sum / g;
}

ActiveAbsorber::ActiveAbsorber(const AbsorberSpec& s) : spec_(s) {
  if (!(std::isfinite(s.depth) && s.depth > 0))
    throw std::invalid_argument("absorber depth h = " + std::to_string(s.depth) + " m: must be finite and > 0");
  if (!(std::isfinite(s.gravity) && s.gravity > 0))
    throw std::invalid_argument("gravity g = " + std::to_string(s.gravity) + " m/s^2: must be finite and > 0");
  tau_ = std::sqrt(s.depth / s.gravity);
  K_ = 1 / tau_;  // sqrt(g / h)
  switch (s.kind) {
    case AbsorberKind::shallow_water:
      break;
    case AbsorberKind::tuned: {
      if (!(std::isfinite(s.design_period) && s.design_period > 0))
        throw std::invalid_argument("tuned absorber: design period T_d = " + std::to_string(s.design_period) +
                                    " s: must be finite and > 0");
      // K / (1 + i a Omega) = G*(omega_d), Omega = omega_d tau: a Omega = tan(-arg G*), K = |G*| |1 + i a Omega|.
      const double omega = 2 * M_PI / s.design_period, Omega = omega * tau_;
      const auto ideal = ideal_gain(omega);
      const double lag = std::max(0.0, -std::arg(ideal));
      a1_ = std::tan(lag) / Omega;
      K_ = std::abs(ideal) * std::hypot(1.0, a1_ * Omega);
      break;
    }
    case AbsorberKind::broadband:
      if (s.gauge_at_paddle) {
        if (s.boosted)
          b1_ = kB1p, b2_ = kB2p, a1_ = kA1p, a2_ = kA2p;
        else
          b1_ = kB1u, b2_ = kB2u, a1_ = kA1u, a2_ = kA2u;
      } else {
        b1_ = kB1, b2_ = kB2, a1_ = kA1, a2_ = kA2;
      }
      break;
  }
}

std::complex<double> ActiveAbsorber::ideal_gain(double omega) const {
  const double h = spec_.depth, g = spec_.gravity, kh = wavenumber(omega, h, g) * h;
  const double q = omega / piston_height_to_stroke(kh);
  if (!spec_.gauge_at_paddle) return q;
  const std::complex<double> E(0, omega * evanescent_elevation_factor(omega, h, g));
  return q / (1.0 - E * q);
}

std::complex<double> ActiveAbsorber::gain(double omega) const {
  const std::complex<double> s(0, omega * tau_);
  return K_ * (1.0 + b1_ * s + b2_ * s * s) / (1.0 + a1_ * s + a2_ * s * s);
}

std::complex<double> ActiveAbsorber::reflection(double omega) const {
  const double h = spec_.depth, g = spec_.gravity, kh = wavenumber(omega, h, g) * h;
  const double q = omega / piston_height_to_stroke(kh);
  const std::complex<double> E =
      spec_.gauge_at_paddle ? std::complex<double>(0, omega * evanescent_elevation_factor(omega, h, g)) : 0.0;
  const auto G = gain(omega);
  return (q - G + G * E * q) / (q + G + G * E * q);
}

ActiveAbsorber::Next ActiveAbsorber::advance(double dt, double e) const {
  const double h = dt / tau_, q = 0.5 * h;
  if (a2_ > 0) {
    // Trapezoidal step of x' = A x + B e in t / tau: (I - hA/2) x+ = (I + hA/2) x + (h/2) B (e + e+),
    // A = [[0, 1], [-1/a2, -a1/a2]], B = [0, 1/a2].
    const double a21 = -1 / a2_, a22 = -a1_ / a2_, b = 1 / a2_;
    const double r1 = x1_ + q * x2_;
    const double r2 = q * a21 * x1_ + (1 + q * a22) * x2_ + q * b * (e_ + e);
    const double m12 = -q, m21 = -q * a21, m22 = 1 - q * a22, det = m22 - m12 * m21;
    const double x1 = (m22 * r1 - m12 * r2) / det, x2 = (r2 - m21 * r1) / det;
    const double D = b2_ / a2_, c1 = b1_ - a1_ * D, c0 = 1 - D;
    return {x1, x2, K_ * (c0 * x1 + c1 * x2 + D * e)};
  }
  if (a1_ > 0) {
    // x' = (e - x) / a1, y = K (D e + (1 - D) x), D = b1 / a1.
    const double x1 = ((1 - q / a1_) * x1_ + q / a1_ * (e_ + e)) / (1 + q / a1_);
    const double D = b1_ / a1_;
    return {x1, 0, K_ * (D * e + (1 - D) * x1)};
  }
  return {0, 0, K_ * e};
}

double ActiveAbsorber::peek(double dt, double e) const { return -advance(dt, e).y; }

double ActiveAbsorber::correct(double dt, double eta_measured, double eta_target) {
  const double e = eta_measured - eta_target;
  const Next n = advance(dt, e);
  x1_ = n.x1;
  x2_ = n.x2;
  e_ = e;
  return -n.y;
}

void ActiveAbsorber::reset() { x1_ = x2_ = e_ = 0; }

}  // namespace flume::waves
