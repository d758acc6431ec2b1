// The caisson: a named solid structure in the grid whose wet faces are cut into panels, one per
// cell face between a caisson cell and an open (clear or porous) cell (DESIGN.md section 2), in a
// counter-clockwise walk from the front's top corner: front (top to bottom), bottom (front to
// back), back (bottom to top), top (back to front).
//
// Its outline must lie on cell faces (every cell wholly inside or outside it): the paper's
// small-displacement assumption keeps the caisson in its cells, so its faces are grid faces and
// the panels are exact (refused otherwise, with the nearest faces).
//
// Panel pressure is the pressure at the face, from the fluid cell's centre a distance delta away
// along the outward normal n by the normal momentum balance at a wall,
//   dp/dn = rho (g . n - a_w . n)   =>   p_face = p_c - delta rho_c (g . n - a_w . n),
// a_w the wall's acceleration (zero for a fixed caisson): hydrostatic under the bottom (the porous
// cells below give the uplift) and above the top, the cell's own pressure beside a vertical face.
// In still water this is the discrete hydrostatic pressure, so the panel force is the hydrostatic
// force and buoyancy to round-off (test flume_caisson).
//
// Force on the caisson: F = -sum p n L over the panels, the moment about the centre of gravity
// M = sum (r - r_G) x (-p n L), counter-clockwise positive (N/m, N m/m per unit width).
//
// A moving caisson (prescribed velocity, or the DEM's) keeps its cells between re-cuts; the normal
// velocity of each panel enters the fluid cell as a volume source through the flume's net-flux
// mechanism (Flume::Sources), so a moving wall radiates waves and the water budget closes. With
// flume.caisson.recut the flume builds a new Caisson from the outline shifted by whole cells
// once the displacement departs from its cells by more than flume.caisson.max_displacement of a
// cell (Flume::recut): the same panels in the same order, moved; rotation stays in the
// small-displacement model (the panels translate, their normal velocities carry omega).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "config.hpp"
#include "favor.hpp"
#include "grid.hpp"

namespace flume {

struct Panel {
  double x = 0, y = 0;    // centre of the face (m)
  double nx = 0, ny = 0;  // outward unit normal (into the fluid)
  double length = 0;      // m
  int cell = 0;           // the fluid cell beside it
  double delta = 0;       // distance from the face to that cell's centre (m)
  const char* side = "";  // front (n = -x), back (+x), bottom (-y), top (+y)
};

class Caisson {
 public:
  /// From the apertures already cut for the caisson (its cells solid). Throws
  /// std::invalid_argument when the outline cuts a cell, or no face of it is wet.
  Caisson(const Grid& g, const Apertures& ap, const CaissonSpec& spec);

  const std::vector<Panel>& panels() const { return panels_; }
  const std::array<double, 2>& cog() const { return cog_; }
  /// Cells inside the caisson.
  const std::vector<int>& cells() const { return cells_; }
  /// The x-faces of the vertical line through the caisson's back (its largest x) above its top:
  /// the water crossing them shoreward is the overtopping.
  const std::vector<int>& overtopping_faces() const { return overtop_faces_; }

  /// Pressure at every panel (Pa) from the cell pressures and densities; `wall_accel` the
  /// caisson's acceleration (m/s^2; 0 for a fixed one), `gravity` (m/s^2).
  void pressures(const std::vector<double>& p, const std::vector<double>& rho, std::array<double, 2> gravity,
                 std::array<double, 2> wall_accel, std::vector<double>& out) const;
  /// Fx, Fy (N/m) and the moment about the centre of gravity (N m/m, ccw +) of panel pressures.
  std::array<double, 3> force(const std::vector<double>& panel_p) const;
  /// The rigid motion (u, v, omega about the centre of gravity) at time t: zero for a fixed
  /// caisson, the prescribed sine or the series (linear in time, held beyond its ends).
  std::array<double, 3> velocity(double t) const;
  std::array<double, 3> acceleration(double t) const;
  bool moves() const { return spec_.motion != "fixed"; }
  /// Displacement (x, y, theta) since t = 0 of the prescribed motion: the integral of velocity().
  std::array<double, 3> displacement(double t) const;
  /// Normal velocity w . n of every panel (m/s, + into the fluid) for the rigid motion `vel`.
  void normal_velocity(const std::array<double, 3>& vel, std::vector<double>& out) const;

 private:
  std::vector<Panel> panels_;
  std::vector<int> cells_;
  std::vector<int> overtop_faces_;
  std::array<double, 2> cog_{0, 0};
  CaissonSpec spec_;
};

}  // namespace flume
