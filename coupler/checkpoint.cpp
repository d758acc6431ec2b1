// The coordinator's state in a checkpoint file (RUN/checkpoints/coupler-<window>.h5): what it
// carries from one window to the next, so that a continued run takes the same windows, the same
// guesses and the same stop, and the values in the segment that the next window reads.
#include <fmt/format.h>

#include "cosim/checkpoint.hpp"
#include "cosim/errors.hpp"
#include "relaxation.hpp"
#include "scheme.hpp"

namespace coupler {

void Aitken::checkpoint(cosim::Archive& a) {
  auto in = a.scope("aitken");
  a.io("factor", omega_), a.io("last_residual", last_r_), a.io("have_last", have_last_);
}

void GrowthWatch::checkpoint(cosim::Archive& a) {
  auto in = a.scope("growth_watch");
  a.io("last", last_);
  std::array<double, 2> change{change_[0], change_[1]}, t{t_[0], t_[1]};
  a.io("change", change), a.io("t", t);
  change_[0] = change[0], change_[1] = change[1], t_[0] = t[0], t_[1] = t[1];
  a.io("first_change", first_change_), a.io("first_t", first_t_), a.io("last_change", last_change_);
  a.io("fed", fed_), a.io("run", run_), a.io("span", span_);
  if (a.writing() || a.has("slow_run")) {  // not in checkpoints written before the slow watch
    a.io("slow_first_change", slow_first_change_), a.io("slow_first_t", slow_first_t_);
    a.io("slow_run", slow_run_), a.io("slow_span", slow_span_), a.io("slow_changes", slow_changes_);
  }
}

void Coordinator::checkpoint(cosim::Archive& a) {
  auto in = a.scope("coordinator");
  Header& h = seg_.header();
  long seq = long(h.window_seq.load());
  a.io("window", seq), a.io("t", last_t_end_);
  a.io("accepted", accepted_), a.io("acceleration", accel_);
  if (aitken_) aitken_->checkpoint(a);
  if (watch_) watch_->checkpoint(a);
  // the exchanged values: what the next window reads (and, implicit, the DEM's last state)
  const std::size_t n = seg_.panel_count();
  auto buffer = [&](const std::string& name, std::span<double> b) {
    std::vector<double> v(b.begin(), b.end());
    a.io(name, v);
    if (a.writing()) return;
    if (v.size() != b.size())
      throw cosim::InputError(
          fmt::format("{}: coordinator/{} holds {} values, this run's panels need {} (a checkpoint "
                      "of another case?)",
                      a.path(), name, v.size(), b.size()));
    std::copy(v.begin(), v.end(), b.begin());
  };
  for (std::uint32_t k = 0; k < 2; ++k) {
    buffer(fmt::format("pressure{}", k), seg_.pressure(k).first(n));
    buffer(fmt::format("velocity{}", k), seg_.velocity(k).first(2 * n));
    buffer(fmt::format("caisson{}", k), seg_.caisson(k));
  }
  std::uint32_t pr = h.pressure_read.load(), vr = h.velocity_read.load();
  a.io("pressure_read", pr), a.io("velocity_read", vr);
  if (a.writing()) return;
  if (pr > 1 || vr > 1)
    throw cosim::InputError(a.path() + ": coordinator/pressure_read or velocity_read is not 0 or 1");
  h.pressure_read.store(pr), h.velocity_read.store(vr);
  h.window_seq.store(std::uint64_t(seq));
}

}  // namespace coupler
