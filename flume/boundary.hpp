// The four sides of the domain, each an object that owns what happens there:
//
//   its normal velocity      the face velocity u (left, right) or v (bottom, top) on the side,
//                            set after the predictor; Neumann sides keep it through the projection
//   its pressure condition   Neumann (dp/dn from the prescribed velocity: walls, wave makers) or
//                            Dirichlet, p = 0 outside (an open top)
//   its VOF inflow           the water fraction of what flows in through each face
//   its wall shear           no-slip (u = 0 at the wall) or none
//
// A kind is one file: boundary_wall.cpp (no-slip, free-slip), boundary_open.cpp (open top),
// boundary_wavemaker.cpp (generating: a wave theory's velocity and surface), boundary_piston.cpp
// (a piston wave maker: a moving full-height wall), boundary_radiating.cpp (waves leave through it).
// The flume calls a
// side once per phase (a loop over the side's faces inside), never per cell.
#pragma once
#include <cmath>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "config.hpp"
#include "flume/waves/absorption.hpp"
#include "grid.hpp"

namespace flume {
namespace waves {
class WaveTheory;
}

class Flume;

/// A gauge's surface at the end of a step, extrapolated linearly from its readings at the starts
/// of the steps. A velocity that a side sets before the step is the side's at the step's end (the
/// projection's u^{n+1}); an absorber that answers the surface read at the start lags a step
/// behind it, and that lag reflects as a phase error does: the radiating side reflected 7.9 % at
/// kh 2 with the lag, 1.3 % without it; the generating side's broadband absorber up to 8.4 % over
/// kh 0.5-2 with it, at most 5.3 % without it (its filter's linear theory: 4.6 %). The radiating
/// side extrapolates from its last two readings. The generating side low-passes the slope over
/// `smoothing` = lead_smoothing(): the two-point slope triples the gain of step-to-step noise
/// (now + (now - last) at the highest frequency a step resolves). The piston answers the surface
/// read at the step's start: with the lead (either slope) the air above its steep waves at kh 3
/// (1 cm cells, H/L 0.043) ran away by 8-9 s in three of five 20 s runs, without it in neither of
/// two (one without absorption at all) (README, wave generation and absorption).
struct SurfaceAhead {
  double last = 0, dt_last = 0;  // the last reading (m) and the step (s) after it; 0: none yet
  double smoothing = 0;          // time constant (s) of the slope's low-pass; 0: the last two readings
  double slope = 0;              // the low-passed slope (m/s), with smoothing > 0
  double next(double now, double dt) {
    double ahead = now;
    if (smoothing > 0) {
      if (dt_last > 0) slope += dt_last / (smoothing + dt_last) * ((now - last) / dt_last - slope);
      ahead = now + dt * slope;
    } else if (dt_last > 0) {
      ahead = now + dt * (now - last) / dt_last;
    }
    last = now, dt_last = dt;
    return ahead;
  }
};

/// The time constant of a wave maker's lead (SurfaceAhead::smoothing): 0.05 sqrt(h / g) (s),
/// Froude-scaled with the depth h at the paddle (0.010 s at h = 0.4 m; omega tau_f = 0.07 at kh 2,
/// the shortest wave the broadband filter is made for). Measured at h = 0.4 m (the largest
/// reflection over kh 0.5-2, test flume_paddle_reflection): 0.01 s 5.0 %, 0.015 s 5.1 %, 0.03 s
/// 5.5 %; with the two-point slope 4.8 %.
inline double lead_smoothing(double depth, double g) { return 0.05 * std::sqrt(depth / g); }

/// The faces of one side, numbered m = 0 .. n-1 along it (j on the left and right, i on the
/// bottom and top), and the cells and faces beside them.
struct SideFaces {
  Side side;
  int n = 0;
  const Grid* g = nullptr;
  SideFaces(Side s, const Grid& grid);
  bool vertical() const { return side == kLeft || side == kRight; }  // faces are x-faces
  /// Index of face m in u (vertical sides) or v.
  int face(int m) const;
  /// The face one cell inside, in the same array.
  int inner_face(int m) const;
  /// The cell beside face m.
  int cell(int m) const;
  /// Centre of face m along the side (y on the left and right, x on the bottom and top) and its length.
  double along(int m) const;
  double length(int m) const;
  /// +1 when a positive face velocity flows into the domain (left, bottom), -1 otherwise.
  double inward() const { return side == kLeft || side == kBottom ? 1.0 : -1.0; }
};

class Boundary {
 public:
  explicit Boundary(SideFaces faces) : faces_(faces) {}
  virtual ~Boundary() = default;
  virtual std::string_view kind() const = 0;
  const SideFaces& faces() const { return faces_; }

  /// Dirichlet: p = 0 outside the side (the pressure equation couples the boundary cells to it
  /// and the correction moves the side's velocity). Otherwise Neumann: the velocity is the side's.
  virtual bool fixes_pressure() const { return false; }
  /// A no-slip wall: the tangential velocity is 0 at the side (viscous shear there).
  virtual bool no_slip() const { return false; }
  /// Net volume flux into the domain may be non-zero at an instant (a wave maker): the pressure
  /// equation of a domain with no Dirichlet side would then be inconsistent.
  virtual bool has_net_flux() const { return false; }

  /// Before a step from t to t + dt (a wave maker evaluates its theory here).
  virtual void begin_step(const Flume&, double /*t*/, double /*dt*/) {}
  /// Set the normal velocity of the side's faces in `un` (u or v of the whole grid).
  virtual void normal_velocity(const Flume& fl, std::vector<double>& un) const = 0;
  /// Water fraction (0..1) of the fluid entering through each face, into F_in[m] (size n).
  /// Default: the boundary cell's own F (what is beside the face flows in).
  virtual void inflow_fraction(const Flume& fl, std::span<double> F_in) const;
  /// What of the side evolves from step to step (an absorber's filter, a paddle's velocity), as
  /// doubles (bit-exact), for a coupling window that is repeated (Flume::save_state) and for a
  /// checkpoint; empty for a side without state. set_state takes what state() gave.
  virtual std::vector<double> state() const { return {}; }
  virtual void set_state(std::span<const double> /*s*/) {}
  /// A line for the start-up log ("left: generating, stokes2 H 0.08 m T 1.5 s ...").
  virtual std::string describe() const;

 protected:
  SideFaces faces_;
};

/// The boundary of side s as the configuration names it (throws cosim::InputError on a side
/// that cannot take that kind).
std::unique_ptr<Boundary> make_boundary(Side s, const Config& cfg, const Grid& g);

std::unique_ptr<Boundary> make_wall(SideFaces f, bool no_slip);            // boundary_wall.cpp
std::unique_ptr<Boundary> make_open(SideFaces f);                          // boundary_open.cpp
std::unique_ptr<Boundary> make_wavemaker(SideFaces f, const Config& cfg);  // boundary_wavemaker.cpp
/// The wave theory of a [flume.wave] table (boundary_wavemaker.cpp; the internal source uses it too).
std::unique_ptr<waves::WaveTheory> make_wave_theory(const WaveMakerSpec& w, double g);
std::unique_ptr<Boundary> make_piston(SideFaces f, const Config& cfg);  // boundary_piston.cpp
/// The active absorber of a wave maker (flume.wave.absorption of `w`, the gauge in its first
/// column): none for "none" (boundary_wavemaker.cpp; the piston uses it too). `step_end`: the
/// side answers the surface at the step's end (the broadband filter's boosted fit, absorption.hpp).
std::optional<waves::ActiveAbsorber> make_paddle_absorber(const WaveMakerSpec& w, double g, bool step_end);
std::unique_ptr<Boundary> make_radiating(SideFaces f, const Config& cfg);  // boundary_radiating.cpp

const char* side_name(Side s);

}  // namespace flume
