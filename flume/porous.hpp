// Porous zones (rubble mounds): CADMAS-SURF's porous-body model with a Forchheimer resistance.
//
// The velocity on a face is the pore (intrinsic) velocity u; the filter (Darcy) velocity is
// U = n u. A zone reduces the open fractions it covers, open = clear + n porous, in the cells (Vc)
// and on the faces (Ax, Ay), so the VOF fluxes A u and the continuity equation div(A u) = 0 are
// those of the pores, and F is the water fraction of the pore space. On a face whose length is a
// fraction theta in the zone the porosity is gamma = 1 - (1 - n) theta, and the momentum equation
// (Sakakiyama & Kajima 1992, as CADMAS-SURF writes it) is
//
//   lambda du/dt + (advection) = gamma (-(1/rho) dp/dx + g + viscous) - gamma theta (a U + b |U| U)
//   lambda = gamma + (1 - gamma) C_M
//
// so every term but advection is scaled by s = gamma / lambda, and in steady flow the pressure
// gradient balances the Forchheimer law -(1/rho) dp/dx = a U + b |U| U (per unit mass of water,
// REFERENCES.md 8.1; theta = 1). Coefficients from the porosity n, the diameter D and the water's
// viscosity nu:
//   engelund  a = alpha (1 - n)^3 / n^2 nu / D^2,  b = beta (1 - n) / n^3 / D
//   van-gent  a = alpha (1 - n)^2 / n^3 nu / D^2,  b = beta (1 + 7.5 / KC) (1 - n) / n^3 / D
// The resistance is implicit, linearised on |u^n|: with R = s theta (a n + b n^2 |u^n|) (1/s),
//   u*      = (u^n + dt (a_adv + s a_rest)) / (1 + dt R)
//   u^{n+1} = u* - dt beta (1/rho) dp/dx,   beta = s / (1 + dt R)
// and the pressure equation takes the same beta on its face coefficients, so fine stones set no
// limit on dt and water at rest in a mound stays at rest (gravity and pressure carry the same s).
//
// Cells: a cell cut by a solid keeps today's rule (open less than 5 % of its area: solid), taken
// on the geometric opening before the porosity; a porous cell is never turned solid by its
// porosity (its open fraction can be as low as n times 5 %, and the Courant number and the VOF
// see A / Vc, which the porosity leaves near 1). Zones must not overlap each other or a solid
// (refused, naming the zone and the cell).
#pragma once
#include <vector>

#include "config.hpp"
#include "favor.hpp"
#include "grid.hpp"

namespace flume {

class Porous {
 public:
  /// Cut the zones into the apertures `ap` (already cut for the solids); throws
  /// std::invalid_argument naming the zone (counted from 0) where two zones or a zone and a solid
  /// overlap. `moved`, one of the solids, is a caisson re-cut over the zones (Flume::recut): the
  /// cells it covers wholly are solid, not an overlap, and are porous again once it has left them.
  Porous(const Grid& g, const std::vector<PorousZone>& zones, const std::vector<Polygon>& solids, double nu_water,
         Apertures& ap, const Polygon* moved = nullptr);

  /// The implicit factors of this step from the velocities at its start: 1 / (1 + dt R) and
  /// beta = s / (1 + dt R) on every face.
  void begin_step(const std::vector<double>& u, const std::vector<double>& v, double dt);

  /// On the faces in the pores, after the clear-water predictor u = u^n + dt (a_adv + a_rest):
  /// u <- (u^n + dt (a_adv + s a_rest)) / (1 + dt R). x_faces: u on x-faces, else v on y-faces.
  void predict(std::vector<double>& u, const std::vector<double>& a_rest, double dt, bool x_faces) const;

  /// beta on the x-faces / y-faces (1 outside the zones): the factor of the pressure gradient.
  const std::vector<double>& beta_x() const { return beta_x_; }
  const std::vector<double>& beta_y() const { return beta_y_; }
  /// Porosity of every cell (1 in clear water and solids, n in a zone, between where a zone's
  /// edge cuts the cell): for output.
  const std::vector<double>& cell_porosity() const { return gamma_c_; }
  /// Filter velocity resistance of a face in a zone, -(1/rho) dp/dx for a steady U (m/s^2).
  static double steady_gradient(const PorousZone& z, double nu, double U);
  /// a (1/s) and b (1/m) of the zone's law.
  static void coefficients(const PorousZone& z, double nu, double& a, double& b);

 private:
  struct FaceSet {
    std::vector<int> k;             // faces with theta > 0
    std::vector<double> s, rl, rq;  // s = gamma/lambda; R = rl + rq |u|
  };
  void build_faces(const Grid& g, bool x, const std::vector<PorousZone>& zones, double nu, std::vector<double>& A,
                   FaceSet& fs);
  FaceSet fx_, fy_;
  std::vector<double> beta_x_, beta_y_;  // s / (1 + dt R); 1 elsewhere
  std::vector<double> damp_x_, damp_y_;  // 1 / (1 + dt R) on the listed faces, in their order
  std::vector<double> gamma_c_;
};

}  // namespace flume
