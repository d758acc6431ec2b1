// The flume: one-fluid water + air Navier-Stokes on a staggered non-uniform grid with a PLIC VOF
// interface, advanced by a projection method. One step is the phases, in order:
//
//   limit dt        the smallest stable dt of every term (CFL, viscosity, gravity, ...), growth capped
//   advect VOF      F^n -> F^{n+1} with u^n (vof.cpp: Weymouth & Yue 2010, geometric PLIC fluxes)
//   mass fluxes     rho_a Q + (rho_w - rho_a) Phi on every face, Phi the water the VOF step moved
//   update props    rho, mu at cells and faces from F^{n+1}
//   predict         u* = u^n + dt sum of momentum terms (advection, viscosity, gravity, ...)
//   project         solve  div((1/rho_f) grad p) = div(u*)/dt  (poisson.cpp)
//   correct         u^{n+1} = u* - dt (1/rho_f) grad p: discretely divergence-free
//
// Output is the caller's phase after step() (run.cpp). Gravity enters as a face acceleration in
// the same discrete form as the pressure gradient, so water at rest stays at rest to round-off.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "boundary.hpp"
#include "caisson.hpp"
#include "config.hpp"
#include "favor.hpp"
#include "fields.hpp"
#include "grid.hpp"
#include "poisson.hpp"
#include "porous.hpp"
#include "terms.hpp"
#include "vof.hpp"

namespace cosim {
class Archive;
}

namespace flume {

/// One re-cut of the caisson (Flume::follow_caisson): when, by how much, and the water it moved.
struct Recut {
  double t = 0;
  std::array<int, 2> step{0, 0};   // cells it moved by (di, dj)
  std::array<int, 2> shift{0, 0};  // where it is now, in cells from the drawn outline
  double removed = 0;              // water of the cells it covered (m^2)
  double added = 0;                // water put into the cells it left (m^2)
  double sources = 0;              // water the walls' volume sources put in since the last re-cut (m^2)
};

/// What one step did: the /diagnostics row.
struct StepLog {
  long step = 0;
  double t = 0, dt = 0;
  double volume = 0;       // water volume per unit width (m^2): sum F Vc dx dy
  double max_courant = 0;  // max |u| dt / dx over faces, per direction, apertures included
  int poisson_iterations = 0;
  double poisson_residual = 0;
  double poisson_seconds = 0;
  bool poisson_at_floor = false;  // stopped at the round-off floor above the tolerance (SolveStats)
  double poisson_floor = 0;       // that floor, relative to ||b||
  double wall_seconds = 0;        // the whole step
  double vof_clipped = 0;         // water volume added (+) or removed (-) by clipping F to [0, 1] (m^2)
  double inflow = 0;              // water that entered through the sides in this step (m^2; out: -)
  double source = 0;              // water the volume sources added in this step (m^2; a moving caisson)
  double divergence = 0;          // with sources: the water the solve's residual divergence added elsewhere (m^2)
  double overtopping = 0;         // with a caisson: water over its top past its back in this step (m^2; seaward -)
  double recut = 0;               // water a re-cut of the caisson added (+) or took (-) before this step (m^2)
  int limit = 0;                  // index into limit_names(): the term that set dt
};

class Flume {
 public:
  explicit Flume(const Config& config);
  ~Flume();

  /// One time step (the phases above).
  void step();
  /// dt is cut so that a step ends exactly at t (an output time, the end of a window).
  void stop_at(double t) { next_stop_ = t; }

  double time() const { return t_; }
  const StepLog& last() const { return log_; }
  const Grid& grid() const { return grid_; }
  const Fields& fields() const { return f_; }
  Fields& fields() {
    courant_rate_ = courant_limit_rate_ = -1;  // the caller may change the velocities
    return f_;
  }
  const Apertures& apertures() const { return ap_; }
  const Config& config() const { return cfg_; }
  /// The porous zones; nullptr when the case has none (then no porous code runs).
  const Porous* porous() const { return porous_.get(); }
  /// The internal wave source's start-up line; empty without one.
  std::string wave_source_text() const;
  /// The start-up line of what this case constructed: the momentum terms in their order, the
  /// porous model, the caisson, the internal wave source and the density filter, each named only
  /// when built ("none" otherwise: a case without porous zones builds no porous model and runs no
  /// porous code).
  std::string constructed_text() const;
  /// The caisson; nullptr when the case has none.
  const Caisson* caisson() const { return caisson_.get(); }
  /// Pressure on the caisson's panels now (Pa, gauge), and their force (Fx, Fy, M about the CoG).
  void panel_pressures(std::vector<double>& out) const;
  /// The caisson's rigid motion (u, v, omega about its CoG) now and its acceleration from now on,
  /// for a caisson moved from outside (coupled; a prescribed one moves by its own keys): its walls
  /// move at velocity + acceleration (t - now) at the end of each step, so the wall velocity is
  /// continuous across coupling windows of any size (held constant instead, its step at a window's
  /// start acted over the first flume step: a pressure spike where the window shrank).
  void set_caisson_motion(const std::array<double, 3>& velocity, const std::array<double, 3>& acceleration,
                          bool carry = true) {
    caisson_vel_ = velocity;
    caisson_acc_ = acceleration;
    caisson_carry_ = carry;
    caisson_t0_ = t_;
  }
  /// The caisson walls' rigid motion (u, v, omega) in the last step (at its end).
  const std::array<double, 3>& wall_velocity() const { return wall_vel_; }
  /// Save / restore the whole evolving state: fields, time, the dt history and first-step flag,
  /// the budget totals, the sides' own state (absorption filters, a paddle's velocity), the
  /// caisson's motion, the last step's volume sources and its log. A coupling window that the
  /// implicit scheme repeats starts again from it and repeats to the last bit (test flume_caisson);
  /// with the caisson's cut (a window that re-cut it is restored to the cut it started with).
  void save_state();
  void restore_state();
  /// The same state to or from a checkpoint file (flume/checkpoint.cpp; cosim/checkpoint.hpp),
  /// bit-exact: a run continued from it steps as the run that wrote it.
  void checkpoint(cosim::Archive& a);
  /// Re-cut the caisson when `displacement` (x, y m, theta rad: the caisson's from its drawn pose)
  /// departs from where its cells put it by more than flume.caisson.max_displacement of a cell in x
  /// or y: its cells become the drawn outline shifted by the nearest whole cells (recut()). Returns
  /// whether it did. Called by step() for a prescribed motion with flume.caisson.recut; a coupled
  /// run calls it between windows with the DEM's displacement.
  bool follow_caisson(const std::array<double, 3>& displacement);
  /// Shift the caisson's cells to the drawn outline moved by (di, dj) cells: cells it covers lose
  /// their water, cells it leaves take F and p from their open neighbour away from it and the
  /// caisson's velocity on their new faces; apertures, porous zones, panels (same count and order,
  /// their x, y moved), overtopping faces and wave source are cut again. Throws cosim::RunError when
  /// the shifted outline is off the cell faces or its panels differ in count, side, length or
  /// spacing (the uniform cells end there), naming the shift.
  void recut(int di, int dj);
  /// Where the caisson's cells are, in cells from the drawn outline, and in m (di dx, dj dy).
  std::array<int, 2> caisson_shift() const { return shift_; }
  /// The caisson's panels as drawn (no re-cut): those of caisson() when its cells have not moved.
  std::vector<Panel> drawn_panels() const;
  std::array<double, 2> caisson_offset() const {
    return {shift_[0] ? shift_[0] * cell_h_[0] : 0.0, shift_[1] ? shift_[1] * cell_h_[1] : 0.0};
  }
  /// Re-cuts so far, the last one, and the water they added since the start (m^2; the budget's
  /// own term: water_volume() = initial + inflow + sources + divergence + clipped + recut_total()).
  int recut_count() const { return recuts_; }
  const Recut& last_recut() const { return last_recut_; }
  double recut_total() const { return recut_total_; }
  /// Water that has crossed the caisson's top past its back since the start (m^2, shoreward +).
  double overtopping_total() const { return overtopping_total_; }
  /// Water the volume sources (the moving caisson's walls) have added since the start (m^2).
  double source_total() const { return source_total_; }
  /// With sources: the water the pressure solve's residual divergence (its tolerance times the
  /// sources' right-hand side) added in the other cells since the start (m^2).
  double divergence_total() const { return divergence_total_; }
  const Boundary& side(Side s) const { return *sides_[s]; }
  /// Water that has entered through the sides since the start (m^2 per unit width): the volume
  /// budget is water_volume() = initial volume + inflow_total() + source_total() +
  /// divergence_total() + clipped volume, to round-off.
  double inflow_total() const { return inflow_total_; }
  /// Names of the dt limits, in the order of StepLog::limit.
  const std::vector<std::string>& limit_names() const { return limit_names_; }

  double water_volume() const;
  /// Whether F, u, v and p are finite everywhere: one pass of multiply-adds (x * 0 is 0 for a
  /// finite x, NaN otherwise); cheap enough for every output time.
  bool state_is_finite() const;
  /// The first non-finite value among F, p, rho (cells) and u, v (faces), with its place:
  /// "u = nan at the x-face i 12, j 30 (x 0.175 m, y 0.44 m)"; empty when there is none.
  std::string first_non_finite() const;
  /// Velocity at a cell centre (average of the two faces), for output.
  void cell_velocity(std::vector<double>& uc, std::vector<double>& vc) const;
  /// Stable dt of every term now; index as limit_names(). Used by limit_dt and for a fixed dt.
  std::vector<double> stability_limits() const;
  /// Largest face Courant number |u| dt A / (Vc dx) for this dt (both directions), a face between
  /// two cells of air (F < kAirF) counted at air_weight times its own.
  double courant(double dt, double air_weight = 1.0) const;
  static constexpr double kAirF = 1e-6;
  /// courant(1.0), scanned once per step (the step's log).
  double courant_rate() const {
    if (courant_rate_ < 0) courant_rate_ = courant(1.0);
    return courant_rate_;
  }
  /// The Courant number per unit dt that the CFL limit holds at numerics.cfl: air faces weighted by
  /// cfl / cfl_air (the same scan as courant_rate() when the two limits are equal).
  double courant_limit_rate() const {
    const Numerics& n = cfg_.numerics;
    if (n.cfl_air == n.cfl) return courant_rate();
    if (courant_limit_rate_ < 0) courant_limit_rate_ = courant(1.0, n.cfl / n.cfl_air);
    return courant_limit_rate_;
  }

  /// Mass flux (kg s^-1 per unit width, signed along +x / +y) through every x-face / y-face in
  /// this step, consistent with the VOF step: the cell masses of F^{n+1} are those of F^n minus
  /// their net outflow times dt. Momentum advection transports u with it (advection.cpp). With
  /// the density filter the density is not that of F, and these are volume fluxes (m^2/s).
  const std::vector<double>& mass_flux_x() const { return mx_; }
  const std::vector<double>& mass_flux_y() const { return my_; }
  /// True when mass_flux_* are mass fluxes (sharp density), false when volume fluxes (filter).
  bool mass_consistent() const { return !cfg_.numerics.density_filter; }
  /// Open area (m^2 per unit width) of the control volume of every x-face / y-face: half of each
  /// adjacent cell's, floored at a fifth of the full one (as the Courant number floors cut cells).
  const std::vector<double>& face_volume_x() const { return vu_; }
  const std::vector<double>& face_volume_y() const { return vv_; }

 private:
  double limit_dt();
  void advect_vof(double dt);
  void mass_fluxes(double dt);
  void update_properties();
  void predict(double dt);
  void project(double dt);
  void correct(double dt);

  void face_volumes();
  void mark_plain_cells();
  // The apertures, porous zones and caisson with its outline shifted by `shift` cells; throws
  // std::invalid_argument as the constructors do. install_geometry makes them the flume's and
  // rebuilds what is derived from them (face volumes, the filter's fast path, the wave source).
  struct Geometry;
  Geometry cut_geometry(std::array<int, 2> shift) const;
  void install_geometry(Geometry&& g, std::array<int, 2> shift);
  /// The caisson cut at `shift` (cells from the drawn outline), cut again only when it is not there.
  void cut_at(std::array<int, 2> shift);
  void init_water();
  void init_pressure();
  void apply_velocity_boundaries(std::vector<double>& u, std::vector<double>& v) const;

  Config cfg_;
  Grid grid_;
  Apertures ap_;
  Fields f_;
  std::vector<std::unique_ptr<MomentumTerm>> terms_;
  std::vector<std::string> limit_names_;
  std::unique_ptr<Vof> vof_;
  std::array<std::unique_ptr<Boundary>, 4> sides_;
  Vof::Inflow inflow_;  // water fraction entering through each side's faces this step
  double inflow_total_ = 0;
  PoissonSolver poisson_;
  Stencil A_;
  std::unique_ptr<Porous> porous_;
  std::unique_ptr<Caisson> caisson_;
  std::unique_ptr<class WaveSource> wave_source_;
  std::array<double, 3> caisson_vel_{0, 0, 0}, caisson_acc_{0, 0, 0};
  bool caisson_carry_ = true;                // the walls' velocity carried on by the acceleration within a window
  double caisson_t0_ = 0;                    // when the coupled motion was set
  std::array<double, 3> wall_vel_{0, 0, 0};  // the walls' rigid motion in the last step
  std::vector<double> p_step_;               // the step's pressure before its solve (becomes p_last)
  // the re-cut caisson: its shift from the drawn outline (cells), the uniform cell it moves by (m;
  // NaN when its cells are not uniform), the re-cuts and their water
  std::array<int, 2> shift_{0, 0};
  std::array<double, 2> cell_h_{0, 0}, cell_min_{0, 0};
  int recuts_ = 0;
  double recut_total_ = 0, recut_pending_ = 0, source_at_recut_ = 0;
  Recut last_recut_;
  // Volume sources of this step (m^2/s into the cell; the net-flux mechanism): b += rate / dt in
  // the pressure equation, and the VOF's dilation term adds their water.
  std::vector<int> src_cell_;
  std::vector<double> src_rate_;
  double source_total_ = 0, divergence_total_ = 0, overtopping_total_ = 0;
  std::vector<double> panel_wn_;
  void update_sources(double t_next);
  std::vector<double> au_, av_, b_, Ff_;
  std::vector<double> au_rest_, av_rest_;  // with porous zones: the terms scaled in the pores
  std::vector<double> mx_, my_, vu_, vv_;
  // cells whose 3 x 3 neighbourhood is open: the density filter's fast path (built with it only)
  std::vector<unsigned char> filter_plain_;
  double t_ = 0, dt_prev_ = 0, next_stop_ = -1;
  // flume.time.dt_hold: the start times and smallest limits of the steps in the window, oldest first
  std::vector<double> hold_t_, hold_limit_;
  std::vector<std::pair<double, double>> hold_sorted_;  // held_step's scratch: (limit, weight)
  double held_step(double t, double limit);             // the window's lower envelope, this step's limit added
  mutable double courant_rate_ = -1;                    // courant(1.0) of the current velocities; < 0: not yet scanned
  mutable double courant_limit_rate_ = -1;              // courant_limit_rate(), the same way
  bool first_ = true;
  StepLog log_;
  struct SavedState;
  std::unique_ptr<SavedState> saved_;
};

}  // namespace flume
