// Fluid pressure on the caisson: its wet surface cut into panels (DESIGN.md section 2: centre x,
// y, outward unit normal nx, ny, length; one per flume cell face), each carrying a gauge pressure
// p (Pa). The force and the moment about the centre of gravity, at the panels' CURRENT positions
// (the panels move with the body):
//   F = - sum_i p_i n_i l_i t,      M = sum_i (r_i x F_i)_z,   r_i = R(theta - theta_0) (c_i - g_0)
// t = dem.thickness (fluid forces are per thickness), c_i the panel's centre and g_0 the centre of
// gravity when the panels were attached. The sum runs in panel order (a replay of a coupled run
// sums as the coupled DEM did). Units: N, N m per thickness. Stability: none of its own (a
// force; the added-mass ratio of a coupled run is the coupler's concern).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "model.hpp"

namespace dem {

struct Panel {
  double x, y, nx, ny, length;  // m, m, -, -, m
};

/// A polygon's edges cut into panels, in the order of the edges listed and along each edge from
/// its first vertex: edge k runs from vertex k to vertex k + 1 (the last to the first). The
/// polygon is counter-clockwise, so the outward normal of the edge e is (e_y, -e_x) / |e|. An
/// edge more horizontal than vertical is cut into max(1, round(|e| / dx)) equal panels, any other
/// into max(1, round(|e| / dy)).
std::vector<Panel> cut_outline(const std::vector<double>& px, const std::vector<double>& py,
                               const std::vector<int>& edges, double dx, double dy);

/// The counter-clockwise outline of a rectangle starting at its top-left corner, so that edges
/// 0, 1, 2, 3 are the front (seaward, -x), the bottom, the back and the top.
void rectangle_outline(double x0, double y0, double B, double H, std::vector<double>& px, std::vector<double>& py);

/// What differs between the case's panels and a file's (count, order of normals, lengths, and
/// positions farther apart than `cell`), as lines "panel 3: ..."; empty when they match.
/// At most `max_lines` differences are listed, then how many more; `where` names the other side
/// ("the file", "the flume").
std::string panel_mismatch(const std::vector<Panel>& ours, const std::vector<Panel>& theirs, double cell,
                           std::size_t max_lines = 5, const char* where = "the file");

/// Panels attached to a body: offsets from its centre of gravity and normals, in the body frame.
struct PanelLoad {
  int body = -1;  // -1: no panel forcing
  std::vector<double> dx, dy, nx, ny, length;
  std::vector<double> pressure;  // Pa (gauge), one per panel; set before each step
  // The coupling's added-mass stabilisation: the body's added mass m_a (x, y, rotation; also in
  // Bodies::added_*) times the acceleration the flume's pressures reflect, a force beside them:
  // (m + m_a) a = F + m_a a_lagged, consistent (a = a_lagged) when the motion is smooth.
  std::array<double, 3> added{0, 0, 0}, lagged_accel{0, 0, 0};

  bool active() const { return body >= 0; }
  std::size_t size() const { return length.size(); }
};

/// Attach `panels` (world coordinates at the body's present pose) to body `body`.
PanelLoad attach_panels(const Bodies& b, int body, const std::vector<Panel>& panels);

/// Still water on the panels: p = rho_g (level - y) at each panel's centre below the level, 0 above,
/// where the body is now (Pa; rho_g = rho_w |g|). The pressures stay until set again.
void still_water_pressure(PanelLoad& load, const Bodies& b, double level, double rho_g);

/// Force and moment of the panel pressures on the body at its current pose.
void panel_force(const PanelLoad& load, const Bodies& b, double thickness, double& Fx, double& Fy, double& M);

/// Add the panel force to the body's accumulators and to its recorded external force.
void add_panel_forcing(const PanelLoad& load, Bodies& b, double thickness);

}  // namespace dem
