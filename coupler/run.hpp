#pragma once
#include "cosim/cli.hpp"

namespace coupler {
int run_case(const cosim::RunOptions& options);
}  // namespace coupler
