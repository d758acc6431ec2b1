// An open side: p = 0 outside it (Dirichlet, half a cell beyond the boundary cell's centre) and a
// zero-gradient normal velocity before the projection, which then lets the flow through. On the
// top, above the air, it is an open atmosphere. Below water it would be a drain at p = 0 that
// empties the flume (no hydrostatic pressure outside), so the case keys offer it on the top only;
// outflow of waves is a radiating side's or a damping zone's. What flows in through it is air: water
// that splashes up to the top row and falls back must not bring the atmosphere's water with it.
// (The boundary cell's own F, the default, made the open top a source wherever a jet reached the
// top row: the paper's one-way run gained 3.2 m^2 per m from 26 s on, poured in from the top.)
#include <algorithm>

#include "boundary.hpp"

namespace flume {

namespace {
class Open final : public Boundary {
 public:
  explicit Open(SideFaces f) : Boundary(f) {}
  std::string_view kind() const override { return "open"; }
  bool fixes_pressure() const override { return true; }
  void normal_velocity(const Flume&, std::vector<double>& un) const override {
    for (int m = 0; m < faces_.n; ++m) un[faces_.face(m)] = un[faces_.inner_face(m)];
  }
  void inflow_fraction(const Flume&, std::span<double> F_in) const override {
    std::fill(F_in.begin(), F_in.end(), 0.0);
  }
};
}  // namespace

std::unique_ptr<Boundary> make_open(SideFaces f) { return std::make_unique<Open>(f); }

}  // namespace flume
