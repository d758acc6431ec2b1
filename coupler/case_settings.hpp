// The [coupling] keys as the coordinator and both solvers read them from the case: each side
// checks the coordinator's values against its own in the handshake (Endpoint::handshake).
#pragma once
#include "cosim/case.hpp"
#include "endpoint.hpp"

namespace coupler {

/// coupling.max_window, mode and scheme; refuses the scheme that is not built (implicit).
inline Endpoint::Settings settings_from_case(const cosim::Case& c) {
  const std::string& scheme = c.text("coupling.scheme");
  if (scheme == "implicit")
    c.fail("coupling.scheme",
           "\"implicit\" (iterating each window) is not built yet: neither solver can restore its window-start "
           "state; use \"parallel\" or \"serial\"");
  return {c.real("coupling.max_window"), c.text("coupling.mode") == "one-way" ? 1u : 0u, scheme == "serial" ? 1u : 0u};
}

}  // namespace coupler
