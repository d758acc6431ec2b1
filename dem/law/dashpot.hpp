// Linear dashpot on the rate of the relative displacement: d = c du/dt.
//   Amamori et al. eqs. (14) (normal, d_n = c_n du_n/dt) and (16) (tangential, d_s = c_s du_s/dt).
//   With central differences du/dt is the lagged half-step relative velocity v(t - dt/2), which
//   is what the damped stability limit of REFERENCES 6.3 is derived for.
//   c: N s/m per contact; rate: m/s; result: N.
// Damping ratio zeta = c / (2 sqrt(m_eff k)); Table 1's values give about 0.5 between a 25 mm
// stone (1.3 kg per metre) and the caisson or the bed, 0.7 between two stones.
#pragma once

namespace dem::law {

inline double dashpot(double c, double rate) { return c * rate; }

}  // namespace dem::law
