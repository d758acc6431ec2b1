#include "replay.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "cosim/errors.hpp"
#include "cosim/h5.hpp"

namespace dem {

InterfaceRecord read_interface(const std::string& file) {
  namespace h5 = cosim::h5;
  auto bad = [&](const std::string& what) { throw cosim::InputError(file + ": " + what); };
  // In a run.h5 /interface and /windows are external links: one that does not resolve is an error,
  // never a record without windows.
  for (const char* group : {"/interface", "/windows"})
    if (h5::exists(file, group) && !h5::exists(file, std::string(group) + "/time"))
      bad(
          fmt::format("{} has no time: a link whose target is missing (run.h5 links flume.h5 and coupling.h5 "
                      "beside it), or not the layout of DESIGN.md section 4",
                      group));
  if (!h5::exists(file, "/interface/panels"))
    bad("no /interface/panels: not a flume.h5 or run.h5 with the caisson's panels (DESIGN.md section 4)");
  InterfaceRecord r;
  r.file = file;
  std::vector<std::uint64_t> pd, td, qd;
  const std::vector<double> panels = h5::read(file, "/interface/panels", &pd);
  r.time = h5::read(file, "/interface/time", &td);
  r.pressure = h5::read(file, "/interface/pressure", &qd);
  if (pd.size() != 2 || pd[1] != 5 || pd[0] == 0) bad("/interface/panels is not (np, 5) with np >= 1");
  const std::size_t np = pd[0], nt = r.time.size();
  if (td.size() != 1 || nt == 0) bad("/interface/time is not (nt) with nt >= 1");
  if (qd.size() != 2 || qd[0] != nt || qd[1] != np)
    bad(fmt::format("/interface/pressure is not (nt, np) = ({}, {}) as /interface/time and /interface/panels", nt, np));
  for (std::size_t i = 0; i < np; ++i) {
    const double* v = &panels[5 * i];
    for (int c = 0; c < 5; ++c)
      if (!std::isfinite(v[c])) bad(fmt::format("/interface/panels row {}: value {} is not finite", i, c));
    if (!(v[4] > 0)) bad(fmt::format("/interface/panels row {}: length {} (must be > 0)", i, v[4]));
    if (std::abs(std::hypot(v[2], v[3]) - 1) > 1e-9)
      bad(fmt::format("/interface/panels row {}: normal ({}, {}) is not a unit vector", i, v[2], v[3]));
    r.panels.push_back({v[0], v[1], v[2], v[3], v[4]});
  }
  for (std::size_t k = 0; k < nt; ++k) {
    if (!std::isfinite(r.time[k])) bad(fmt::format("/interface/time row {} is not finite", k));
    if (k > 0 && !(r.time[k] > r.time[k - 1]))
      bad(fmt::format("/interface/time must increase: row {} is {} after {}", k, r.time[k], r.time[k - 1]));
  }
  for (std::size_t k = 0; k < r.pressure.size(); ++k)
    if (!std::isfinite(r.pressure[k]))
      bad(fmt::format("/interface/pressure row {}, panel {}: {} is not finite", k / np, k % np, r.pressure[k]));
  if (!h5::exists(file, "/windows/time")) return r;
  r.window_end = h5::read(file, "/windows/time", nullptr);
  r.window_dt = h5::read(file, "/windows/dt", nullptr);
  const std::vector<double> sub = h5::read(file, "/windows/substeps", nullptr);
  if (r.window_end.size() != nt || r.window_dt.size() != nt || sub.size() != nt)
    bad(
        fmt::format("/windows has {} rows (time), {} (dt), {} (substeps): a coupled run writes one /interface row per "
                    "window, here {}",
                    r.window_end.size(), r.window_dt.size(), sub.size(), nt));
  for (std::size_t k = 0; k < nt; ++k) {
    if (!(r.window_dt[k] > 0) || !std::isfinite(r.window_dt[k]))
      bad(fmt::format("/windows/dt row {}: {} (must be > 0)", k, r.window_dt[k]));
    if (!(sub[k] >= 1) || sub[k] != std::floor(sub[k]))
      bad(fmt::format("/windows/substeps row {}: {} (must be a whole number >= 1)", k, sub[k]));
    if (std::abs(r.window_end[k] - r.time[k]) > 1e-9 * r.window_dt[k])
      bad(fmt::format("row {}: /windows/time {} is not /interface/time {}", k, r.window_end[k], r.time[k]));
    const double start = r.window_end[k] - r.window_dt[k], prev = k ? r.window_end[k - 1] : 0.0;
    if (std::abs(start - prev) > 1e-9 * r.window_dt[k])
      bad(fmt::format("window {} starts at {} (time - dt), not where the previous one ends ({})", k, start, prev));
    r.substeps.push_back(static_cast<long>(sub[k]));
  }
  return r;
}

void interpolate_pressure(const InterfaceRecord& r, double t, std::vector<double>& p) {
  const std::size_t np = r.panel_count(), nt = r.time.size();
  p.resize(np);
  if (t <= r.time.front() || nt == 1) return std::copy_n(r.row(0), np, p.begin()), void();
  if (t >= r.time.back()) return std::copy_n(r.row(nt - 1), np, p.begin()), void();
  const auto k = std::size_t(std::upper_bound(r.time.begin(), r.time.end(), t) - r.time.begin());
  const double w = (t - r.time[k - 1]) / (r.time[k] - r.time[k - 1]);
  const double *a = r.row(k - 1), *b = r.row(k);
  for (std::size_t i = 0; i < np; ++i) p[i] = (1 - w) * a[i] + w * b[i];
}

}  // namespace dem
