#include "wave_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flume/waves/dispersion.hpp"

namespace dem {

GodaResult goda(const GodaInput& in) {
  using std::numbers::pi;
  GodaResult r{};
  r.L = flume::waves::wavelength_from_period(in.T, in.h, in.g);
  const double h_b = in.h_b > 0 ? in.h_b : in.h, cb = std::cos(in.beta);
  const double x = 4 * pi * in.h / r.L;
  r.eta_star = 0.75 * (1 + cb) * in.H_D;
  r.alpha1 = 0.6 + 0.5 * std::pow(x / std::sinh(x), 2);
  r.alpha2 = std::min((h_b - in.d) / (3 * h_b) * std::pow(in.H_D / in.d, 2), 2 * in.d / in.H_D);
  const double ch = std::cosh(2 * pi * in.h / r.L);
  r.alpha3 = 1 - in.h_prime / in.h * (1 - 1 / ch);
  // Takahashi's impulsive coefficient
  const double bm = in.BM / r.L - 0.12, dh = 0.4 - in.d / in.h;
  const double d11 = 0.93 * bm + 0.36 * dh, d22 = -0.36 * bm + 0.93 * dh;
  const double d1 = d11 <= 0 ? 20 * d11 : 15 * d11, d2 = d22 <= 0 ? 4.9 * d22 : 3 * d22;
  const double aI1 = d22 <= 0 ? std::cos(d2) / std::cosh(d1) : 1 / (std::cosh(d1) * std::sqrt(std::cosh(d2)));
  const double aI0 = in.H_D <= 2 * in.d ? in.H_D / in.d : 2.0;
  r.alphaI = aI0 * aI1;
  const double a_star = in.takahashi ? std::max(r.alpha2, r.alphaI) : r.alpha2;
  const double rgH = in.rho * in.g * in.H_D;
  r.p1 = 0.5 * (1 + cb) * (r.alpha1 + a_star * cb * cb) * rgH;
  r.p2 = r.p1 / ch;
  r.p3 = r.alpha3 * r.p1;
  r.p4 = r.eta_star > in.hc ? r.p1 * (1 - in.hc / r.eta_star) : 0.0;
  r.pu = 0.5 * (1 + cb) * r.alpha1 * r.alpha3 * rgH;
  r.hc_star = std::min(r.eta_star, in.hc);
  const double hp = in.h_prime, hs = r.hc_star;
  r.P = 0.5 * (r.p1 + r.p3) * hp + 0.5 * (r.p1 + r.p4) * hs;
  r.M_P = (2 * r.p1 + r.p3) * hp * hp / 6 + 0.5 * (r.p1 + r.p4) * hp * hs + (r.p1 + 2 * r.p4) * hs * hs / 6;
  r.U = 0.5 * r.pu * in.B;
  r.M_U = 2.0 / 3.0 * r.U * in.B;
  return r;
}

SainflouResult sainflou(double H, double T, double d_w, bool crest, double rho, double g, int points) {
  SainflouResult r{};
  r.L = flume::waves::wavelength_from_period(T, d_w, g);
  const double k = 2 * std::numbers::pi / r.L, S = std::sinh(k * d_w), C = std::cosh(k * d_w);
  const double Hs = crest ? H : -H;
  auto at = [&](double y0, double& y, double& p) {
    const double s = std::sinh(k * (d_w + y0)), c = std::cosh(k * (d_w + y0));
    y = y0 + Hs * s / S + std::numbers::pi * H * (H / r.L) * s * c / (S * S);
    p = rho * g * (-y0 - Hs * std::sinh(k * y0) / (S * C));
  };
  double y_prev, p_prev;
  at(-d_w, y_prev, p_prev);
  r.foot_pressure = p_prev;
  for (int i = 1; i <= points; ++i) {
    double y, p;
    at(-d_w + d_w * i / points, y, p);
    const double dy = y - y_prev;
    r.force += 0.5 * (p + p_prev) * dy;
    r.moment += 0.5 * (p * (y + d_w) + p_prev * (y_prev + d_w)) * dy;
    y_prev = y, p_prev = p;
  }
  r.top = y_prev;
  return r;
}

}  // namespace dem
