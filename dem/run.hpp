#pragma once
#include "cosim/cli.hpp"

namespace dem {
/// `dem run CASE`: load the case, build the particles and bodies, run, write dem.h5.
int run_case(const cosim::RunOptions& options);
/// `dem pack CASE`: build and settle the mound; write its last state for later runs.
int pack_case(const cosim::RunOptions& options);
}  // namespace dem
