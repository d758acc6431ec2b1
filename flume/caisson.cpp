#include "caisson.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flume {

namespace {
// Nearest face to v among the faces f (for the message of an outline off the grid).
double nearest(const std::vector<double>& f, double v) {
  auto it = std::lower_bound(f.begin(), f.end(), v);
  if (it == f.end()) return f.back();
  if (it == f.begin()) return *it;
  return (*it - v) < (v - *(it - 1)) ? *it : *(it - 1);
}
}  // namespace

Caisson::Caisson(const Grid& g, const Apertures& ap, const CaissonSpec& spec) : spec_(spec) {
  const Polygon& poly = spec.polygon;
  std::vector<unsigned char> inside(std::size_t(g.cells()), 0);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double A = g.dx[i] * g.dy[j];
      const double a = polygon_rect_area(poly, g.xf[i], g.xf[i + 1], g.yf[j], g.yf[j + 1]);
      if (a < 1e-9 * A) continue;
      if (a < A * (1 - 1e-9)) {
        // say which vertex is off the faces
        std::string where;
        for (const auto& v : poly) {
          const double fx = nearest(g.xf, v[0]), fy = nearest(g.yf, v[1]);
          if (std::abs(fx - v[0]) > 1e-9 * std::max(1.0, std::abs(v[0])) ||
              std::abs(fy - v[1]) > 1e-9 * std::max(1.0, std::abs(v[1]))) {
            where = fmt::format(
                "; the vertex ({:g}, {:g}) is not on cell faces, the nearest are x = {:.10g} and y = {:.10g}", v[0],
                v[1], fx, fy);
            break;
          }
        }
        throw std::invalid_argument(
            fmt::format("the outline cuts the cell i {}, j {} (x {:g} to {:g} m, y {:g} to {:g} m, {:.1f} % inside): a "
                        "caisson keeps "
                        "its cells (small displacements), so its outline must lie on cell faces{}",
                        i, j, g.xf[i], g.xf[i + 1], g.yf[j], g.yf[j + 1], 100 * a / A, where));
      }
      inside[std::size_t(g.c(i, j))] = 1;
      cells_.push_back(g.c(i, j));
    }
  if (cells_.empty()) throw std::invalid_argument("the outline covers no cell of the grid");
  // centre of gravity: given, or the centroid of the outline
  if (spec.has_cog) {
    cog_ = spec.cog;
  } else {
    double A = 0, cx = 0, cy = 0;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const auto &p = poly[k], &q = poly[(k + 1) % poly.size()];
      const double c = p[0] * q[1] - q[0] * p[1];
      A += 0.5 * c;
      cx += (p[0] + q[0]) * c;
      cy += (p[1] + q[1]) * c;
    }
    cog_ = {cx / (6 * A), cy / (6 * A)};
  }
  // panels: faces between a caisson cell and an open cell, ordered front, bottom, back, top and
  // along each face from its lower (left) end
  auto open = [&](int i, int j) {
    return i >= 0 && i < g.nx && j >= 0 && j < g.ny && !inside[std::size_t(g.c(i, j))] &&
           ap.Vc[std::size_t(g.c(i, j))] > 0;
  };
  auto in = [&](int i, int j) { return i >= 0 && i < g.nx && j >= 0 && j < g.ny && inside[std::size_t(g.c(i, j))]; };
  for (int side = 0; side < 4; ++side) {
    const int di = side == 0 ? -1 : side == 2 ? 1 : 0, dj = side == 1 ? -1 : side == 3 ? 1 : 0;
    static const char* names[4] = {"front", "bottom", "back", "top"};
    const bool vertical = di != 0;
    const int n_outer = vertical ? g.nx : g.ny, n_inner = vertical ? g.ny : g.nx;
    for (int a = 0; a < n_outer; ++a)
      for (int b = 0; b < n_inner; ++b) {
        const int i = vertical ? a : b, j = vertical ? b : a;
        if (!in(i, j) || !open(i + di, j + dj)) continue;
        Panel p;
        p.side = names[side];
        p.nx = di;
        p.ny = dj;
        p.cell = g.c(i + di, j + dj);
        if (vertical) {
          p.x = di < 0 ? g.xf[i] : g.xf[i + 1];
          p.y = g.yc[j];
          p.length = g.dy[j];
          p.delta = 0.5 * g.dx[i + di];
        } else {
          p.x = g.xc[i];
          p.y = dj < 0 ? g.yf[j] : g.yf[j + 1];
          p.length = g.dx[i];
          p.delta = 0.5 * g.dy[j + dj];
        }
        panels_.push_back(p);
      }
  }
  // Order: a counter-clockwise walk round the outline from the front's top corner (the DEM cuts
  // its panels in the same order): front top to bottom, bottom front to back, back bottom to top,
  // top back to front.
  std::stable_sort(panels_.begin(), panels_.end(), [](const Panel& a, const Panel& b) {
    auto rank = [](const Panel& p) { return p.nx < 0 ? 0 : p.ny < 0 ? 1 : p.nx > 0 ? 2 : 3; };
    const int ra = rank(a), rb = rank(b);
    if (ra != rb) return ra < rb;
    switch (ra) {
      case 0:
        return a.x != b.x ? a.x < b.x : a.y > b.y;
      case 1:
        return a.y != b.y ? a.y < b.y : a.x < b.x;
      case 2:
        return a.x != b.x ? a.x > b.x : a.y < b.y;
      default:
        return a.y != b.y ? a.y > b.y : a.x > b.x;
    }
  });
  if (panels_.empty()) throw std::invalid_argument("no face of the caisson touches open water or air");
  // the overtopping line: x = the outline's largest x, from its top to the top of the grid
  double x_back = poly[0][0], y_top = poly[0][1];
  for (const auto& v : poly) x_back = std::max(x_back, v[0]), y_top = std::max(y_top, v[1]);
  const int ib =
      int(std::lower_bound(g.xf.begin(), g.xf.end(), x_back - 1e-9 * std::max(1.0, std::abs(x_back))) - g.xf.begin());
  if (ib > 0 && ib < g.nx)
    for (int j = 0; j < g.ny; ++j)
      if (g.yc[j] > y_top) overtop_faces_.push_back(g.fx(ib, j));
}

void Caisson::pressures(const std::vector<double>& p, const std::vector<double>& rho, std::array<double, 2> gravity,
                        std::array<double, 2> wall_accel, std::vector<double>& out) const {
  out.resize(panels_.size());
  for (std::size_t k = 0; k < panels_.size(); ++k) {
    const Panel& q = panels_[k];
    const double gn = gravity[0] * q.nx + gravity[1] * q.ny, an = wall_accel[0] * q.nx + wall_accel[1] * q.ny;
    out[k] = p[std::size_t(q.cell)] - q.delta * rho[std::size_t(q.cell)] * (gn - an);
  }
}

std::array<double, 3> Caisson::force(const std::vector<double>& panel_p) const {
  double fx = 0, fy = 0, m = 0;
  for (std::size_t k = 0; k < panels_.size(); ++k) {
    const Panel& q = panels_[k];
    const double px = -panel_p[k] * q.nx * q.length, py = -panel_p[k] * q.ny * q.length;
    fx += px;
    fy += py;
    m += (q.x - cog_[0]) * py - (q.y - cog_[1]) * px;
  }
  return {fx, fy, m};
}

namespace {
double lerp_series(const std::vector<double>& t, const std::vector<double>& v, double x) {
  if (x <= t.front()) return v.front();
  if (x >= t.back()) return v.back();
  const std::size_t k = std::size_t(std::upper_bound(t.begin(), t.end(), x) - t.begin());
  return v[k - 1] + (x - t[k - 1]) / (t[k] - t[k - 1]) * (v[k] - v[k - 1]);
}
}  // namespace

std::array<double, 3> Caisson::velocity(double t) const {
  if (spec_.motion == "sine") {
    const double s = std::sin(2 * M_PI * t / spec_.period);
    return {spec_.u_max * s, spec_.v_max * s, 0.0};
  }
  if (spec_.motion == "series")
    return {lerp_series(spec_.series_t, spec_.series_u, t), lerp_series(spec_.series_t, spec_.series_v, t),
            lerp_series(spec_.series_t, spec_.series_omega, t)};
  return {0, 0, 0};
}

std::array<double, 3> Caisson::acceleration(double t) const {
  if (spec_.motion == "sine") {
    const double w = 2 * M_PI / spec_.period, c = w * std::cos(w * t);
    return {spec_.u_max * c, spec_.v_max * c, 0.0};
  }
  if (spec_.motion == "series") {
    const auto& T = spec_.series_t;
    if (t <= T.front() || t >= T.back()) return {0, 0, 0};
    const std::size_t k = std::size_t(std::upper_bound(T.begin(), T.end(), t) - T.begin());
    const double h = T[k] - T[k - 1];
    return {(spec_.series_u[k] - spec_.series_u[k - 1]) / h, (spec_.series_v[k] - spec_.series_v[k - 1]) / h,
            (spec_.series_omega[k] - spec_.series_omega[k - 1]) / h};
  }
  return {0, 0, 0};
}

std::array<double, 3> Caisson::displacement(double t) const {
  if (spec_.motion == "sine") {
    const double w = 2 * M_PI / spec_.period, c = (1 - std::cos(w * t)) / w;
    return {spec_.u_max * c, spec_.v_max * c, 0.0};
  }
  if (spec_.motion == "series") {
    std::array<double, 3> d{0, 0, 0};
    const auto& T = spec_.series_t;
    const std::vector<double>* v[3] = {&spec_.series_u, &spec_.series_v, &spec_.series_omega};
    // trapezoids over the samples up to t (held before the first and after the last)
    double t0 = 0;
    auto add = [&](double a, double b) {
      for (int c = 0; c < 3; ++c) d[c] += 0.5 * (lerp_series(T, *v[c], a) + lerp_series(T, *v[c], b)) * (b - a);
    };
    for (double tk : T) {
      if (tk <= t0) continue;
      if (tk >= t) break;
      add(t0, tk);
      t0 = tk;
    }
    if (t > t0) add(t0, t);
    return d;
  }
  return {0, 0, 0};
}

void Caisson::normal_velocity(const std::array<double, 3>& vel, std::vector<double>& out) const {
  out.resize(panels_.size());
  for (std::size_t k = 0; k < panels_.size(); ++k) {
    const Panel& q = panels_[k];
    const double wx = vel[0] - vel[2] * (q.y - cog_[1]), wy = vel[1] + vel[2] * (q.x - cog_[0]);
    out[k] = wx * q.nx + wy * q.ny;
  }
}

}  // namespace flume
