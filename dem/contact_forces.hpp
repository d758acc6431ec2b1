// Narrow phase and contact forces: for every candidate pair of the neighbour list, the overlap
// and normal from the pair's geometry (eq. 9 for two discs), the relative velocity at the
// contact (eqs. 10-12), the composed contact law (contact_law.hpp) and the forces and torques
// added to both discs. Walls are fixed: only the disc gets the force.
//
// Shape pairs go through a [ShapeKind][ShapeKind] table of list kernels, one indirect call per
// list, never per contact; superquadric pairs get their slot in a later issue.
#pragma once
#include <string>

#include "model.hpp"
#include "neighbor_list.hpp"

namespace dem {

struct ContactStats {
  long contacts = 0;               // closed contacts this step
  double max_overlap_ratio = 0.0;  // largest delta_n / (smaller diameter of the pair; a superquadric's 2 min(a, b))
  long sq_searches = 0;            // contact-point searches of superquadric pairs (two per closed sq-sq pair)
  long sq_iterations = 0;          // their Newton iterations
  long sq_fallbacks = 0;           // searches that fell back to sampling
};

/// Per-thread force accumulators for the OpenMP contact loop (one array per disc and thread,
/// allocated once per size; not per contact).
struct ThreadForces {
  std::vector<std::vector<double>> fx, fy, torque;
  std::vector<double> sq_cos, sq_sin;                        // cos and sin of each superquadric's angle this step
  std::vector<double> sq_theta_ref, sq_cos_ref, sq_sin_ref;  // the last angles they were exact at
  void resize(int threads, std::size_t n);
};

/// The start-up line of the contact kernels this scene's contact loop runs, by pair kind, and
/// whether any superquadric code runs: "superquadric code: none" for a disc-only scene, which
/// builds no superquadric list, angle cache or search.
std::string contact_kernels_text(const Particles& p);

/// Add the contact forces of this step to p.fx, p.fy, p.torque (which hold the external forces).
/// The tangential spring histories in `nl` advance by one step of length dt. With threads > 1
/// the disc-disc loop runs on OpenMP threads (lists shorter than 4096 pairs stay serial).
/// `sq_tolerance` (rad): where a superquadric's search for its deepest point ends (Newton's step).
ContactStats contact_forces(Particles& p, const std::vector<Segment>& walls, const PairLaws& laws, NeighborList& nl,
                            double dt, ThreadForces& scratch, int threads = 1, double sq_tolerance = 1e-4);

}  // namespace dem
