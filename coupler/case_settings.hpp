// The [coupling] keys as the coordinator and both solvers read them from the case: each side
// checks the coordinator's values against its own in the handshake (Endpoint::handshake).
#pragma once
#include "cosim/case.hpp"
#include "endpoint.hpp"

namespace coupler {

/// coupling.max_window, mode and scheme (0 parallel, 1 serial, 2 implicit).
inline Endpoint::Settings settings_from_case(const cosim::Case& c) {
  const std::string& scheme = c.text("coupling.scheme");
  return {c.real("coupling.max_window"), c.text("coupling.mode") == "one-way" ? 1u : 0u,
          scheme == "serial"     ? 1u
          : scheme == "implicit" ? 2u
                                 : 0u};
}

}  // namespace coupler
