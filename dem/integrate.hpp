// Central differences, Amamori et al. eqs. (3)-(8):
//   v(t + dt/2) = v(t - dt/2) + dt F(t) / m,        x(t + dt) = x(t) + dt v(t + dt/2)
//   w(t + dt/2) = w(t - dt/2) + dt T(t) / I,        theta(t + dt) = theta(t) + dt w(t + dt/2)
// Rigid bodies: the members' forces and torques are summed about the centre of gravity,
//   F = sum F_k,  T = sum (T_k + (x_k - X) x F_k) + external,
// the body is integrated as above with its real mass and inertia, and the members are placed
// rigidly, x_k = X + R(Theta) d_k, v_k = V + Omega x (x_k - X): the same as the paper's member
// correction (33)-(38) with mass weights.
// A body with a prescribed sine motion is placed where the motion puts it at t + dt,
//   X(t) = X0 + (u_max T / 2 pi) (1 - cos(2 pi t / T)),   V(t + dt/2) = (X(t + dt) - X(t)) / dt,
// exact at whole steps whatever dt, its velocity the step's mean (as the central differences).
// Units: SI. Stability: the integrator is stable for dt < 2/omega_max (REFERENCES 6.3;
// stability.hpp gives the damped limit for each pair).
#pragma once
#include "model.hpp"

namespace dem {

void integrate_discs(Particles& p, double dt);
/// `t` the time at the step's start (a prescribed body's pose is exact at t + dt).
void integrate_bodies(Particles& p, Bodies& b, double dt, double t);

}  // namespace dem
