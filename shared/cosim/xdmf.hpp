// XDMF sidecars, so ParaView opens our HDF5 files directly (File > Open > flume.xmf).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace cosim::xdmf {

/// Cell-centred fields on a rectilinear grid: h5 datasets `/fields/<name>` of shape (ns, ny, nx),
/// grid faces `/grid/xf` (nx+1) and `/grid/yf` (ny+1). One grid per snapshot time; `statics` are
/// time-independent cell fields `/grid/<name>` (ny, nx) shown at every time (the open fraction).
void write_rect_fields(const std::string& xmf_path, const std::string& h5_name, std::size_t nx, std::size_t ny,
                       const std::vector<double>& times, const std::vector<std::string>& fields,
                       const std::vector<std::string>& statics = {});

/// Point sets: `/particles/state` (ns, N, 3) x, y, theta; `/particles/shape` (N, 3) a, b, n.
/// ParaView shows points with `radius` (= a), `angle` (theta) and `body` attributes.
void write_particles(const std::string& xmf_path, const std::string& h5_name, std::size_t n,
                     const std::vector<double>& times);

}  // namespace cosim::xdmf
