#include "favor.hpp"

#include <algorithm>
#include <cmath>

namespace flume {

namespace {
using Pt = std::array<double, 2>;

// Sutherland-Hodgman clip of a polygon by the half plane  s * (p[axis] - c) <= 0.  The clipper is
// convex, so the area of the result is exact for any (also non-convex) subject polygon.
Polygon clip(const Polygon& in, int axis, double c, double s) {
  Polygon out;
  if (in.empty()) return out;
  out.reserve(in.size() + 4);
  for (std::size_t k = 0; k < in.size(); ++k) {
    const Pt& a = in[k];
    const Pt& b = in[(k + 1) % in.size()];
    const double da = s * (a[axis] - c), db = s * (b[axis] - c);
    if (da <= 0) out.push_back(a);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
      const double t = da / (da - db);
      out.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
    }
  }
  return out;
}

// Shoelace formula about the origin (ox, oy): near the polygon, so a thin strip keeps its digits.
double signed_area(const Polygon& p, double ox, double oy) {
  double s = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Pt& a = p[k];
    const Pt& b = p[(k + 1) % p.size()];
    s += (a[0] - ox) * (b[1] - oy) - (b[0] - ox) * (a[1] - oy);
  }
  return 0.5 * s;
}
}  // namespace

double polygon_rect_area(const Polygon& poly, double x0, double x1, double y0, double y1) {
  Polygon p = clip(poly, 0, x0, -1.0);
  p = clip(p, 0, x1, 1.0);
  p = clip(p, 1, y0, -1.0);
  p = clip(p, 1, y1, 1.0);
  return std::abs(signed_area(p, x0, y0));
}

Polygon bed_polygon(const std::vector<double>& bx, const std::vector<double>& by, double x_min, double x_max,
                    double y_floor) {
  Polygon p;
  const double below = y_floor - 1.0;
  const double left = std::min(x_min, bx.front()) - 1.0, right = std::max(x_max, bx.back()) + 1.0;
  p.push_back({left, below});
  p.push_back({right, below});
  p.push_back({right, by.back()});
  for (std::size_t k = bx.size(); k-- > 0;) p.push_back({bx[k], by[k]});
  p.push_back({left, by.front()});
  return p;
}

Apertures cut_cells(const Grid& g, const std::vector<Polygon>& solids, double min_open) {
  Apertures a;
  a.Vc.assign(g.cells(), 1.0);
  a.Ax.assign(g.nfx(), 1.0);
  a.Ay.assign(g.nfy(), 1.0);
  if (solids.empty()) return a;
  auto solid_area = [&](double x0, double x1, double y0, double y1) {
    double s = 0;
    for (const Polygon& p : solids) s += polygon_rect_area(p, x0, x1, y0, y1);
    return s;
  };
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double A = g.dx[i] * g.dy[j];
      double open = 1.0 - solid_area(g.xf[i], g.xf[i + 1], g.yf[j], g.yf[j + 1]) / A;
      open = std::clamp(open, 0.0, 1.0);
      a.Vc[g.c(i, j)] = open < min_open ? 0.0 : (open > 1.0 - 1e-12 ? 1.0 : open);
    }
  // A face's open fraction: the solid area of a thin strip around it over the strip's area.
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i <= g.nx; ++i) {
      const double e = 1e-6 * (i < g.nx ? g.dx[i] : g.dx[i - 1]);
      double open = 1.0 - solid_area(g.xf[i] - e, g.xf[i] + e, g.yf[j], g.yf[j + 1]) / (2 * e * g.dy[j]);
      open = std::clamp(open, 0.0, 1.0);
      if ((i > 0 && a.Vc[g.c(i - 1, j)] == 0.0) || (i < g.nx && a.Vc[g.c(i, j)] == 0.0)) open = 0.0;
      a.Ax[g.fx(i, j)] = open < 1e-9 ? 0.0 : (open > 1.0 - 1e-9 ? 1.0 : open);
    }
  for (int j = 0; j <= g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double e = 1e-6 * (j < g.ny ? g.dy[j] : g.dy[j - 1]);
      double open = 1.0 - solid_area(g.xf[i], g.xf[i + 1], g.yf[j] - e, g.yf[j] + e) / (2 * e * g.dx[i]);
      open = std::clamp(open, 0.0, 1.0);
      if ((j > 0 && a.Vc[g.c(i, j - 1)] == 0.0) || (j < g.ny && a.Vc[g.c(i, j)] == 0.0)) open = 0.0;
      a.Ay[g.fy(i, j)] = open < 1e-9 ? 0.0 : (open > 1.0 - 1e-9 ? 1.0 : open);
    }
  return a;
}

}  // namespace flume
