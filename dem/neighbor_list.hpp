// Broad phase: candidate pairs from a cell list with a skin (Verlet list), rebuilt only when a
// disc has moved more than half the skin since the last build, so no contact can be missed in
// between. Contact history (the tangential spring, eq. 15) lives with the pairs and is carried
// across rebuilds by pair key (both lists are kept sorted by (i, j)).
//
// Excluded: pairs inside one rigid body, and pairs that can never move (two fixed discs, a fixed
// disc and a wall). Cost: O(N) per build (counting sort into cells); O(N) check per step.
#pragma once
#include <cstdint>
#include <vector>

#include "model.hpp"
#include "superquadric.hpp"

namespace cosim {
class Archive;
}

namespace dem {

/// Disc-disc candidate pairs, i < j, with their tangential spring history.
struct DiscPairs {
  std::vector<int> i, j;
  std::vector<double> e_s;  // N: tangential spring force, eq. (15)
  std::size_t size() const { return i.size(); }
};

/// Candidate pairs with a superquadric (superquadric-superquadric, superquadric-disc), i < j,
/// with their tangential spring history and the warm starts of the contact-point search:
/// the direction of i's and j's last contact points in the particle's frame (superquadric.hpp;
/// of a superquadric-disc pair only the superquadric's, in start_i).
struct SqPairs {
  std::vector<int> i, j;
  std::vector<double> e_s;  // N
  std::vector<sq::WarmStart> start_i, start_j;
  /// A separation the pair keeps while near the poses it was found open at (superquadric.hpp,
  /// contact_superquadric.cpp): still apart, not searched. g = 0: none.
  std::vector<sq::Gap> gap;
  std::size_t size() const { return i.size(); }
};

/// Particle-wall candidate pairs (disc or superquadric i, wall w), with their tangential spring history.
struct WallPairs {
  std::vector<int> i, w;
  std::vector<double> e_s;  // N
  std::size_t size() const { return i.size(); }
};

class NeighborList {
 public:
  /// Build (or rebuild) from the current positions; history of pairs that persist is kept.
  void build(const Particles& p, const std::vector<Segment>& walls, double skin);
  /// Contact history to start from (a restart): given before the first build, kept by it for
  /// the pairs it finds. Pairs with i < j, put into the list of their shapes' kinds.
  void seed(const Particles& p, const std::vector<int>& i, const std::vector<int>& j, const std::vector<double>& e_s,
            const std::vector<int>& wi, const std::vector<int>& w, const std::vector<double>& we_s);
  /// True when some disc moved more than skin/2 since the last build (or nothing was built).
  bool needs_rebuild(const Particles& p) const;

  DiscPairs discs;  // disc-disc
  WallPairs walls;  // disc-wall
  // Filled only when the particles have superquadric shapes:
  SqPairs sq_sq, sq_disc;  // superquadric-superquadric, superquadric-disc (either of i, j the superquadric)
  WallPairs sq_walls;      // superquadric-wall
  long builds() const { return builds_; }
  /// The lists with their springs and warm starts, the reference positions and counts, to or from
  /// a checkpoint (dem/checkpoint.cpp); the build's scratch is left out.
  void checkpoint(cosim::Archive& a);
  double skin() const { return skin_; }

 private:
  long builds_ = 0;
  double skin_ = 0;
  std::vector<double> x_ref_, y_ref_;
  // scratch kept between builds (no allocation after the first build of a given size)
  std::vector<int> cell_of_, cell_start_, cell_items_, candidates_;
  DiscPairs old_discs_;
  WallPairs old_walls_, old_sq_walls_;
  SqPairs old_sq_sq_, old_sq_disc_;
};

}  // namespace dem
