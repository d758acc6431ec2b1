// Two kinds of failure (STYLE.md 8): input errors say what to fix and exit 2; run failures say
// where and why and exit 1. Internal invariants are asserts, on in debug builds.
#pragma once
#include <stdexcept>
#include <string>

namespace cosim {

/// Bad input: a case file, a --set override, a command-line argument. Exit status 2.
/// The message names the file, line and key, the bad value and the allowed range.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A run that cannot go on: a diverged solve, a lost partner, a full disk. Exit status 1.
struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Ctrl-C or SIGTERM: thrown from the time loop by check_interrupt(), so that files flush while
/// the stack unwinds; the executable exits 128 + signal (130, 143).
struct Interrupted {
  int signal;
};

/// SIGINT and SIGTERM set a flag that the loops look at (cli_main installs the handlers).
void install_signal_handlers();
/// Throws Interrupted once SIGINT or SIGTERM has arrived.
void check_interrupt();
/// The signal received (0: none); for loops that must stop a partner before unwinding.
int interrupt_signal();

/// Exit codes of every executable (DESIGN.md section 1).
enum ExitCode : int { kExitOk = 0, kExitRunFailed = 1, kExitBadInput = 2, kExitSigInt = 130, kExitSigTerm = 143 };

}  // namespace cosim
