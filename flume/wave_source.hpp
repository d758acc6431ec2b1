// An internal wave-making source (CADMAS-SURF's way): a vertical line of cells at x_s from the bed
// to a wave height below the still level (below the trough) puts water in and takes it out, through the flume's
// net-flux mechanism (volume sources: the pressure equation's right-hand side and the VOF's dilation term), so that
// waves of the [flume.wave] theory run away from it on both sides:
//
//   q_j(t) = 2 r(t) s [u_w(0, z_j, t) - q_mean] dy_j    (m^2/s into cell j, z_j above the bed)
//
// each side receiving u_w over the depth, the theory's horizontal velocity (the flux of the wave
// running that way), s = int_0^h cosh^2(k z) dz / sum_j cosh^2(k z_j) dz_j making up for the water
// above the cells so that the source's projection on the progressive mode is the wave's (linear
// theory; wave_source.cpp); r(t) the generating side's ramp (1 - cos(pi t / t_r)) / 2. The theory's
// velocity below the still level carries a mean (the return of its Stokes drift above it): q_mean
// takes it out (sampled over a period), so the source puts no net water into the flume. The wave
// running to -x is to be absorbed by a damping zone behind the source (x1 < x0 on the left).
// Only periodic theories (the irregular and solitary inputs are a generating side's).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "config.hpp"
#include "favor.hpp"
#include "grid.hpp"

namespace flume {
namespace waves {
class WaveTheory;
}

class WaveSource {
 public:
  WaveSource(const Grid& g, const Apertures& ap, const Config& cfg);
  ~WaveSource();
  /// Append the source's cells and rates (m^2/s) for the step ending at t.
  void add(double t, std::vector<int>& cells, std::vector<double>& rates) const;
  std::string describe() const;

 private:
  std::unique_ptr<waves::WaveTheory> theory_;
  std::vector<int> cells_;
  std::vector<double> z_, dz_;  // above the bed, open height of each cell (m)
  double ramp_ = 0, mean_ = 0, x_ = 0, level_ = 0, scale_ = 1;
  mutable std::vector<double> u_, w_;
};

}  // namespace flume
