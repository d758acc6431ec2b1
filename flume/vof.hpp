// Volume-of-fluid advection, conservative and sharp.
//
//   dF/dt + div(u F) = F div u   (= 0 for incompressible flow)
//
// Direction-split geometric PLIC advection in the conservative form of Weymouth & Yue (2010),
// "Conservative Volume-of-Fluid method for free-surface simulations on Cartesian-grids",
// J. Comput. Phys. 229:2853-2865. Each sweep (x then y, or y then x, alternating every step) is
//
//   F^{k+1} = F^k - (Phi_out - Phi_in) / (Vc dx dy) + c dt (A u|_out - A u|_in) len / (Vc dx dy)
//
// with Phi the water area (m^2 per unit width) carried through a face: Ax times the part of the
// donor cell's PLIC region that the face velocity sweeps in dt (plic.hpp). The dilation term uses
// the indicator c = [F^n > 0.5], fixed over both sweeps: the two dilation terms sum to c dt div u,
// zero for a discretely divergence-free u, so the water volume is kept to round-off, and
// 0 <= F <= 1 holds for a sweep Courant number <= 1/2. Normals: Youngs (1982), the average of the
// four corner gradients of F, which is exact for a line on any rectangle grid up to its O(h) error.
// Units: F dimensionless, Phi m^2, u m/s, dt s.
#pragma once
#include <array>
#include <vector>

#include "config.hpp"
#include "favor.hpp"
#include "grid.hpp"

namespace flume {

class Vof {
 public:
  Vof(const Grid& g, const Apertures& ap, double clip);
  /// Water fraction of what enters through each side's faces (left, right, bottom, top; sizes
  /// ny, ny, nx, nx); without it, the boundary cell's own F.
  using Inflow = std::array<std::vector<double>, 4>;
  /// Advance F by dt with face velocities u, v (divergence-free). `x_first` picks the split order.
  /// Returns the water volume (m^2) added by clipping F into [0, 1] (should be ~0).
  double advect(std::vector<double>& F, const std::vector<double>& u, const std::vector<double>& v, double dt,
                bool x_first, const Inflow* inflow = nullptr);
  /// Normal (pointing into the air, not normalised) and line constant of cell c's interface, for output and tests.
  void reconstruct(const std::vector<double>& F);
  const std::vector<double>& n1() const { return n1_; }
  const std::vector<double>& n2() const { return n2_; }
  const std::vector<double>& alpha() const { return alpha_; }
  /// Water area (m^2 per unit width, signed along +x / +y) carried through each x-face / y-face
  /// by the last advect(): the fluxes a mass-consistent momentum transport uses.
  const std::vector<double>& water_flux_x() const { return phix_; }
  /// The dilation indicator of the last step (F > 1/2 at its start): a cell whose velocities
  /// diverge (a volume source) gains water at this fraction of the volume (Weymouth & Yue 2010).
  const std::vector<unsigned char>& indicator() const { return c_; }
  const std::vector<double>& water_flux_y() const { return phiy_; }

 private:
  double sweep(std::vector<double>& F, const std::vector<double>& un, double dt, int axis, const Inflow* inflow);
  const Grid& g_;
  const Apertures& ap_;
  double clip_;
  std::vector<double> n1_, n2_, alpha_, phix_, phiy_;
  std::vector<unsigned char> c_;
  std::vector<unsigned char> bad_rows_;  // rows with a cell the last sweep over- or underfilled
  std::vector<double> fixx_, fixy_;      // water moved out of such cells, per face (m^2, along +x / +y)
};

}  // namespace flume
