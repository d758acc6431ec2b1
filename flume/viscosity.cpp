// Viscous stress, explicit, with a variable viscosity (water, air, and an eddy viscosity later).
//
//   a = (1/rho_f) div tau,   tau = mu (grad u + grad u^T),   mu = F mu_w + (1 - F) mu_a (+ rho nu_t)
//
// Normal stresses at cell centres, shear stress at cell corners with the mean viscosity of the
// cells around the corner. Walls: no-slip puts u = 0 on the wall (one-sided difference over half a
// cell), free-slip and open sides carry no shear. Stability of the explicit step (FTCS):
// dt <= 1 / (2 nu (1/dx^2 + 1/dy^2)) with nu = mu / rho the largest over the cells. Units: m/s^2.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "flume.hpp"
#include "parallel.hpp"

namespace flume {

namespace {
class Viscosity final : public MomentumTerm {
 public:
  const char* name() const override { return "viscosity"; }

  double max_dt(const Flume& fl) const override {
    const Grid& g = fl.grid();
    const Fields& f = fl.fields();
    inverses(g);
    // the largest nu (1/dx^2 + 1/dy^2): one division a cell instead of three (measured: 2.5 % of
    // the paper's flume step went to this scan)
    const double most = max_rows(g.ny, g.cells(), 0.0, [&](int j) {
      const double idy2 = idy_[std::size_t(j)] * idy_[std::size_t(j)];
      const double* mu = f.mu.data() + std::size_t(g.c(0, j));
      const double* rho = f.rho.data() + std::size_t(g.c(0, j));
      double m = 0;
      for (int i = 0; i < g.nx; ++i)
        m = std::max(m, mu[i] * (idx_[std::size_t(i)] * idx_[std::size_t(i)] + idy2) / rho[i]);
      return m;
    });
    return most > 0 ? 0.5 / most : std::numeric_limits<double>::infinity();
  }

  void add(const Flume& fl, std::vector<double>& au, std::vector<double>& av) override {
    const Grid& g = fl.grid();
    const Fields& f = fl.fields();
    const Apertures& ap = fl.apertures();
    const int nx = g.nx, ny = g.ny;
    const auto& u = f.u;
    const auto& v = f.v;
    txx_.resize(g.cells());
    tyy_.resize(g.cells());
    txy_.resize(std::size_t(nx + 1) * (ny + 1));
    const long cells = long(nx) * ny;
    inverses(g);
    const double *idx = idx_.data(), *idy = idy_.data(), *idxu = idxu_.data(), *idyv = idyv_.data();
    for_rows(ny, cells, [&](int j) {
      for (int i = 0; i < nx; ++i) {
        const int c = g.c(i, j);
        txx_[c] = 2 * f.mu[c] * (u[g.fx(i + 1, j)] - u[g.fx(i, j)]) * idx[i];
        tyy_[c] = 2 * f.mu[c] * (v[g.fy(i, j + 1)] - v[g.fy(i, j)]) * idy[j];
      }
    });
    const bool noslip_l = fl.side(kLeft).no_slip();
    const bool noslip_r = fl.side(kRight).no_slip();
    const bool noslip_b = fl.side(kBottom).no_slip();
    const bool noslip_t = fl.side(kTop).no_slip();
    // corners (i, j) at (xf[i], yf[j])
    for_rows(ny + 1, cells, [&](int j) {
      for (int i = 0; i <= nx; ++i) {
        const bool left = i == 0, right = i == nx, bottom = j == 0, top = j == ny;
        txy_[i + (nx + 1) * j] = 0.0;                      // no shear unless set below
        if ((left || right) && (bottom || top)) continue;  // the tank's corners: both velocities 0
        double mu = 0;
        int m = 0;
        for (int jj = j - 1; jj <= j; ++jj)
          for (int ii = i - 1; ii <= i; ++ii)
            if (ii >= 0 && ii < nx && jj >= 0 && jj < ny) {
              mu += f.mu[g.c(ii, jj)];
              ++m;
            }
        mu = m == 4 ? 0.25 * mu : mu / m;
        double dudy, dvdx;
        if (bottom || top) {
          const bool noslip = bottom ? noslip_b : noslip_t;
          if (!noslip) continue;
          const int jc = bottom ? 0 : ny - 1;
          dudy = (bottom ? 1.0 : -1.0) * u[g.fx(i, jc)] * idyv[j];
          dvdx = 0.0;
        } else {
          dudy = (u[g.fx(i, j)] - u[g.fx(i, j - 1)]) * idyv[j];
          if (left || right) {
            const bool noslip = left ? noslip_l : noslip_r;
            if (!noslip) continue;
            const int ic = left ? 0 : nx - 1;
            dvdx = (left ? 1.0 : -1.0) * v[g.fy(ic, j)] * idxu[i];
            dudy = 0.0;
          } else {
            dvdx = (v[g.fy(i, j)] - v[g.fy(i - 1, j)]) * idxu[i];
          }
        }
        txy_[i + (nx + 1) * j] = mu * (dudy + dvdx);
      }
    });
    for_rows(ny, cells, [&](int j) {
      for (int i = 1; i < nx; ++i) {
        const int k = g.fx(i, j);
        if (ap.Ax[k] == 0.0) continue;
        const double dtxx = (txx_[g.c(i, j)] - txx_[g.c(i - 1, j)]) * idxu[i];
        const double dtxy = (txy_[i + (nx + 1) * (j + 1)] - txy_[i + (nx + 1) * j]) * idy[j];
        au[k] += (dtxx + dtxy) / f.rho_u[k];
      }
    });
    for_rows(ny - 1, cells, [&](int jm) {
      const int j = jm + 1;
      for (int i = 0; i < nx; ++i) {
        const int k = g.fy(i, j);
        if (ap.Ay[k] == 0.0) continue;
        const double dtyy = (tyy_[g.c(i, j)] - tyy_[g.c(i, j - 1)]) * idyv[j];
        const double dtxy = (txy_[(i + 1) + (nx + 1) * j] - txy_[i + (nx + 1) * j]) * idx[i];
        av[k] += (dtyy + dtxy) / f.rho_v[k];
      }
    });
  }

 private:
  // The grid's inverse spacings, once (multiplying instead of dividing: the divisions were most
  // of this term's time): 1/dx, 1/dy, 1/dxu, 1/dyv.
  void inverses(const Grid& g) const {
    if (idx_.size() == std::size_t(g.nx) && idy_.size() == std::size_t(g.ny)) return;
    auto inv = [](const std::vector<double>& h, std::vector<double>& out) {
      out.resize(h.size());
      for (std::size_t k = 0; k < h.size(); ++k) out[k] = h[k] > 0 ? 1 / h[k] : 0.0;
    };
    inv(g.dx, idx_), inv(g.dy, idy_), inv(g.dxu, idxu_), inv(g.dyv, idyv_);
  }
  std::vector<double> txx_, tyy_, txy_;
  mutable std::vector<double> idx_, idy_, idxu_, idyv_;  // set once (inverses), read by max_dt and add
};
}  // namespace

std::unique_ptr<MomentumTerm> make_viscosity() { return std::make_unique<Viscosity>(); }

}  // namespace flume
