#include "plic.hpp"

#include <algorithm>
#include <cmath>

namespace flume::plic {

namespace {
// Fraction of the unit square under m1 x + m2 y <= a, m1, m2 >= 0, m1 + m2 = 1, m1 <= m2.
double unit_fraction(double m1, double m2, double a) {
  if (a <= 0.0) return 0.0;
  if (a >= 1.0) return 1.0;
  if (a < m1) return a * a / (2.0 * m1 * m2);
  if (a <= m2) return (a - 0.5 * m1) / m2;
  const double b = 1.0 - a;
  return 1.0 - b * b / (2.0 * m1 * m2);
}

double unit_intercept(double m1, double m2, double F) {
  const double f1 = 0.5 * m1 / m2;  // fraction at a = m1
  if (F <= f1) return std::sqrt(2.0 * m1 * m2 * F);
  if (F <= 1.0 - f1) return m2 * F + 0.5 * m1;
  return 1.0 - std::sqrt(2.0 * m1 * m2 * (1.0 - F));
}
}  // namespace

double area(double n1, double n2, double alpha, double w, double h) {
  if (w <= 0.0 || h <= 0.0) return 0.0;
  // Reflect so that both normal components are >= 0.
  if (n1 < 0.0) {
    alpha -= n1 * w;
    n1 = -n1;
  }
  if (n2 < 0.0) {
    alpha -= n2 * h;
    n2 = -n2;
  }
  double m1 = n1 * w, m2 = n2 * h;
  const double s = m1 + m2;
  if (s <= 0.0) return alpha >= 0.0 ? w * h : 0.0;
  if (m1 > m2) std::swap(m1, m2);
  m1 /= s;
  m2 /= s;
  const double a = alpha / s;
  if (m1 < 1e-14) return std::clamp(a, 0.0, 1.0) * w * h;  // interface parallel to a side
  return unit_fraction(m1, m2, a) * w * h;
}

double intercept(double n1, double n2, double F, double w, double h) {
  F = std::clamp(F, 0.0, 1.0);
  double shift = 0.0;
  if (n1 < 0.0) shift += n1 * w;
  if (n2 < 0.0) shift += n2 * h;
  double m1 = std::abs(n1) * w, m2 = std::abs(n2) * h;
  const double s = m1 + m2;
  if (s <= 0.0) return 0.0;
  if (m1 > m2) std::swap(m1, m2);
  m1 /= s;
  m2 /= s;
  const double a = m1 < 1e-14 ? F : unit_intercept(m1, m2, F);
  return a * s + shift;
}

}  // namespace flume::plic
