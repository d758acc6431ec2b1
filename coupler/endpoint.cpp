#include "endpoint.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

#include "cosim/errors.hpp"

namespace coupler {

Endpoint::Endpoint(const std::string& segment_name, Side side, double timeout_s)
    : seg_(Segment::attach(segment_name)), side_(side), timeout_s_(timeout_s), parent_(getppid()) {
  me_ = &seg_.header().side[static_cast<int>(side)];
  // The first beat before `attached`: the coordinator, once it sees both sides attached, takes a
  // side without a beat for silent (a side preempted between the two was declared hung).
  heartbeat();
  if (me_->attached.exchange(1) != 0)
    throw cosim::RunError(fmt::format("segment {}: a {} is attached already", segment_name, side_name(side)));
}

Endpoint::~Endpoint() = default;

void Endpoint::require(Step s, const char* call) const {
  static const char* names[] = {"attached", "ready (panels published / read)", "inside a window", "over"};
  if (step_ != s)
    throw cosim::RunError(fmt::format("coupling: {} called while {} ({} expected)", call,
                                      names[static_cast<int>(step_)], names[static_cast<int>(s)]));
}

void Endpoint::heartbeat() { me_->heartbeat_ns.store(monotonic_ns(), std::memory_order_relaxed); }

RunState Endpoint::state() const { return static_cast<RunState>(seg_.header().state.load()); }

bool Endpoint::keep_waiting() {
  heartbeat();
  if (cosim::interrupt_signal()) return false;
  // The coordinator is our parent: when it is gone, nobody will open another window.
  if (getppid() != parent_) return false;
  RunState s = state();
  return s != RunState::Failed && s != RunState::Finished;
}

void Endpoint::publish_panels(std::span<const double> panels, double proposed_dt,
                              std::span<const double> initial_pressure) {
  require(Step::Attached, "publish_panels");
  if (side_ != Side::Flume) throw cosim::RunError("coupling: only the flume publishes panels");
  if (panels.size() % 5 != 0) throw cosim::RunError("coupling: panels must be rows of 5 values");
  std::size_t n = panels.size() / 5;
  if (n > seg_.capacity())
    throw cosim::RunError(
        fmt::format("coupling: {} panels, but the segment holds {} (coupling.max_panels)", n, seg_.capacity()));
  if (!initial_pressure.empty() && initial_pressure.size() != n)
    throw cosim::RunError(fmt::format("coupling: {} initial pressures for {} panels", initial_pressure.size(), n));
  std::copy(panels.begin(), panels.end(), seg_.panels().begin());
  Header& h = seg_.header();
  if (!initial_pressure.empty()) {
    std::copy(initial_pressure.begin(), initial_pressure.end(), seg_.pressure(h.pressure_read.load()).begin());
    std::copy(initial_pressure.begin(), initial_pressure.end(), seg_.pressure(1 - h.pressure_read.load()).begin());
  }
  h.panel_hash = panel_hash(panels);
  me_->proposed_dt = proposed_dt;
  h.panel_count.store(static_cast<std::uint32_t>(n), std::memory_order_release);
  panel_count_ = static_cast<std::uint32_t>(n);
  std::uint32_t created = static_cast<std::uint32_t>(RunState::Created);
  h.state.compare_exchange_strong(created, static_cast<std::uint32_t>(RunState::Ready));
  step_ = Step::Ready;
}

std::span<const double> Endpoint::wait_panels() {
  require(Step::Attached, "wait_panels");
  const auto start = monotonic_ns();
  while (state() == RunState::Created) {
    if (!keep_waiting()) throw cosim::RunError("coupling: the run stopped before the flume published its panels");
    if ((monotonic_ns() - start) * 1e-9 > timeout_s_)
      throw cosim::RunError(fmt::format("coupling: no panels from the flume after {} s", timeout_s_));
    usleep(2000);
  }
  if (state() != RunState::Ready && state() != RunState::Running)
    throw cosim::RunError("coupling: the run stopped before the flume published its panels");
  panel_count_ = seg_.panel_count();
  auto p = seg_.panels().first(std::size_t(panel_count_) * 5);
  if (panel_hash(p) != seg_.header().panel_hash)
    throw cosim::RunError("coupling: the panels in the segment do not match the hash the flume published");
  step_ = Step::Ready;
  return p;
}

std::string Endpoint::handshake(std::span<const double> own, const Settings& mine) const {
  if (step_ == Step::Attached) throw cosim::RunError("coupling: handshake called before the panels were exchanged");
  const Header& h = seg_.header();
  const char* me = side_name(side_);
  static const char* modes[] = {"two-way", "one-way", nullptr};
  static const char* schemes[] = {"parallel", "serial", "implicit"};
  auto name = [](const char* const* names, std::uint32_t k) { return k < 3 && names[k] ? names[k] : "?"; };
  std::string out;
  auto add = [&](const std::string& m) { out += (out.empty() ? "" : "; ") + m; };
  if (h.version != kProtocolVersion)
    add(fmt::format("protocol version: segment {}, {} {}", h.version, me, kProtocolVersion));
  const std::size_t n = own.size() / 5;
  const std::uint64_t hash = panel_hash(own);
  if (n != panel_count_ || hash != h.panel_hash)
    add(fmt::format("panels: the flume has {} (geometry hash {:016x}), the {} {} (hash {:016x})", panel_count_,
                    h.panel_hash, me, n, hash));
  if (h.max_window != mine.max_window)
    add(fmt::format("coupling.max_window: coupler {:.9g} s, {} {:.9g} s", h.max_window, me, mine.max_window));
  if (h.mode != mine.mode)
    add(fmt::format("coupling.mode: coupler {}, {} {}", name(modes, h.mode), me, name(modes, mine.mode)));
  if (h.scheme != mine.scheme)
    add(fmt::format("coupling.scheme: coupler {}, {} {}", name(schemes, h.scheme), me, name(schemes, mine.scheme)));
  return out;
}

std::optional<Endpoint::Window> Endpoint::next_window() {
  require(Step::Ready, "next_window");
  if (!wait_on(me_->go, [this] { return keep_waiting(); })) {
    step_ = Step::Over;
    if (int sig = cosim::interrupt_signal()) throw cosim::Interrupted{sig};
    return std::nullopt;
  }
  const Header& h = seg_.header();
  RunState s = state();
  if (s == RunState::Finished || s == RunState::Failed) {
    step_ = Step::Over;
    return std::nullopt;
  }
  step_ = Step::InWindow;
  heartbeat();
  return Window{h.window_start, h.window_end, h.window_seq.load(), h.iteration.load()};
}

std::span<const double> Endpoint::pressure_in() {
  require(Step::InWindow, "pressure_in");
  return seg_.pressure(seg_.header().pressure_read.load()).first(panel_count_);
}
std::span<double> Endpoint::pressure_out() {
  require(Step::InWindow, "pressure_out");
  return seg_.pressure(1 - seg_.header().pressure_read.load()).first(panel_count_);
}
std::span<const double> Endpoint::velocity_in() {
  require(Step::InWindow, "velocity_in");
  return seg_.velocity(seg_.header().velocity_read.load()).first(std::size_t(panel_count_) * 2);
}
std::span<double> Endpoint::velocity_out() {
  require(Step::InWindow, "velocity_out");
  return seg_.velocity(1 - seg_.header().velocity_read.load()).first(std::size_t(panel_count_) * 2);
}
std::span<double> Endpoint::caisson_out() {
  require(Step::InWindow, "caisson_out");
  return seg_.caisson(1 - seg_.header().velocity_read.load());
}
std::span<const double> Endpoint::caisson_in() {
  require(Step::InWindow, "caisson_in");
  return seg_.caisson(seg_.header().velocity_read.load());
}

void Endpoint::finish_window(double proposed_dt, double seconds, std::uint32_t substeps, double power) {
  require(Step::InWindow, "finish_window");
  me_->proposed_dt = proposed_dt;
  me_->window_seconds = seconds;
  me_->substeps = substeps;
  me_->power = power;
  me_->done_seq.store(seg_.header().window_seq.load());
  heartbeat();
  step_ = Step::Ready;
  me_->done.post();
}

void Endpoint::fail(const std::string& message, int code) {
  std::size_t n = std::min(message.size(), sizeof(me_->error_message) - 1);
  std::memcpy(me_->error_message, message.data(), n);
  me_->error_message[n] = '\0';
  me_->error_code.store(code == 0 ? 1 : code);
  me_->done.post();  // wake the coordinator if it waits for this side
  step_ = Step::Over;
}

}  // namespace coupler
