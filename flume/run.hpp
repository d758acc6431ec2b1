#pragma once
#include "cosim/cli.hpp"

namespace flume {
/// `flume run CASE`: load the case, build the flume it describes, run it, write the output.
int run_case(const cosim::RunOptions& options);
}  // namespace flume
