// The contact law of a material pair, composed of sub-models as in LAMMPS GRANULAR
// (normal, damping, tangential, rolling) plus the divider of Amamori et al. eq. (19).
// Each sub-model is one file in law/, opening with its equation; the contact kernel
// (contact_forces.cpp) switches on these enums inside its loop: no virtual call per contact.
//
// Force on disc i from j at one contact, n the unit normal from i to j, t = (-n_y, n_x):
//   F_i = -f_n n - f_s t,  torque_i = -f_s R_i,  and the opposite force on j, torque_j = -f_s R_j.
//   f_n = e_n + d_n (spring + dashpot, eqs. 13-14), f_s = e_s + d_s (eqs. 15-18),
//   divider eq. (19), slider eq. (20).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace dem {

/// Normal spring. Linear: e_n = k_n delta_n (eq. 13). Hertz: a slot for a non-linear law.
enum class NormalModel : std::uint8_t { Linear, Hertz };
/// Normal and tangential dashpots: d = c * (rate of the relative displacement), eqs. (14), (16).
enum class DampingModel : std::uint8_t { LinearDashpot };
/// Tangential: incremental linear spring with the Coulomb slider, eqs. (12), (15)-(18), (20).
enum class TangentialModel : std::uint8_t { None, LinearSlider };
/// Rolling resistance: a slot (none yet).
enum class RollingModel : std::uint8_t { None };
/// What happens when the contact would pull.
///   Paper (eq. 19): the contact opens, f_n = f_s = 0, when the normal SPRING force would be
///     tensile (delta_n < 0); while it is closed the dashpot may pull (f_n briefly negative).
///   Clamp (LAMMPS `limit_damping`): additionally the total normal force is clamped at zero,
///     and then the tangential force is zero too.
enum class Divider : std::uint8_t { Paper, Clamp };

struct PairLaw {
  double k_n = 6.2e4, k_s = 2.4e4;  // N/m per contact
  double c_n = 281, c_s = 174;      // N s/m per contact
  double friction = 0.5;            // Coulomb coefficient mu
  NormalModel normal = NormalModel::Linear;
  DampingModel damping = DampingModel::LinearDashpot;
  TangentialModel tangential = TangentialModel::LinearSlider;
  RollingModel rolling = RollingModel::None;
  Divider divider = Divider::Paper;
};

/// Table 1 of Amamori et al.: rubble-rubble and rubble-caisson. Rubble-wall (the seabed) and
/// caisson-wall default to the rubble-caisson values.
PairLaw table1_rubble_rubble();
PairLaw table1_rubble_caisson();

/// The law with springs x f and dashpots x sqrt(f): the damping ratio (and restitution) kept,
/// contact durations sqrt(f) times shorter. f = 100 is the stiff variant of Table 1.
PairLaw stiffened(PairLaw law, double f);

/// Laws of every unordered pair of materials, symmetric, indexed by material ids.
class PairLaws {
 public:
  void resize(int n_materials, const PairLaw& fill = PairLaw{});
  void set(int a, int b, const PairLaw& law);
  const PairLaw& operator()(int a, int b) const { return laws_[static_cast<std::size_t>(a * n_ + b)]; }
  int materials() const { return n_; }
  const PairLaw* data() const { return laws_.data(); }

 private:
  int n_ = 0;
  std::vector<PairLaw> laws_;
};

const char* to_string(NormalModel m);
const char* to_string(TangentialModel m);
const char* to_string(Divider d);

}  // namespace dem
