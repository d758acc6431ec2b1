// The flume a case file describes: cosim::Case -> flume::Config (keys in flume/schema.cpp).
#include <stdexcept>

#include "cosim/case.hpp"
#include "flume.hpp"
#include "run.hpp"

namespace flume {

namespace {

std::vector<Block> blocks(const cosim::Case& c, const std::string& key) {
  std::vector<Block> out;
  for (const auto& r : c.table(key)) out.push_back({r[0], r[1], r[2]});
  if (out.empty()) c.fail(key, "needs at least one block [x0, x1, dx]");
  return out;
}

BoundaryKind boundary_kind(const std::string& s) {
  if (s == "free-slip") return BoundaryKind::FreeSlip;
  if (s == "open") return BoundaryKind::Open;
  return BoundaryKind::NoSlip;
}

}  // namespace

Config config_from_case(const cosim::Case& c) {
  Config cfg;
  cfg.grid.x = blocks(c, "flume.grid.x");
  cfg.grid.y = blocks(c, "flume.grid.y");
  cfg.grid.refine = int(c.integer("flume.grid.refine"));
  for (const char* key : {"flume.grid.x", "flume.grid.y"}) {
    try {
      axis_faces(std::string(key) == "flume.grid.x" ? cfg.grid.x : cfg.grid.y, cfg.grid.refine);
    } catch (const std::invalid_argument& e) {
      c.fail(key, e.what());
    }
  }
  Numerics& n = cfg.numerics;
  n.cfl = c.real("flume.time.cfl");
  n.dt_initial = c.real("flume.time.dt_initial");
  n.dt_max = c.real("flume.time.dt_max");
  n.dt_growth = c.real("flume.time.dt_growth");
  n.dt_fixed = c.real("flume.time.dt");
  n.dt_min = c.real("flume.time.dt_min");
  n.poisson_solver = c.text("flume.solver.poisson");
  n.poisson_tol = c.real("flume.solver.tolerance");
  n.poisson_max_iter = int(c.integer("flume.solver.max_iterations"));
  n.threads = int(c.integer("flume.solver.threads"));
  n.density_filter = c.flag("flume.solver.density_filter");
  cfg.water = {c.real("flume.water.density"), c.real("flume.water.viscosity")};
  cfg.air = {c.real("flume.air.density"), c.real("flume.air.viscosity")};
  if (cfg.air.rho >= cfg.water.rho) c.fail("flume.air.density", "must be below flume.water.density");
  cfg.gravity = {0.0, -c.real("flume.gravity")};
  cfg.boundary = {boundary_kind(c.text("flume.boundary.left")), boundary_kind(c.text("flume.boundary.right")),
                  boundary_kind(c.text("flume.boundary.bottom")), boundary_kind(c.text("flume.boundary.top"))};
  if (c.has("flume.initial")) {
    cfg.water_init.has_level = true;
    cfg.water_init.level = c.real("flume.initial.level");
    cfg.water_init.amplitude = c.real("flume.initial.amplitude");
    cfg.water_init.wavelength = c.real("flume.initial.wavelength");
    cfg.water_init.x_crest = c.real("flume.initial.x_crest");
  }
  for (std::size_t k = 0; k < c.count("flume.initial_box"); ++k) {
    const cosim::Case b = c.item("flume.initial_box", k);
    const std::array<double, 4> box{b.real("x0"), b.real("x1"), b.real("y0"), b.real("y1")};
    if (!(box[1] > box[0]) || !(box[3] > box[2])) b.fail("x1", "a box needs x1 > x0 and y1 > y0");
    cfg.water_init.boxes.push_back(box);
  }
  if (c.has("flume.bed")) {
    const auto& t = c.table("flume.bed");
    if (t.size() < 2) c.fail("flume.bed", "needs at least two points [x, y]");
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (k > 0 && !(t[k][0] > t[k - 1][0])) c.fail("flume.bed", "x must ascend");
      cfg.bed_x.push_back(t[k][0]);
      cfg.bed_y.push_back(t[k][1]);
    }
  }
  for (std::size_t k = 0; k < c.count("flume.obstacle"); ++k) {
    const cosim::Case o = c.item("flume.obstacle", k);
    Polygon p;
    for (const auto& r : o.table("polygon")) p.push_back({r[0], r[1]});
    if (p.size() < 3) o.fail("polygon", "needs at least three vertices");
    cfg.obstacles.push_back(p);
  }
  return cfg;
}

}  // namespace flume
