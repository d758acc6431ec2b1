// Critical time step of the central-difference scheme for a linear spring-dashpot contact whose
// dashpot uses the lagged half-step velocity (REFERENCES 6.3, checked in
// data/dem_central_difference_critical_dt.csv):
//   dt_crit = (2 / omega) (sqrt(1 + zeta^2) - zeta),  omega = sqrt(k / m_eff),
//   zeta = c / (2 sqrt(m_eff k)),  m_eff = m_i m_j / (m_i + m_j)  (m_i against a wall or fixed disc).
// Evaluated for every material pair that can touch, with the lightest bodies of each material,
// for the normal mode (k_n, c_n, translational mass) and the tangential mode (k_s, c_s, and the
// effective mass of the contact point 1 / (1/m + R^2/I), m/3 for a free disc). Against an immobile
// partner (a wall, a fixed disc) a rigid body counts as its mass over the most members on one side
// of its outline (they touch a flat wall together, their springs in parallel: 280 kg / 39 for the
// paper's caisson of 0.02 m discs). In an assembly
// the highest frequency exceeds that of one contact (O'Sullivan & Bray 2004), hence the safety
// fraction on top (dem.dt_safety).
// Also reported per pair: contact duration t_c = pi / (omega sqrt(1 - zeta^2)) and restitution
// e = exp(-pi zeta / sqrt(1 - zeta^2)) of an isolated normal impact (REFERENCES 6.1, eq. 19 divider).
#pragma once
#include <string>
#include <vector>

#include "model.hpp"

namespace dem {

struct PairStability {
  int a = 0, b = 0;                      // materials
  std::string label;                     // "rubble-caisson"
  double m_n = 0, zeta_n = 0, dt_n = 0;  // normal mode: kg, -, s
  double m_s = 0, zeta_s = 0, dt_s = 0;  // tangential mode
  double t_contact = 0, restitution = 0;
  double dt_crit() const { return dt_n < dt_s ? dt_n : dt_s; }
};

struct StabilityReport {
  std::vector<PairStability> pairs;
  double dt_crit = 0;  // the smallest over pairs (infinity when nothing can touch)
  int limiting = -1;   // index into pairs
};

/// dt_crit of one damped oscillator (2 sqrt(m/k)(sqrt(1 + zeta^2) - zeta)); infinity if k = 0.
double critical_dt(double m_eff, double k, double c);
/// The report for a scene (lightest movers per material, every pair that can touch).
StabilityReport stability_report(const Scene& scene);

}  // namespace dem
