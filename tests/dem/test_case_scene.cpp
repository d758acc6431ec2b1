// Case file -> Scene: Table 1 defaults by material kind, overrides and `stiffen`, bodies and
// their force histories (table or CSV), and input errors that name the key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "case_scene.hpp"
#include "cosim/errors.hpp"

namespace dem {
namespace {

const char* kBase = R"(
[run]
end_time = 0.1
[dem]
[[dem.material]]
name = "stone"
[[dem.material]]
name = "block"
kind = "caisson"
[[dem.material]]
name = "bed"
kind = "wall"
[[dem.wall]]
points = [0.0, 0.0, 1.0, 0.0, 2.0, 0.5]
material = "bed"
[[dem.disc]]
x = 0.5
y = 0.1
diameter = 0.03
material = "stone"
)";

CaseScene load(const std::string& extra, const std::vector<std::string>& sets = {}) {
  return scene_from_case(cosim::load_case_text(std::string(kBase) + extra, "test.toml", sets));
}

TEST(CaseScene, SuperquadricStonesFromTheCase) {
  // [[dem.superquadric]]: shape, angle, material, velocity; mass from the exact area (REFERENCES
  // 6.4, n = 4: A = 3.708149 a b); a disc-only case has no superquadric data at all.
  const CaseScene cs = load(R"(
[[dem.superquadric]]
x = 0.2
y = 0.3
theta = 0.5
a = 0.02
b = 0.01
material = "stone"
velocity = [0.1, 0.0, 2.0]
)");
  const Particles& p = cs.scene.particles;
  ASSERT_EQ(p.shapes.size(), 1u);
  const std::size_t i = std::size_t(p.shapes.particle[0]);
  EXPECT_EQ(p.shapes.a[0], 0.02);
  EXPECT_EQ(p.shapes.b[0], 0.01);
  EXPECT_EQ(p.shapes.n[0], 4.0);
  EXPECT_EQ(p.theta[i], 0.5);
  EXPECT_EQ(p.vx[i], 0.1);
  EXPECT_EQ(p.omega[i], 2.0);
  EXPECT_NEAR(p.mass[i], 2650.0 * 3.708149 * 0.02 * 0.01, 2650.0 * 1e-6 * 0.02 * 0.01);
  EXPECT_EQ(p.shapes.of_particle.size(), p.size());
  EXPECT_TRUE(load("").scene.particles.shapes.of_particle.empty());
}

TEST(CaseScene, PairsDefaultToTable1ByKind) {
  const CaseScene cs = load("");
  const Scene& s = cs.scene;
  const int stone = s.material_index("stone"), block = s.material_index("block"), bed = s.material_index("bed");
  EXPECT_EQ(s.laws(stone, stone).k_n, 6.2e3);  // rubble-rubble
  EXPECT_EQ(s.laws(stone, stone).c_s, 55);
  EXPECT_EQ(s.laws(stone, block).k_n, 6.2e4);  // rubble-caisson
  EXPECT_EQ(s.laws(stone, bed).c_n, 281);      // rubble-wall defaults to rubble-caisson
  EXPECT_EQ(s.laws(block, bed).k_s, 2.4e4);    // caisson-wall too
  EXPECT_EQ(s.laws(stone, bed).divider, Divider::Paper);
  EXPECT_EQ(s.walls.size(), 2u);  // a polyline of three vertices
  EXPECT_NEAR(s.particles.mass[0], 2650 * M_PI * 0.015 * 0.015, 1e-12);
}

TEST(CaseScene, PairOverridesAndStiffen) {
  const CaseScene cs = load(R"(
[[dem.pair]]
a = "bed"
b = "stone"
k_n = 1.0e4
stiffen = 100.0
divider = "clamp"
)");
  const Scene& s = cs.scene;
  const PairLaw& L = s.laws(s.material_index("stone"), s.material_index("bed"));
  EXPECT_NEAR(L.k_n, 1.0e6, 1e-6);  // given, then x100
  EXPECT_NEAR(L.c_n, 2810, 1e-9);   // Table 1 rubble-caisson 281, x10
  EXPECT_NEAR(L.k_s, 2.4e6, 1e-6);
  EXPECT_EQ(L.divider, Divider::Clamp);
}

TEST(CaseScene, RectangleBodyAndForceFileEqualsTable) {
  const std::string body = R"(
[[dem.body]]
role = "caisson"
material = "block"
x0 = 0.2
y0 = 0.0
width = 0.4
height = 0.4
mass = 280.0
)";
  const CaseScene a = load(body + "force_history = [[0.0, 0.0, 0.0, 0.0], [1.0, 100.0, -50.0, 5.0]]\n");
  const auto csv = std::filesystem::temp_directory_path() / "dem_force_test.csv";
  std::ofstream(csv) << "# a ramp\nt,Fx,Fy,M\n0.0,0,0,0\n1.0,100,-50,5\n";
  const CaseScene b = load(body + "force_file = \"" + csv.string() + "\"\n");
  ASSERT_EQ(a.caisson, 0);
  const Bodies& B = a.scene.bodies;
  EXPECT_NEAR(B.x[0], 0.4, 1e-12);  // default centre of gravity: the rectangle's centre
  EXPECT_NEAR(B.inertia[0], 280.0 * 0.32 / 12, 1e-9);
  // members: bottom row at spacing d/2 (39 discs for 0.4 m of 0.02 m discs), outer edges on the outline
  int bottom = 0;
  double x_min = 1e9, x_max = -1e9;
  for (int m = B.first_member[0]; m < B.first_member[0] + B.member_count[0]; ++m) {
    const Particles& p = a.scene.particles;
    bottom += std::abs(p.y[m] - 0.01) < 1e-12;
    x_min = std::min(x_min, p.x[m] - p.radius[m]), x_max = std::max(x_max, p.x[m] + p.radius[m]);
  }
  EXPECT_EQ(bottom, 39);
  EXPECT_NEAR(x_min, 0.2, 1e-12);
  EXPECT_NEAR(x_max, 0.6, 1e-12);
  for (double t : {0.0, 0.25, 0.5, 1.0, 2.0}) {
    double fa[3], fb[3];
    a.scene.bodies.forcing[0].at(t, fa[0], fa[1], fa[2]);
    b.scene.bodies.forcing[0].at(t, fb[0], fb[1], fb[2]);
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(fa[k], fb[k]) << t;
  }
  double fx, fy, m;
  a.scene.bodies.forcing[0].at(0.25, fx, fy, m);
  EXPECT_DOUBLE_EQ(fx, 25.0);
  EXPECT_DOUBLE_EQ(fy, -12.5);
  a.scene.bodies.forcing[0].at(1.5, fx, fy, m);  // outside the table: zero
  EXPECT_DOUBLE_EQ(fx, 0.0);
  std::filesystem::remove(csv);
}

void expect_input_error(const std::string& extra, const std::vector<std::string>& sets, const std::string& words) {
  try {
    load(extra, sets);
    ADD_FAILURE() << "accepted: " << extra;
  } catch (const cosim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

// The rigid mound's defaults are the paper's mound (SEED-NOTES.md, "The paper's scene"): crest
// y 0.4 m from x 34.4 to 35.6 m, 1:3 slopes to the toes at 34.1 and 35.9 m on the bed at 0.3 m.
TEST(CaseScene, RigidMoundIsItsProfileAsWalls) {
  const CaseScene cs = load("", {"dem.mound.model=rigid", "dem.mound.material=bed"});
  const Scene& s = cs.scene;
  ASSERT_TRUE(cs.mound.has_value());
  EXPECT_NEAR(cs.mound->toe_x0(), 34.1, 1e-12);
  EXPECT_NEAR(cs.mound->toe_x1(), 35.9, 1e-12);
  ASSERT_EQ(s.walls.size(), 2u + 5u);  // the case's polyline, then the foundation
  const double x[] = {33.1, 34.1, 34.4, 35.6, 35.9, 36.9}, y[] = {0.3, 0.3, 0.4, 0.4, 0.3, 0.3};
  for (int k = 0; k < 5; ++k) {
    const Segment& w = s.walls[2 + k];
    EXPECT_NEAR(w.x0, x[k], 1e-12);
    EXPECT_NEAR(w.y0, y[k], 1e-12);
    EXPECT_NEAR(w.x1, x[k + 1], 1e-12);
    EXPECT_NEAR(w.y1, y[k + 1], 1e-12);
    EXPECT_EQ(w.material, s.material_index("bed"));
    EXPECT_EQ(w.shared_start, k > 0);  // one polyline: a corner belongs to one segment
  }
  // without the rigid model the profile adds nothing (the particle mound comes from its file)
  EXPECT_FALSE(load("").mound.has_value());
}

// The paper's case names its packed mound (dem.particles.file, 640 stones and the settled
// caisson); its rigid-mound variant replaces the stones with the foundation, so it reads none of
// them and starts the caisson as drawn (centre of gravity at the rectangle's centre, 35.0 / 0.6 m).
TEST(CaseScene, RigidVariantOfThePaperCaseReadsNoStones) {
  const std::string file = std::string(COSIM_SOURCE_DIR) + "/cases/takayama2004.toml";
  const CaseScene packed = scene_from_case(cosim::load_case(file, {}));
  EXPECT_EQ(packed.scene.restarted, 640u);  // the stones (the caisson comes from its [[dem.body]])
  const CaseScene rigid = scene_from_case(cosim::load_case(file, {"dem.mound.model=rigid"}));
  ASSERT_TRUE(rigid.mound.has_value());
  EXPECT_EQ(rigid.scene.restarted, 0u);
  ASSERT_GE(rigid.caisson, 0);
  EXPECT_EQ(rigid.scene.particles.size(), 95u);  // the caisson's members only
  EXPECT_NEAR(rigid.scene.bodies.x[std::size_t(rigid.caisson)], 35.0, 1e-12);
  EXPECT_NEAR(rigid.scene.bodies.y[std::size_t(rigid.caisson)], 0.6, 1e-12);
  bool noted = false;
  for (const std::string& n : rigid.notes) noted |= n.find("are not read") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(CaseScene, InputErrorsNameTheKey) {
  expect_input_error("", {"dem.disc[0].material=granite"}, "dem.disc[0].material");
  expect_input_error("[[dem.pair]]\na = \"stone\"\nb = \"bed\"\nnormal = \"hertz\"\n", {}, "not built yet");
  expect_input_error("", {"dem.mound.model=rigid", "dem.mound.material=bed", "dem.mound.crest_level=0.3"},
                     "dem.mound.crest_level = 0.3: must be above dem.mound.base_level = 0.3");
  expect_input_error(
      "[[dem.body]]\nmaterial = \"block\"\nmass = 1.0\nforce_history = [[1.0, 0, 0, 0], [0.5, 0, 0, 0]]\n", {},
      "force_history");
}

}  // namespace
}  // namespace dem
