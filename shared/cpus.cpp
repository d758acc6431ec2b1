// CPU sets of a process (coupling.pin_cores): what it may run on, as text, and pinning.
#include "cosim/cpus.hpp"

#include <sched.h>

#include <cctype>

namespace cosim {

std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> out;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return out;
  for (int k = 0; k < CPU_SETSIZE; ++k)
    if (CPU_ISSET(k, &set)) out.push_back(k);
  return out;
}

std::string cpu_list(const std::vector<int>& cpus) {
  std::string t;
  for (std::size_t k = 0; k < cpus.size();) {
    std::size_t e = k;
    while (e + 1 < cpus.size() && cpus[e + 1] == cpus[e] + 1) ++e;
    if (!t.empty()) t += ',';
    t += std::to_string(cpus[k]);
    if (e > k) {
      t += e >= k + 2 ? '-' : ',';
      t += std::to_string(cpus[e]);
    }
    k = e + 1;
  }
  return t;
}

std::vector<int> parse_cpu_list(const std::string& text) {
  std::vector<int> out;
  std::size_t k = 0;
  auto number = [&](int& v) {
    if (k >= text.size() || !std::isdigit(static_cast<unsigned char>(text[k]))) return false;
    v = 0;
    while (k < text.size() && std::isdigit(static_cast<unsigned char>(text[k])) && v < CPU_SETSIZE)
      v = 10 * v + (text[k++] - '0');
    return v < CPU_SETSIZE;
  };
  while (k < text.size()) {
    int a = 0, b = 0;
    if (!number(a)) return {};
    b = a;
    if (k < text.size() && text[k] == '-' && (++k, !number(b))) return {};
    for (int c = a; c <= b; ++c) out.push_back(c);
    if (k < text.size() && text[k++] != ',') return {};
  }
  return out;
}

bool pin_to(const std::vector<int>& cpus) {
  if (cpus.empty()) return false;
  cpu_set_t set;
  CPU_ZERO(&set);
  for (int c : cpus) CPU_SET(c, &set);
  return sched_setaffinity(0, sizeof set, &set) == 0;
}

}  // namespace cosim
