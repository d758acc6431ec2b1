#include "panels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dem {

std::vector<Panel> cut_outline(const std::vector<double>& px, const std::vector<double>& py,
                               const std::vector<int>& edges, double dx, double dy) {
  std::vector<Panel> out;
  const int nv = static_cast<int>(px.size());
  for (int e : edges) {
    const double x0 = px[std::size_t(e)], y0 = py[std::size_t(e)];
    const double x1 = px[std::size_t((e + 1) % nv)], y1 = py[std::size_t((e + 1) % nv)];
    const double ex = x1 - x0, ey = y1 - y0, len = std::hypot(ex, ey);
    const double h = std::abs(ex) >= std::abs(ey) ? dx : dy;
    const int n = std::max(1, static_cast<int>(std::lround(len / h)));
    for (int k = 0; k < n; ++k) {
      const double s = (k + 0.5) / n;
      out.push_back({x0 + s * ex, y0 + s * ey, ey / len + 0.0, -ex / len + 0.0, len / n});  // + 0: no -0
    }
  }
  return out;
}

void rectangle_outline(double x0, double y0, double B, double H, std::vector<double>& px, std::vector<double>& py) {
  px = {x0, x0, x0 + B, x0 + B};
  py = {y0 + H, y0, y0, y0 + H};
}

std::string panel_mismatch(const std::vector<Panel>& ours, const std::vector<Panel>& theirs, double cell,
                           std::size_t max_lines, const char* where) {
  char line[256];
  if (ours.size() != theirs.size()) {
    std::snprintf(line, sizeof line, "%s has %zu panels, the case's caisson %zu", where, theirs.size(), ours.size());
    return line;
  }
  std::string out;
  std::size_t lines = 0, more = 0;
  auto add = [&](const char* s) {
    lines < max_lines ? (out += (out.empty() ? "" : "; ") + std::string(s), ++lines) : ++more;
  };
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const Panel &a = ours[i], &b = theirs[i];
    if (a.nx * b.nx + a.ny * b.ny < 1.0 - 1e-9) {
      std::snprintf(line, sizeof line, "panel %zu: normal (%.6g, %.6g) in %s, (%.6g, %.6g) from the case", i, b.nx,
                    b.ny, where, a.nx, a.ny);
      add(line);
    } else if (std::abs(a.length - b.length) > 1e-6 * cell) {
      std::snprintf(line, sizeof line, "panel %zu: length %.9g m in %s, %.9g m from the case", i, b.length, where,
                    a.length);
      add(line);
    } else if (const double d = std::hypot(a.x - b.x, a.y - b.y); d > cell) {
      std::snprintf(line, sizeof line,
                    "panel %zu: at (%.6g, %.6g) in %s, (%.6g, %.6g) from the case: %.3g m apart, more than a "
                    "cell (%.3g m)",
                    i, b.x, b.y, where, a.x, a.y, d, cell);
      add(line);
    }
  }
  if (more) out += "; and " + std::to_string(more) + " more";
  return out;
}

PanelLoad attach_panels(const Bodies& b, int body, const std::vector<Panel>& panels) {
  PanelLoad L;
  L.body = body;
  const auto k = std::size_t(body);
  const double c = std::cos(b.theta[k]), s = std::sin(b.theta[k]);
  for (const Panel& p : panels) {
    const double rx = p.x - b.x[k], ry = p.y - b.y[k];
    L.dx.push_back(c * rx + s * ry), L.dy.push_back(-s * rx + c * ry);  // R(-theta) r
    L.nx.push_back(c * p.nx + s * p.ny), L.ny.push_back(-s * p.nx + c * p.ny);
    L.length.push_back(p.length);
  }
  L.pressure.assign(panels.size(), 0.0);
  return L;
}

void still_water_pressure(PanelLoad& L, const Bodies& b, double level, double rho_g) {
  const auto k = std::size_t(L.body);
  const double s = std::sin(b.theta[k]), c = std::cos(b.theta[k]);
  for (std::size_t i = 0; i < L.size(); ++i)
    L.pressure[i] = std::max(0.0, rho_g * (level - (b.y[k] + s * L.dx[i] + c * L.dy[i])));
}

void panel_force(const PanelLoad& L, const Bodies& b, double thickness, double& Fx, double& Fy, double& M) {
  const auto k = std::size_t(L.body);
  const double c = std::cos(b.theta[k]), s = std::sin(b.theta[k]);
  Fx = Fy = M = 0;
  for (std::size_t i = 0; i < L.size(); ++i) {
    const double rx = c * L.dx[i] - s * L.dy[i], ry = s * L.dx[i] + c * L.dy[i];
    const double nx = c * L.nx[i] - s * L.ny[i], ny = s * L.nx[i] + c * L.ny[i];
    const double f = -L.pressure[i] * L.length[i] * thickness;
    const double fx = f * nx, fy = f * ny;
    Fx += fx, Fy += fy, M += rx * fy - ry * fx;
  }
}

void add_panel_forcing(const PanelLoad& L, Bodies& b, double thickness) {
  double Fx, Fy, M;
  panel_force(L, b, thickness, Fx, Fy, M);
  const auto k = std::size_t(L.body);
  b.fx[k] += Fx + L.added[0] * L.lagged_accel[0], b.fy[k] += Fy + L.added[1] * L.lagged_accel[1];
  b.torque[k] += M + L.added[2] * L.lagged_accel[2];
  b.ext_fx[k] += Fx, b.ext_fy[k] += Fy, b.ext_m[k] += M;
}

}  // namespace dem
