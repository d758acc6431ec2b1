// Ctrl-C and SIGTERM: the handler only sets a flag; time loops and waits look at it, so that every
// file is flushed as the stack unwinds (errors.hpp).
#include <csignal>

#include "cosim/errors.hpp"

namespace cosim {

namespace {
volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int sig) { g_signal = sig; }
}  // namespace

void install_signal_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

void check_interrupt() {
  if (g_signal) throw Interrupted{static_cast<int>(g_signal)};
}

int interrupt_signal() { return static_cast<int>(g_signal); }

}  // namespace cosim
