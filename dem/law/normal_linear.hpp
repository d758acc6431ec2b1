// Normal spring, linear: e_n = k_n delta_n.
//   Amamori et al. eq. (13): e_n(t) = e_n(t - dt) + k_n du_n, the incremental form. For a linear
//   spring the increments sum to k_n delta_n exactly when the history starts at delta_n = 0, so
//   the sum is evaluated in closed form: that removes the first-step error (the step in which a
//   contact begins also contains the approach before touching) and round-off drift.
//   delta_n: overlap (m), eq. (9); k_n: N/m per contact; e_n: N.
// Stability: omega_n = sqrt(k_n / m_eff); see stability.hpp (REFERENCES 6.3).
#pragma once

namespace dem::law {

inline double normal_linear(double k_n, double delta_n) { return k_n * delta_n; }

}  // namespace dem::law
