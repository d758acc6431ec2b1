// The divider: when the contact may not pull.
//   Amamori et al. eq. (19): the contact opens, f_n = f_s = 0, when the normal spring force would
//   be tensile, e_n < 0 (for the linear spring: delta_n < 0, the discs no longer overlap). While it
//   is closed the dashpot may pull, so f_n = e_n + d_n can be briefly negative just before the
//   discs part. Restitution of a linear spring-dashpot then is e = exp(-pi zeta / sqrt(1 - zeta^2))
//   (REFERENCES 6.1, "plain").
//   Clamp (LAMMPS `limit_damping`, an option): the total normal force is clamped at zero; a
//   clamped contact carries no tangential force either (the Coulomb cap mu f_n is zero) and its
//   tangential spring is released. Restitution is then larger ("no-tension" column of
//   REFERENCES 6.1, e.g. zeta = 0.4129: 0.354 instead of 0.241).
// Units: N. No stability limit of its own.
#pragma once
#include "../contact_law.hpp"

namespace dem::law {

/// True when the contact is open (no force at all) by eq. (19).
inline bool divider_open(double e_n) { return e_n < 0.0; }

/// Apply the clamp option to the total normal force; returns true when it clamped.
inline bool divider_clamp(Divider d, double& f_n) {
  if (d == Divider::Clamp && f_n < 0.0) {
    f_n = 0.0;
    return true;
  }
  return false;
}

}  // namespace dem::law
