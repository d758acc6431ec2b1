// CPU sets of a process: the solvers of a coupled run pin themselves to cores of their own
// (coupling.pin_cores; the coupler hands each its set in COSIM_PIN_CPUS).
#pragma once
#include <string>
#include <vector>

namespace cosim {

/// The CPUs this process may run on (its affinity), ascending.
std::vector<int> allowed_cpus();
/// "0", "0,2", "0-3" (runs of three or more joined).
std::string cpu_list(const std::vector<int>& cpus);
/// Parse a cpu_list() text ("1", "2,3", "0-3"); empty on anything else.
std::vector<int> parse_cpu_list(const std::string& text);
/// Restrict this process (and the threads it starts) to `cpus`; false when refused.
bool pin_to(const std::vector<int>& cpus);

}  // namespace cosim
