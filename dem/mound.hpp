// The rubble mound's profile (a trapezoid on the seabed) and the rigid-mound variant: the
// classical sliding model's rigid frictional foundation (Shimosako & Takahashi 1994; SEED-NOTES.md,
// last section) as fixed wall segments along the profile. The caisson's contact with them takes
// the law of its material pair (friction, springs and dashpots of [[dem.pair]]).
//
//   y = crest   ____________________
//              /                    \        front (seaward) slope 1:front_slope, back 1:back_slope
//   y = base _/                      \_      toes at crest_x0 - front_slope (crest - base) and
//            toe0  crest_x0   crest_x1  toe1       crest_x1 + back_slope (crest - base)
//
// Units: m. Stability: none of its own (the walls' contacts are checked as any material pair).
#pragma once
#include "model.hpp"

namespace dem {

struct MoundProfile {
  double base_level = 0.3;   // m, y of the seabed under the mound
  double crest_level = 0.4;  // m, y of the crest
  double crest_x0 = 34.4;    // m, seaward edge of the crest
  double crest_width = 1.2;  // m
  double front_slope = 3.0;  // horizontal per vertical of the seaward slope
  double back_slope = 3.0;   // horizontal per vertical of the shoreward slope
  double apron = 1.0;        // m of flat seabed beyond each toe in the rigid foundation

  double height() const { return crest_level - base_level; }
  double crest_x1() const { return crest_x0 + crest_width; }
  double toe_x0() const { return crest_x0 - front_slope * height(); }
  double toe_x1() const { return crest_x1() + back_slope * height(); }
};

/// The rigid foundation: one polyline of fixed walls of material `mat` along the profile, from
/// `apron` before the seaward toe to `apron` beyond the shoreward one. Returns the first wall index.
std::size_t add_rigid_mound(Scene& s, const MoundProfile& m, int mat);

}  // namespace dem
