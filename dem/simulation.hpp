// The DEM time loop. One step, as named phases (STYLE.md 1):
//   broad phase      rebuild the neighbour list when a disc moved more than half the skin
//   external forces  weight, submerged weight (these start the force   gravity.hpp, forcing.hpp,
//                    accumulators); prescribed body forces; panel       panels.hpp
//                    pressures on the caisson
//   contact forces   narrow phase and the contact law, eqs. (9)-(20)      contact_forces.hpp
//   integrate        central differences (3)-(8); rigid bodies (33)-(38)  integrate.hpp
// Forces at t use positions x(t) and the lagged velocities v(t - dt/2).
#pragma once
#include <array>
#include <chrono>
#include <string>

#include "contact_forces.hpp"
#include "model.hpp"
#include "neighbor_list.hpp"
#include "panels.hpp"

namespace cosim {
class Archive;
}

namespace dem {

/// Wall seconds spent in each phase of the step, for the end-of-run log.
struct PhaseTimes {
  static constexpr std::array<const char*, 4> kNames{"broad phase", "external forces", "contact forces", "integrate"};
  std::array<double, 4> seconds{};
};

class Simulation {
 public:
  explicit Simulation(Scene scene);

  void step();
  void advance(long steps) {
    for (long k = 0; k < steps; ++k) step();
  }

  double time() const { return t_; }
  long steps() const { return steps_; }
  double dt() const { return scene_.settings.dt; }
  Scene& scene() { return scene_; }
  const Scene& scene() const { return scene_; }
  const Particles& particles() const { return scene_.particles; }
  const Bodies& bodies() const { return scene_.bodies; }
  const NeighborList& neighbors() const { return neighbors_; }
  /// Contacts and overlap of the last step.
  const ContactStats& contacts() const { return stats_; }
  const PhaseTimes& phase_times() const { return times_; }
  /// Fluid pressure on a body's panels (a replay or the coupling sets `pressure` before a step).
  PanelLoad& panel_load() { return panels_; }
  /// Change the step (a replay of a coupled run takes each window's recorded sub-step).
  void set_dt(double dt) { scene_.settings.dt = dt; }
  /// Superquadric contact-point searches since the start: searches, Newton iterations, fallbacks.
  struct SearchTotals {
    long searches = 0, iterations = 0, fallbacks = 0, contact_steps = 0;  // contact_steps: closed contacts x steps
  };
  const SearchTotals& search_totals() const { return search_totals_; }
  /// Everything that evolves: the scene (particles, bodies, the step), the neighbour lists with
  /// their tangential springs, the superquadrics' angle caches, the panel load, time and counts.
  /// A coupling window that the implicit scheme repeats starts again from it, to the last bit
  /// (test_dem_core). Phase times are wall time spent and are not taken back.
  struct State {
    Scene scene;
    NeighborList neighbors;
    ContactStats stats;
    ThreadForces thread_forces;
    PanelLoad panels;
    SearchTotals search_totals;
    double t = 0;
    long steps = 0;
  };
  void save(State& into) const;
  void restore(const State& from);
  /// What evolves of that state, to or from a checkpoint file (dem/checkpoint.cpp), bit-exact; what
  /// the case gives (shapes, masses, materials, laws, walls) comes from the case on a restart.
  void checkpoint(cosim::Archive& a);
  /// Kinetic energy (translation + rotation) of free discs and bodies, J per thickness,
  /// from the half-step velocities.
  double kinetic_energy() const;
  /// Whether every position, velocity and force of the discs and bodies is finite: one pass of
  /// multiply-adds over the hot arrays (x * 0 is 0 for a finite x, NaN otherwise).
  bool state_is_finite() const;
  /// The first disc or body with a non-finite value, as "particle 12: vx = nan" (empty if none).
  std::string first_non_finite() const;

 private:
  void broad_phase();
  void external_forces();
  void contact_phase();
  void integrate();

  Scene scene_;
  NeighborList neighbors_;
  ContactStats stats_;
  ThreadForces thread_forces_;
  PhaseTimes times_;
  PanelLoad panels_;
  SearchTotals search_totals_;
  double skin_ = 0;
  double t_ = 0;
  long steps_ = 0;
};

}  // namespace dem
