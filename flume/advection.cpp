// Momentum advection, u . grad u, on the MAC grid, transported with the VOF step's own mass
// fluxes; its stability limit is the CFL condition.
//
//   a_u = -(1/(rho_f V)) sum_sides m_s (u_s - u_P)      (finite-volume advective form)
//
// over the four sides of the u (or v) control volume (V its open area, rho_f^{n+1} its density):
// m_s the mass flux through the side, half of each cell face it covers (Flume::mass_flux_x/y),
// u_s the advected velocity reconstructed there from the upwind side with a van Leer (1974)
// limited slope (harmonic mean of the one-sided slopes, zero at an extremum): second order where
// smooth, bounded at fronts and jets. Because rho_f V changes by exactly -dt sum m_s over the
// step, this is the conservative update (rho_f V u)^{n+1} = (rho_f V u)^n - dt sum m_s u_s: the
// momentum a water parcel carries into an air face goes with its mass (Rudman 1998, Int. J. Numer.
// Meth. Fluids 28:357; on staggered grids Arrufat et al. 2021, Comput. Fluids 215:104785).
// Transporting velocity with volume fluxes instead gives the air faces beside a splash the
// water's momentum at the air's density: the runaway of the sharp one-fluid step.
//
// The slopes are taken only where the three faces of a slope are of one phase (densities within
// a factor 2); a slope across the interface is set to 0, so the reconstruction there is first
// order upwind. Why: the velocity is continuous across the surface but its gradient is not, and
// a slope from a water face and an air face, carried by the water's mass flux, kicks the first air
// face off the surface's velocity. Measured on the dam break (a/40, t = 0.06 s): with slopes
// across the interface the face above the falling column's top moved at -0.36 m/s under a surface
// at -0.50 m/s, and the first air row took the difference sideways as a jet of 1-2.3 m/s that set
// the Courant step; with one-phase slopes the air follows the surface (-0.52 m/s), the steps to
// 0.42 s fall from 1176 to 686 at a/40, and the front and the standing wave keep their accuracy
// (Huang et al. 2026, arXiv:2606.02467, make the same point: the transported velocity must stay
// monotone across the density jump).
// Stability: |u| dt A / (Vc dx) <= cfl per direction, the same Courant number the VOF sweeps need
// (<= 1/2). Units: m/s^2.
#include <algorithm>
#include <cmath>

#include "flume.hpp"
#include "parallel.hpp"

namespace flume {

namespace {
// van Leer's limited slope of the one-sided slopes a / h1 and b / h2 (differences a, b over the
// distances h1, h2): 2 p q / (p + q) for p q > 0, else 0, written 2 a b / (a h2 + b h1) so that a
// slope costs one division instead of three (the divisions were most of this term's time).
inline double van_leer(double a, double b, double h1, double h2) {
  const double ab = a * b;
  return ab > 0 ? 2 * ab / (a * h2 + b * h1) : 0.0;
}

// Densities of a slope's three faces within this factor: one phase (see the header).
constexpr double kOnePhase = 2.0;

class Advection final : public MomentumTerm {
 public:
  const char* name() const override { return "cfl"; }
  bool scaled_in_pores() const override { return false; }

  double max_dt(const Flume& fl) const override {
    const double co = fl.courant_limit_rate();  // Courant number per unit dt, air faces weighted
    return co > 0 ? fl.config().numerics.cfl / co : std::numeric_limits<double>::infinity();
  }

  void add(const Flume& fl, std::vector<double>& au, std::vector<double>& av) override {
    const Grid& g = fl.grid();
    const Fields& f = fl.fields();
    const Apertures& ap = fl.apertures();
    const int nx = g.nx, ny = g.ny;
    const auto& u = f.u;
    const auto& v = f.v;
    // Limited slopes, once per face: of u along x and y at the x-faces, of v along y and x at the
    // y-faces; 0 at the ends (first order next to a boundary).
    sux_.resize(g.nfx());
    suy_.resize(g.nfx());
    svy_.resize(g.nfy());
    svx_.resize(g.nfy());
    // A slope only from faces of one phase; across the interface the reconstruction is first
    // order (see the header).
    const auto& ru = f.rho_u;
    const auto& rv = f.rho_v;
    auto one = [&](double a, double b, double c) { return std::max({a, b, c}) <= kOnePhase * std::min({a, b, c}); };
    for_rows(ny, long(nx) * ny, [&](int j) {
      for (int i = 0; i <= nx; ++i) {
        const int k = g.fx(i, j);
        const bool in = i > 0 && i < nx;
        sux_[k] = in && one(ru[k - 1], ru[k], ru[k + 1])
                      ? van_leer(u[k] - u[k - 1], u[k + 1] - u[k], g.dx[i - 1], g.dx[i])
                      : 0.0;
        suy_[k] = in && j > 0 && j < ny - 1 && one(ru[k - (nx + 1)], ru[k], ru[k + (nx + 1)])
                      ? van_leer(u[k] - u[k - (nx + 1)], u[k + (nx + 1)] - u[k], g.dyv[j], g.dyv[j + 1])
                      : 0.0;
      }
    });
    for_rows(ny + 1, long(nx) * ny, [&](int j) {
      for (int i = 0; i < nx; ++i) {
        const int k = g.fy(i, j);
        svy_[k] = j > 0 && j < ny && one(rv[k - nx], rv[k], rv[k + nx])
                      ? van_leer(v[k] - v[k - nx], v[k + nx] - v[k], g.dy[j - 1], g.dy[j])
                      : 0.0;
        svx_[k] = i > 0 && i < nx - 1 && one(rv[k - 1], rv[k], rv[k + 1])
                      ? van_leer(v[k] - v[k - 1], v[k + 1] - v[k], g.dxu[i], g.dxu[i + 1])
                      : 0.0;
      }
    });
    auto su_x = [&](int i, int j) { return sux_[g.fx(i, j)]; };
    auto su_y = [&](int i, int j) { return suy_[g.fx(i, j)]; };
    auto sv_y = [&](int i, int j) { return svy_[g.fy(i, j)]; };
    auto sv_x = [&](int i, int j) { return svx_[g.fy(i, j)]; };

    // Transport: the step's mass fluxes (Flume::mass_flux_x/y) on the sides of each face's
    // control volume, half of each cell face it covers; divided by the control volume's mass.
    const auto& mx = fl.mass_flux_x();
    const auto& my = fl.mass_flux_y();
    const bool mass = fl.mass_consistent();
    const auto& vu = fl.face_volume_x();
    const auto& vv = fl.face_volume_y();

    // u-equation, interior x-faces
    for_rows(ny, long(nx) * ny, [&](int j) {
      for (int i = 1; i < nx; ++i) {
        const int k = g.fx(i, j);
        if (ap.Ax[k] == 0.0) continue;
        const double uP = u[k];
        double s = 0;
        {  // east side, at the centre of cell i
          const double m = 0.5 * (mx[k] + mx[k + 1]);
          const double us = m > 0 ? uP + su_x(i, j) * 0.5 * g.dx[i] : u[k + 1] - su_x(i + 1, j) * 0.5 * g.dx[i];
          s += m * (us - uP);
        }
        {  // west side, at the centre of cell i-1
          const double m = 0.5 * (mx[k - 1] + mx[k]);
          const double us = m > 0 ? u[k - 1] + su_x(i - 1, j) * 0.5 * g.dx[i - 1] : uP - su_x(i, j) * 0.5 * g.dx[i - 1];
          s -= m * (us - uP);
        }
        {  // north side, at yf[j+1]
          const double m = 0.5 * (my[g.fy(i - 1, j + 1)] + my[g.fy(i, j + 1)]);
          if (m != 0.0) {
            double us;
            if (m > 0 || j + 1 >= ny)
              us = uP + su_y(i, j) * (g.yf[j + 1] - g.yc[j]);
            else
              us = u[k + nx + 1] - su_y(i, j + 1) * (g.yc[j + 1] - g.yf[j + 1]);
            s += m * (us - uP);
          }
        }
        {  // south side, at yf[j]
          const double m = 0.5 * (my[g.fy(i - 1, j)] + my[g.fy(i, j)]);
          if (m != 0.0) {
            double us;
            if (m < 0 || j == 0)
              us = uP - su_y(i, j) * (g.yc[j] - g.yf[j]);
            else
              us = u[k - (nx + 1)] + su_y(i, j - 1) * (g.yf[j] - g.yc[j - 1]);
            s -= m * (us - uP);
          }
        }
        au[k] -= s / ((mass ? f.rho_u[k] : 1.0) * vu[k]);
      }
    });

    // v-equation, interior y-faces
    for_rows(ny - 1, long(nx) * ny, [&](int jm) {
      const int j = jm + 1;
      for (int i = 0; i < nx; ++i) {
        const int k = g.fy(i, j);
        if (ap.Ay[k] == 0.0) continue;
        const double vP = v[k];
        double s = 0;
        {  // north side, at the centre of cell row j
          const double m = 0.5 * (my[k] + my[k + nx]);
          const double vs = m > 0 ? vP + sv_y(i, j) * 0.5 * g.dy[j] : v[k + nx] - sv_y(i, j + 1) * 0.5 * g.dy[j];
          s += m * (vs - vP);
        }
        {  // south side, at the centre of row j-1
          const double m = 0.5 * (my[k - nx] + my[k]);
          const double vs =
              m > 0 ? v[k - nx] + sv_y(i, j - 1) * 0.5 * g.dy[j - 1] : vP - sv_y(i, j) * 0.5 * g.dy[j - 1];
          s -= m * (vs - vP);
        }
        {  // east side, at xf[i+1]
          const double m = 0.5 * (mx[g.fx(i + 1, j - 1)] + mx[g.fx(i + 1, j)]);
          if (m != 0.0) {
            double vs;
            if (m > 0 || i + 1 >= nx)
              vs = vP + sv_x(i, j) * (g.xf[i + 1] - g.xc[i]);
            else
              vs = v[k + 1] - sv_x(i + 1, j) * (g.xc[i + 1] - g.xf[i + 1]);
            s += m * (vs - vP);
          }
        }
        {  // west side, at xf[i]
          const double m = 0.5 * (mx[g.fx(i, j - 1)] + mx[g.fx(i, j)]);
          if (m != 0.0) {
            double vs;
            if (m < 0 || i == 0)
              vs = vP - sv_x(i, j) * (g.xc[i] - g.xf[i]);
            else
              vs = v[k - 1] + sv_x(i - 1, j) * (g.xf[i] - g.xc[i - 1]);
            s -= m * (vs - vP);
          }
        }
        av[k] -= s / ((mass ? f.rho_v[k] : 1.0) * vv[k]);
      }
    });
  }

 private:
  std::vector<double> sux_, suy_, svy_, svx_;
};
}  // namespace

std::unique_ptr<MomentumTerm> make_advection() { return std::make_unique<Advection>(); }

}  // namespace flume
