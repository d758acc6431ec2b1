// Shared by the list kernels of the narrow phase (contact_forces.cpp, contact_superquadric.cpp):
// the composed contact law of one closed contact and the kernels' context. Internal to dem_core.
#pragma once
#include "contact_forces.hpp"
#include "law/dashpot.hpp"
#include "law/divider.hpp"
#include "law/normal_linear.hpp"
#include "law/tangential_slider.hpp"

namespace dem::contact {

/// The composed contact law for one closed contact: normal spring, normal dashpot, divider,
/// tangential spring with slider. delta: overlap (m); v_n: overlap rate (m/s); v_s: tangential
/// slip rate at the contact (m/s). Returns false when the contact is open (eq. 19).
inline bool contact_law(const PairLaw& L, double delta, double v_n, double v_s, double dt, double& e_s, double& f_n,
                        double& f_s) {
  // NormalModel::Hertz is refused when the case is read (a slot): only the linear law runs here.
  const double e_n = law::normal_linear(L.k_n, delta);
  if (law::divider_open(e_n)) {
    e_s = 0.0;
    return false;
  }
  f_n = e_n + law::dashpot(L.c_n, v_n);
  if (law::divider_clamp(L.divider, f_n)) {
    e_s = 0.0;
    f_s = 0.0;
    return true;
  }
  f_s = L.tangential == TangentialModel::LinearSlider
            ? law::tangential_slider(L.k_s, L.c_s, L.friction, e_n, v_s, dt, e_s)
            : 0.0;
  return true;
}

struct Context {
  Particles& p;
  const std::vector<Segment>& walls;
  const PairLaws& laws;
  NeighborList& nl;
  double dt;
  ThreadForces& scratch;
  int threads;
  double sq_tolerance;  // rad: the superquadric searches' Newton step tolerance (dem.search_tolerance)
  ContactStats stats;
};

/// Superquadric kernels (contact_superquadric.cpp): superquadric-superquadric, superquadric-disc,
/// superquadric-wall; and the per-step cos and sin of every superquadric's angle they read.
void superquadric_orientations(Context& c);
void sq_sq(Context& c);
void sq_disc(Context& c);
void sq_segment(Context& c);

}  // namespace dem::contact
