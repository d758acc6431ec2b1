#include "grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace flume {

std::vector<double> axis_faces(const std::vector<Block>& blocks, int refine) {
  if (blocks.empty()) throw std::invalid_argument("no grid blocks");
  if (refine < 1) throw std::invalid_argument("refine must be >= 1");
  std::vector<double> f{blocks.front().x0};
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const Block& k = blocks[b];
    if (!(k.x1 > k.x0) || !(k.d > 0))
      throw std::invalid_argument("block " + std::to_string(b) + ": need x1 > x0 and d > 0");
    if (std::abs(k.x0 - f.back()) > 1e-9 * std::max(1.0, std::abs(k.x0)))
      throw std::invalid_argument("block " + std::to_string(b) + " starts at " + std::to_string(k.x0) +
                                  " but the previous one ends at " + std::to_string(f.back()));
    const double d = k.d / refine;
    const double n_real = (k.x1 - k.x0) / d;
    const long n = std::lround(n_real);
    if (n < 1 || std::abs(n_real - n) > 1e-6)
      throw std::invalid_argument("block " + std::to_string(b) + " [" + std::to_string(k.x0) + ", " +
                                  std::to_string(k.x1) + "] is not a whole number of cells of " + std::to_string(d) +
                                  " m (" + std::to_string(n_real) + ")");
    // Faces from the block's ends, not by accumulation: no drift over many cells.
    for (long m = 1; m <= n; ++m) f.push_back(k.x0 + (k.x1 - k.x0) * double(m) / double(n));
  }
  return f;
}

Grid make_grid(const GridSpec& spec) {
  Grid g;
  g.xf = axis_faces(spec.x, spec.refine);
  g.yf = axis_faces(spec.y, spec.refine);
  g.nx = int(g.xf.size()) - 1;
  g.ny = int(g.yf.size()) - 1;
  auto centres = [](const std::vector<double>& f, std::vector<double>& c, std::vector<double>& d,
                    std::vector<double>& dc) {
    const std::size_t n = f.size() - 1;
    c.resize(n);
    d.resize(n);
    dc.resize(n + 1);
    for (std::size_t k = 0; k < n; ++k) {
      c[k] = 0.5 * (f[k] + f[k + 1]);
      d[k] = f[k + 1] - f[k];
    }
    dc[0] = 0.5 * d[0];
    dc[n] = 0.5 * d[n - 1];
    for (std::size_t k = 1; k < n; ++k) dc[k] = c[k] - c[k - 1];
  };
  centres(g.xf, g.xc, g.dx, g.dxu);
  centres(g.yf, g.yc, g.dy, g.dyv);
  return g;
}

double Grid::min_spacing() const {
  return std::min(*std::min_element(dx.begin(), dx.end()), *std::min_element(dy.begin(), dy.end()));
}

int Grid::column_of(double x) const {
  const auto it = std::upper_bound(xf.begin(), xf.end(), x);
  return std::clamp(int(it - xf.begin()) - 1, 0, nx - 1);
}

int Grid::row_of(double y) const {
  const auto it = std::upper_bound(yf.begin(), yf.end(), y);
  return std::clamp(int(it - yf.begin()) - 1, 0, ny - 1);
}

}  // namespace flume
