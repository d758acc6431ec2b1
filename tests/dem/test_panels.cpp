// The caisson's panels (dem/panels.hpp): the outline cut as the flume cuts its faces, the force
// and moment of panel pressures at the body's current pose (the panels move with the body), and
// the mismatch report that a replay refuses a file with.
#include <gtest/gtest.h>

#include <cmath>

#include "panels.hpp"
#include "scenes.hpp"

namespace dem {
namespace {

std::vector<Panel> caisson_panels(const std::vector<int>& edges = {0, 1, 2}) {
  std::vector<double> px, py;
  rectangle_outline(34.8, 0.4, 0.4, 0.4, px, py);
  return cut_outline(px, py, edges, 0.02, 0.02);
}

TEST(Panels, RectangleIsCutIntoCellFacesInOrder) {
  const std::vector<Panel> p = caisson_panels();
  ASSERT_EQ(p.size(), 60u);  // 20 front (top to bottom), 20 bottom (front to back), 20 back (bottom to top)
  EXPECT_NEAR(p[0].x, 34.8, 1e-14);
  EXPECT_NEAR(p[0].y, 0.79, 1e-14);
  EXPECT_EQ(p[0].nx, -1.0);
  EXPECT_EQ(p[0].ny, 0.0);
  EXPECT_NEAR(p[20].x, 34.81, 1e-14);
  EXPECT_NEAR(p[20].y, 0.4, 1e-14);
  EXPECT_EQ(p[20].ny, -1.0);
  EXPECT_NEAR(p[59].x, 35.2, 1e-14);
  EXPECT_NEAR(p[59].y, 0.79, 1e-14);
  EXPECT_EQ(p[59].nx, 1.0);
  double total = 0;
  for (const Panel& q : p) total += q.length;
  EXPECT_NEAR(total, 1.2, 1e-14);
  EXPECT_EQ(caisson_panels({0, 1, 2, 3}).size(), 80u);
}

/// A caisson body of 280 kg with its centre of gravity at the rectangle's centre.
Scene caisson_scene() {
  Scene s = two_material_scene(table1_rubble_caisson(), 2e-5, 0.0, -9.81);
  add_rectangle_body(s, "caisson", 34.8, 0.4, 0.4, 0.4, 0.02, 0, 280.0, 35.0, 0.6, 280.0 * 0.32 / 12);
  return s;
}

// A uniform pressure p on every face of a closed outline gives no force and no moment (the
// panels tile it: sum n l = 0, sum r x n l = 0), at any pose.
TEST(Panels, UniformPressureOnAClosedOutlineIsNoForce) {
  Scene s = caisson_scene();
  PanelLoad L = attach_panels(s.bodies, 0, caisson_panels({0, 1, 2, 3}));
  L.pressure.assign(L.size(), 5000.0);
  s.bodies.theta[0] = 0.3, s.bodies.x[0] += 0.1;
  double Fx, Fy, M;
  panel_force(L, s.bodies, 1.0, Fx, Fy, M);
  EXPECT_NEAR(Fx, 0.0, 1e-10);
  EXPECT_NEAR(Fy, 0.0, 1e-10);
  EXPECT_NEAR(M, 0.0, 1e-10);
}

// The same pressures on a body turned by theta and moved give the force turned by theta and
// the same moment: the panels move with the body. At theta = 0, front pressure p over 0.4 m
// pushes +x with 0.4 p t; the force at the face's middle (level with the centre) has no moment.
TEST(Panels, ForceTurnsWithTheBody) {
  Scene s = caisson_scene();
  PanelLoad L = attach_panels(s.bodies, 0, caisson_panels());
  for (std::size_t i = 0; i < L.size(); ++i) L.pressure[i] = 1000.0 + 37.0 * double(i);
  double Fx0, Fy0, M0, Fx, Fy, M;
  panel_force(L, s.bodies, 0.5, Fx0, Fy0, M0);
  const double th = 0.05;
  s.bodies.theta[0] = th, s.bodies.x[0] -= 0.003, s.bodies.y[0] -= 0.001;
  panel_force(L, s.bodies, 0.5, Fx, Fy, M);
  EXPECT_NEAR(Fx, std::cos(th) * Fx0 - std::sin(th) * Fy0, 1e-10);
  EXPECT_NEAR(Fy, std::sin(th) * Fx0 + std::cos(th) * Fy0, 1e-10);
  EXPECT_NEAR(M, M0, 1e-10);
  std::fill(L.pressure.begin(), L.pressure.end(), 0.0);
  for (std::size_t i = 0; i < 20; ++i) L.pressure[i] = 2500.0;
  s.bodies.theta[0] = 0;
  panel_force(L, s.bodies, 1.0, Fx, Fy, M);
  EXPECT_NEAR(Fx, 1000.0, 1e-10);
  EXPECT_NEAR(Fy, 0.0, 1e-12);
  EXPECT_NEAR(M, 0.0, 1e-10);
}

TEST(Panels, MismatchSaysWhatDiffers) {
  const std::vector<Panel> ours = caisson_panels();
  EXPECT_EQ(panel_mismatch(ours, ours, 0.02), "");
  std::vector<Panel> moved = ours;
  for (Panel& p : moved) p.x += 0.009;  // within a cell: the flume rounds the caisson to cell faces
  EXPECT_EQ(panel_mismatch(ours, moved, 0.02), "");
  EXPECT_EQ(panel_mismatch(ours, caisson_panels({0, 1, 2, 3}), 0.02), "the file has 80 panels, the case's caisson 60");
  std::vector<Panel> swapped = caisson_panels({1, 0, 2});
  EXPECT_NE(panel_mismatch(ours, swapped, 0.02).find("panel 0: normal (0, -1) in the file, (-1, 0) from the case"),
            std::string::npos);
  std::vector<Panel> far = ours;
  far[7].y += 0.05;
  EXPECT_NE(panel_mismatch(ours, far, 0.02).find("panel 7: at (34.8, 0.7) in the file, (34.8, 0.65) from the case"),
            std::string::npos)
      << panel_mismatch(ours, far, 0.02);
  std::vector<Panel> longer = ours;
  for (Panel& p : longer) p.length *= 1.01;
  EXPECT_NE(panel_mismatch(ours, longer, 0.02).find("; and 55 more"), std::string::npos);
}

}  // namespace
}  // namespace dem
