// Weight, and submerged weight below still water.
//   F_y += m g_y, F_x += m g_x                      (m per dem.thickness; g in m/s^2)
//   F -= rho_w V g   for a free disc whose centre is below the still-water level y_swl
//   (buoyancy of a stone in water at rest, V = pi R^2 thickness, a superquadric's V = A thickness
//   with its exact area; the flume gives no force on
//   stones, SEED-NOTES misprint table "rubble unit weight"). Off when there is no still water.
// Rigid bodies get their weight at the body (their mass is the real body's, not the members');
// the caisson's buoyancy comes with the fluid pressure, not here.
// Units: N per thickness. No stability limit.
// This term opens the step's force accumulation: it SETS every disc's and body's force to its
// weight (zero for fixed discs and body members) and its torque to zero, so no separate pass
// clears the accumulators.
#pragma once
#include "model.hpp"

namespace dem {

void set_weight(Particles& p, Bodies& b, const Settings& s);

}  // namespace dem
