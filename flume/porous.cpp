#include "porous.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flume {

void Porous::coefficients(const PorousZone& z, double nu, double& a, double& b) {
  const double n = z.porosity, D = z.diameter;
  if (z.law == "engelund") {
    a = z.alpha * std::pow(1 - n, 3) / (n * n) * nu / (D * D);
    b = z.beta * (1 - n) / (n * n * n) / D;
  } else {
    a = z.alpha * (1 - n) * (1 - n) / (n * n * n) * nu / (D * D);
    b = z.beta * (z.kc > 0 ? 1 + 7.5 / z.kc : 1.0) * (1 - n) / (n * n * n) / D;
  }
}

double Porous::steady_gradient(const PorousZone& z, double nu, double U) {
  double a, b;
  coefficients(z, nu, a, b);
  return a * U + b * std::abs(U) * U;
}

Porous::Porous(const Grid& g, const std::vector<PorousZone>& zones, const std::vector<Polygon>& solids, double nu_water,
               Apertures& ap, const Polygon* moved) {
  // Cells: the open fraction loses (1 - n) of the zone's area; the porosity for output.
  gamma_c_.assign(std::size_t(g.cells()), 1.0);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const int c = g.c(i, j);
      const double x0 = g.xf[i], x1 = g.xf[i + 1], y0 = g.yf[j], y1 = g.yf[j + 1];
      const double A = g.dx[i] * g.dy[j];
      if (moved && polygon_rect_area(*moved, x0, x1, y0, y1) > A * (1 - 1e-9)) continue;
      double solid = 0;
      for (const Polygon& p : solids) solid += polygon_rect_area(p, x0, x1, y0, y1);
      double covered = solid, lost = 0;
      int first = -1;
      for (std::size_t z = 0; z < zones.size(); ++z) {
        const double q = polygon_rect_area(zones[z].polygon, x0, x1, y0, y1);
        if (q <= 0) continue;
        covered += q;
        lost += (1 - zones[z].porosity) * q;
        if (covered > A * (1 + 1e-9))
          throw std::invalid_argument(fmt::format(
              "flume.porous[{}] overlaps {} in the cell i {}, j {} (x {:g} to {:g} m, y {:g} to {:g} m): porous zones "
              "must not overlap each other or a solid (an obstacle or the bed)",
              z, first >= 0 ? fmt::format("flume.porous[{}]", first) : std::string("a solid"), i, j, x0, x1, y0, y1));
        first = int(z);
      }
      if (lost == 0 || ap.Vc[c] == 0.0) continue;
      const double open_geom = ap.Vc[c] * A;
      ap.Vc[c] = std::max(ap.Vc[c] - lost / A, 0.0);
      gamma_c_[c] = ap.Vc[c] * A / open_geom;
    }
  build_faces(g, true, zones, nu_water, ap.Ax, fx_);
  build_faces(g, false, zones, nu_water, ap.Ay, fy_);
  beta_x_.assign(std::size_t(g.nfx()), 1.0);
  beta_y_.assign(std::size_t(g.nfy()), 1.0);
  damp_x_.assign(fx_.k.size(), 1.0);
  damp_y_.assign(fy_.k.size(), 1.0);
}

void Porous::build_faces(const Grid& g, bool x, const std::vector<PorousZone>& zones, double nu, std::vector<double>& A,
                         FaceSet& fs) {
  const int ni = x ? g.nx + 1 : g.nx, nj = x ? g.ny : g.ny + 1;
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const int k = x ? g.fx(i, j) : g.fy(i, j);
      if (A[std::size_t(k)] == 0.0) continue;
      // a thin strip around the face, as cut_cells measures the solids
      double x0, x1, y0, y1, len;
      if (x) {
        const double e = 1e-6 * (i < g.nx ? g.dx[i] : g.dx[i - 1]);
        x0 = g.xf[i] - e, x1 = g.xf[i] + e, y0 = g.yf[j], y1 = g.yf[j + 1], len = 2 * e * g.dy[j];
      } else {
        const double e = 1e-6 * (j < g.ny ? g.dy[j] : g.dy[j - 1]);
        x0 = g.xf[i], x1 = g.xf[i + 1], y0 = g.yf[j] - e, y1 = g.yf[j] + e, len = 2 * e * g.dx[i];
      }
      double lost = 0, lost_cm = 0, rl = 0, rq = 0;  // sums over zones, per unit open length
      for (const PorousZone& z : zones) {
        double theta = polygon_rect_area(z.polygon, x0, x1, y0, y1) / len;  // of the whole face
        if (theta < 1e-9) continue;
        theta = std::min(theta / A[std::size_t(k)], 1.0);  // of its open length
        const double n = z.porosity;
        double a, b;
        coefficients(z, nu, a, b);
        lost += (1 - n) * theta;
        lost_cm += (1 - n) * theta * (1 - z.inertia);
        rl += theta * a * n;
        rq += theta * b * n * n;
      }
      if (lost == 0) continue;
      const double gamma = 1 - lost;
      const double lambda = 1 - lost_cm;  // gamma + (1 - gamma) C_M, summed over the zones
      const double s = gamma / lambda;
      A[std::size_t(k)] *= gamma;
      fs.k.push_back(k);
      fs.s.push_back(s);
      fs.rl.push_back(s * rl);
      fs.rq.push_back(s * rq);
    }
}

void Porous::begin_step(const std::vector<double>& u, const std::vector<double>& v, double dt) {
  auto one = [dt](const FaceSet& fs, const std::vector<double>& w, std::vector<double>& damp,
                  std::vector<double>& beta) {
    for (std::size_t m = 0; m < fs.k.size(); ++m) {
      const int k = fs.k[m];
      damp[m] = 1 / (1 + dt * (fs.rl[m] + fs.rq[m] * std::abs(w[std::size_t(k)])));
      beta[std::size_t(k)] = fs.s[m] * damp[m];
    }
  };
  one(fx_, u, damp_x_, beta_x_);
  one(fy_, v, damp_y_, beta_y_);
}

void Porous::predict(std::vector<double>& u, const std::vector<double>& a_rest, double dt, bool x_faces) const {
  const FaceSet& fs = x_faces ? fx_ : fy_;
  const std::vector<double>& damp = x_faces ? damp_x_ : damp_y_;
  for (std::size_t m = 0; m < fs.k.size(); ++m) {
    const std::size_t k = std::size_t(fs.k[m]);
    u[k] = (u[k] - dt * (1 - fs.s[m]) * a_rest[k]) * damp[m];
  }
}

}  // namespace flume
