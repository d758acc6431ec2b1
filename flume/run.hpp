#pragma once
#include "cosim/cli.hpp"

namespace flume {
/// `flume run CASE`: load the case, build the flume it describes, run it, write the output.
int run_case(const cosim::RunOptions& options);
}  // namespace flume

namespace cosim {
class Case;
}
namespace flume {
struct Config;
/// The flume a case describes (input errors name the key); for `flume run` and the tests.
Config config_from_case(const cosim::Case& c);
}  // namespace flume
