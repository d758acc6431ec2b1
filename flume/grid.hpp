// Staggered, non-uniform Cartesian grid (MAC): p, F at cell centres, u on x-faces, v on y-faces.
//
// Cell (i, j), 0 <= i < nx, 0 <= j < ny, spans [xf[i], xf[i+1]] x [yf[j], yf[j+1]].
// u(i, j) sits on the x-face at xf[i] of row j (0 <= i <= nx); v(i, j) on the y-face at yf[j] of
// column i (0 <= j <= ny). Arrays are row-major with x fastest:
//   cell  c = i + nx j,  x-face  i + (nx+1) j,  y-face  i + nx j.
#pragma once
#include <vector>

#include "config.hpp"

namespace flume {

struct Grid {
  int nx = 0, ny = 0;
  std::vector<double> xf, yf;  // faces, nx+1 and ny+1
  std::vector<double> xc, yc;  // centres
  std::vector<double> dx, dy;  // cell sizes
  std::vector<double> dxu;     // nx+1: distance between the centres either side of x-face i (half a cell at a boundary)
  std::vector<double> dyv;     // ny+1: the same for y-faces

  int cells() const { return nx * ny; }
  int c(int i, int j) const { return i + nx * j; }
  int fx(int i, int j) const { return i + (nx + 1) * j; }
  int fy(int i, int j) const { return i + nx * j; }
  int nfx() const { return (nx + 1) * ny; }
  int nfy() const { return nx * (ny + 1); }
  double min_spacing() const;
  /// Column whose cell contains x (clamped to the grid).
  int column_of(double x) const;
  int row_of(double y) const;
};

/// Faces of one axis from its blocks, every spacing divided by `refine`. A block whose length is
/// not a whole number of cells (within 1e-6 of a cell) is an input error (std::invalid_argument).
std::vector<double> axis_faces(const std::vector<Block>& blocks, int refine);
Grid make_grid(const GridSpec& spec);

}  // namespace flume
