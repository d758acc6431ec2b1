#include "contact_law.hpp"

#include <cmath>

namespace dem {

PairLaw table1_rubble_rubble() {
  PairLaw l;
  l.k_n = 6.2e3, l.k_s = 2.4e3, l.c_n = 89, l.c_s = 55, l.friction = 0.5;
  return l;
}

PairLaw table1_rubble_caisson() {
  PairLaw l;
  l.k_n = 6.2e4, l.k_s = 2.4e4, l.c_n = 281, l.c_s = 174, l.friction = 0.5;
  return l;
}

PairLaw stiffened(PairLaw l, double f) {
  const double g = std::sqrt(f);
  l.k_n *= f, l.k_s *= f, l.c_n *= g, l.c_s *= g;
  return l;
}

void PairLaws::resize(int n_materials, const PairLaw& fill) {
  n_ = n_materials;
  laws_.assign(static_cast<std::size_t>(n_) * n_, fill);
}

void PairLaws::set(int a, int b, const PairLaw& law) {
  laws_[static_cast<std::size_t>(a * n_ + b)] = law;
  laws_[static_cast<std::size_t>(b * n_ + a)] = law;
}

const char* to_string(NormalModel m) { return m == NormalModel::Linear ? "linear" : "hertz"; }
const char* to_string(TangentialModel m) { return m == TangentialModel::LinearSlider ? "spring_slider" : "none"; }
const char* to_string(Divider d) { return d == Divider::Paper ? "paper" : "clamp"; }

}  // namespace dem
