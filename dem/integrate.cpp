#include "integrate.hpp"

#include <cmath>
#include <numbers>

namespace dem {

void integrate_discs(Particles& p, double dt) {
  // Branch-free over all discs: fixed discs and body members have inv_mass = inv_inertia = 0 and
  // zero velocity or (members) are placed again by integrate_bodies.
  const std::size_t n = p.size();
  double* __restrict x = p.x.data();
  double* __restrict y = p.y.data();
  double* __restrict th = p.theta.data();
  double* __restrict vx = p.vx.data();
  double* __restrict vy = p.vy.data();
  double* __restrict om = p.omega.data();
  const double* __restrict fx = p.fx.data();
  const double* __restrict fy = p.fy.data();
  const double* __restrict tq = p.torque.data();
  const double* __restrict im = p.inv_mass.data();
  const double* __restrict ii = p.inv_inertia.data();
  for (std::size_t i = 0; i < n; ++i) {
    vx[i] += dt * fx[i] * im[i];
    vy[i] += dt * fy[i] * im[i];
    om[i] += dt * tq[i] * ii[i];
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    th[i] += dt * om[i];
  }
}

namespace {
/// The members of body k where its pose puts them, moving with its rigid motion.
void place_members(Particles& p, const Bodies& b, std::size_t k) {
  const double c = std::cos(b.theta[k]), s = std::sin(b.theta[k]);
  for (int m = b.first_member[k]; m < b.first_member[k] + b.member_count[k]; ++m) {
    const double rx = c * b.member_dx[m] - s * b.member_dy[m], ry = s * b.member_dx[m] + c * b.member_dy[m];
    p.x[m] = b.x[k] + rx, p.y[m] = b.y[k] + ry, p.theta[m] = b.theta[k] + b.member_dtheta[m];
    p.vx[m] = b.vx[k] - b.omega[k] * ry, p.vy[m] = b.vy[k] + b.omega[k] * rx, p.omega[m] = b.omega[k];
  }
}

/// Displacement of a prescribed sine motion at time t, per unit of its velocity amplitude.
double sine_travel(double t, double period) {
  const double w = 2 * std::numbers::pi / period;
  return (1 - std::cos(w * t)) / w;
}
}  // namespace

void integrate_bodies(Particles& p, Bodies& b, double dt, double t) {
  for (std::size_t k = 0; k < b.size(); ++k) {
    const int first = b.first_member[k], last = first + b.member_count[k];
    if (k < b.prescribed.size() && b.prescribed[k].period > 0) {
      const Bodies::Prescribed& m = b.prescribed[k];
      const double s0 = sine_travel(t, m.period), s1 = sine_travel(t + dt, m.period);
      b.vx[k] = m.u_max * (s1 - s0) / dt, b.vy[k] = m.v_max * (s1 - s0) / dt, b.omega[k] = 0;
      b.x[k] = m.x0 + m.u_max * s1, b.y[k] = m.y0 + m.v_max * s1, b.theta[k] = m.theta0;
      place_members(p, b, k);
      continue;
    }
    double Fx = b.fx[k], Fy = b.fy[k], T = b.torque[k];
    for (int m = first; m < last; ++m) {
      Fx += p.fx[m], Fy += p.fy[m];
      T += p.torque[m] + (p.x[m] - b.x[k]) * p.fy[m] - (p.y[m] - b.y[k]) * p.fx[m];
    }
    const bool added = k < b.added_mx.size();
    b.vx[k] += dt * Fx / (b.mass[k] + (added ? b.added_mx[k] : 0.0));
    b.vy[k] += dt * Fy / (b.mass[k] + (added ? b.added_my[k] : 0.0));
    if (!b.lock_rotation[k]) b.omega[k] += dt * T / (b.inertia[k] + (added ? b.added_inertia[k] : 0.0));
    b.x[k] += dt * b.vx[k];
    b.y[k] += dt * b.vy[k];
    b.theta[k] += dt * b.omega[k];
    place_members(p, b, k);
  }
}

}  // namespace dem
