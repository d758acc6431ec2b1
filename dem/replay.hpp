// `dem run CASE --replay FILE.h5`: the DEM alone under recorded panel pressures (DESIGN.md
// section 4). FILE is a flume.h5 or a run.h5 (whose /interface and /windows are external links):
//   /interface/panels (np, 5)  x, y, nx, ny, length      /interface/time (nt)
//   /interface/pressure (nt, np)  Pa, gauge               /windows/time, dt, substeps (run.h5)
// With /windows (a coupled run: one /interface row per window, the values the DEM got) each
// window is replayed as the coupled DEM ran it: `substeps` equal steps of dt / substeps, the
// window's pressure held over them. Without, the pressure is linear in time between the rows.
// Outside the record the case says (dem.replay.outside): refuse, or hold the first / last row.
#pragma once
#include <string>
#include <vector>

#include "panels.hpp"

namespace dem {

struct InterfaceRecord {
  std::string file;
  std::vector<Panel> panels;
  std::vector<double> time;      // s, increasing
  std::vector<double> pressure;  // Pa, (nt, np) row-major
  // a coupled run's windows, one per row of /interface (empty for a flume.h5)
  std::vector<double> window_end, window_dt;  // s
  std::vector<long> substeps;

  std::size_t panel_count() const { return panels.size(); }
  bool windows() const { return !window_end.empty(); }
  const double* row(std::size_t k) const { return pressure.data() + k * panels.size(); }
};

/// Read and check a record; throws cosim::InputError "FILE: what" (shapes, non-increasing
/// times, non-finite values, windows that do not match /interface row by row).
InterfaceRecord read_interface(const std::string& file);

/// The pressure at time t, linear between the rows; before the first row and after the last
/// the first and last rows (the caller refuses times outside when the case says so).
void interpolate_pressure(const InterfaceRecord& r, double t, std::vector<double>& p);

}  // namespace dem
