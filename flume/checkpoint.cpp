// The flume's state in a checkpoint file (Flume::checkpoint): what Flume::save_state keeps for a
// repeated coupling window, to and from HDF5 datasets. What a step rebuilds before reading it is
// left out, as there; a flume constructed from the same case then takes this state and steps on
// to the last bit (test_coupled_restart).
#include <fmt/format.h>

#include "cosim/checkpoint.hpp"
#include "cosim/errors.hpp"
#include "flume.hpp"

namespace flume {

namespace {
/// An array whose size the case fixes (cells, faces, a side's faces): a checkpoint of another
/// grid is refused, naming the array.
void io_sized(cosim::Archive& a, const std::string& name, std::vector<double>& v) {
  const std::size_t n = v.size();
  a.io(name, v);
  if (!a.writing() && v.size() != n)
    throw cosim::InputError(
        fmt::format("{}: flume/{} holds {} values, this case's flume has {} (a checkpoint of "
                    "another case or grid?)",
                    a.path(), name, v.size(), n));
}
}  // namespace

void Flume::checkpoint(cosim::Archive& a) {
  auto in = a.scope("flume");
  using Named = std::pair<const char*, std::vector<double>*>;
  for (auto [name, v] :
       {Named{"F", &f_.F}, Named{"p", &f_.p}, Named{"rho", &f_.rho}, Named{"mu", &f_.mu}, Named{"nut", &f_.nut},
        Named{"u", &f_.u}, Named{"v", &f_.v}, Named{"rho_u", &f_.rho_u}, Named{"rho_v", &f_.rho_v}})
    io_sized(a, name, *v);
  // empty before the first step and after a re-cut; a checkpoint without it (older) starts the next
  // solve from p alone, as after a re-cut
  if (a.writing() || a.has("p_last")) a.io("p_last", f_.p_last);
  a.io("t", t_), a.io("dt_prev", dt_prev_), a.io("next_stop", next_stop_), a.io("first", first_);
  // flume.time.dt_hold's window (absent in older checkpoints: the window starts empty)
  if (a.writing() || a.has("hold_t")) a.io("hold_t", hold_t_), a.io("hold_limit", hold_limit_);
  a.io("inflow_total", inflow_total_), a.io("source_total", source_total_);
  a.io("divergence_total", divergence_total_), a.io("overtopping_total", overtopping_total_);
  a.io("caisson_velocity", caisson_vel_), a.io("caisson_acceleration", caisson_acc_);
  a.io("caisson_motion_time", caisson_t0_), a.io("wall_velocity", wall_vel_), a.io("caisson_carry", caisson_carry_);
  {  // the caisson's cut (flume.caisson.recut): cut again where the run that wrote it had it
    auto cut = a.scope("caisson_cut");
    std::array<double, 2> shift{double(shift_[0]), double(shift_[1])};
    a.io("shift", shift), a.io("recuts", recuts_), a.io("total", recut_total_);
    a.io("pending", recut_pending_), a.io("source_at", source_at_recut_);
    a.io("last_t", last_recut_.t), a.io("last_removed", last_recut_.removed), a.io("last_added", last_recut_.added);
    a.io("last_sources", last_recut_.sources);
    const std::array<int, 2> s{int(shift[0]), int(shift[1])};
    if (!a.writing()) cut_at(s);
  }
  a.io("source_cells", src_cell_), a.io("source_rates", src_rate_);
  {
    auto log = a.scope("last_step");
    StepLog& s = log_;
    a.io("step", s.step), a.io("t", s.t), a.io("dt", s.dt), a.io("volume", s.volume);
    a.io("max_courant", s.max_courant), a.io("poisson_iterations", s.poisson_iterations);
    a.io("poisson_residual", s.poisson_residual), a.io("poisson_seconds", s.poisson_seconds);
    a.io("poisson_at_floor", s.poisson_at_floor), a.io("poisson_floor", s.poisson_floor);
    a.io("wall_seconds", s.wall_seconds), a.io("vof_clipped", s.vof_clipped), a.io("inflow", s.inflow);
    a.io("source", s.source), a.io("divergence", s.divergence), a.io("overtopping", s.overtopping);
    a.io("limit", s.limit);
  }
  static const char* kSide[4] = {"left", "right", "bottom", "top"};
  for (int k = 0; k < 4; ++k) {
    std::vector<double> s = sides_[k]->state();
    io_sized(a, fmt::format("sides/{}", kSide[k]), s);
    if (!a.writing()) sides_[k]->set_state(s);
  }
  courant_rate_ = courant_limit_rate_ = -1;
}

}  // namespace flume
