// The flume a case file describes: cosim::Case -> flume::Config (keys in flume/schema.cpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cosim/case.hpp"
#include "cosim/columns.hpp"
#include "flume.hpp"
#include "flume/waves/dispersion.hpp"
#include "flume/waves/time_series.hpp"
#include "run.hpp"

namespace flume {

namespace {

std::vector<Block> blocks(const cosim::Case& c, const std::string& key) {
  std::vector<Block> out;
  for (const auto& r : c.table(key)) {
    if (r.size() == 4 && !(r[3] > 0))
      c.fail(key, fmt::format("block {}: a graded block [x0, x1, dx0, dx1] needs dx1 > 0", out.size()));
    out.push_back({r[0], r[1], r[2], r.size() == 4 ? r[3] : 0.0});
  }
  if (out.empty()) c.fail(key, "needs at least one block [x0, x1, dx] or [x0, x1, dx0, dx1]");
  return out;
}

/// The domain's extent along one axis, for messages: "x = 0 to 0.9344 m (flume.grid.x)".
struct Extent {
  double lo, hi;
  const char* axis;
  const char* key;
  bool holds(double v) const {
    const double tol = 1e-9 * std::max({1.0, std::abs(lo), std::abs(hi)});
    return v >= lo - tol && v <= hi + tol;
  }
  std::string text() const { return fmt::format("{} = {:g} to {:g} m ({})", axis, lo, hi, key); }
};

/// A solid polygon the cut-cell code can take: at least three distinct vertices (a last vertex
/// repeating the first is dropped), a non-zero area, no two edges crossing or touching except
/// neighbours at their shared vertex, and some part inside the domain.
Polygon obstacle_polygon(const cosim::Case& o, const Extent& ex, const Extent& ey) {
  Polygon p;
  for (const auto& r : o.table("polygon")) p.push_back({r[0], r[1]});
  if (p.size() > 3 && p.front() == p.back()) p.pop_back();
  if (p.size() < 3) o.fail("polygon", fmt::format("{} vertices: a polygon needs at least three", p.size()));
  const std::size_t n = p.size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      if (p[a] == p[b])
        o.fail("polygon", fmt::format("vertices {} and {} are the same point ({:g}, {:g}): give each vertex once",
                                      a + 1, b + 1, p[a][0], p[a][1]));
  double area = 0, xmin = p[0][0], xmax = p[0][0], ymin = p[0][1], ymax = p[0][1];
  for (std::size_t a = 0; a < n; ++a) {
    const auto &u = p[a], &v = p[(a + 1) % n];
    area += u[0] * v[1] - v[0] * u[1];
    xmin = std::min(xmin, u[0]), xmax = std::max(xmax, u[0]), ymin = std::min(ymin, u[1]), ymax = std::max(ymax, u[1]);
  }
  // Edges a (p_a -> p_a+1) and b cross or touch: orientation tests, exact for touching vertices.
  auto orient = [](const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c) {
    const double d = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    return (d > 0) - (d < 0);
  };
  auto on = [](const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c) {
    return std::min(a[0], b[0]) <= c[0] && c[0] <= std::max(a[0], b[0]) && std::min(a[1], b[1]) <= c[1] &&
           c[1] <= std::max(a[1], b[1]);
  };
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      if (b == a + 1 || (a == 0 && b == n - 1)) continue;  // neighbours share a vertex
      const auto &p1 = p[a], &p2 = p[(a + 1) % n], &q1 = p[b], &q2 = p[(b + 1) % n];
      const int o1 = orient(p1, p2, q1), o2 = orient(p1, p2, q2), o3 = orient(q1, q2, p1), o4 = orient(q1, q2, p2);
      const bool meet = (o1 != o2 && o3 != o4) || (o1 == 0 && on(p1, p2, q1)) || (o2 == 0 && on(p1, p2, q2)) ||
                        (o3 == 0 && on(q1, q2, p1)) || (o4 == 0 && on(q1, q2, p2));
      if (meet)
        o.fail("polygon",
               fmt::format("edges {}-{} and {}-{} cross: the polygon intersects itself (list the vertices in order "
                           "around its outline)",
                           a + 1, (a + 1) % n + 1, b + 1, (b + 1) % n + 1));
    }
  const double scale = std::max(xmax - xmin, ymax - ymin);
  if (!(std::abs(0.5 * area) > 1e-12 * scale * scale)) o.fail("polygon", "zero area: the vertices lie on one line");
  if (xmax < ex.lo || xmin > ex.hi || ymax < ey.lo || ymin > ey.hi)
    o.fail("polygon", fmt::format("lies wholly outside the domain, {} and {}", ex.text(), ey.text()));
  return p;
}

/// Point (x, y) strictly inside polygon p (crossing number).
bool inside(const Polygon& p, double x, double y) {
  bool in = false;
  for (std::size_t a = 0, b = p.size() - 1; a < p.size(); b = a++) {
    const auto &u = p[a], &v = p[b];
    if ((u[1] > y) != (v[1] > y) && x < u[0] + (y - u[1]) * (v[0] - u[0]) / (v[1] - u[1])) in = !in;
  }
  return in;
}

/// The bed's y at x: the profile, held level beyond its ends; the bottom of the grid without one.
double bed_height(const Config& cfg, double x, double bottom) {
  const auto& bx = cfg.bed_x;
  const auto& by = cfg.bed_y;
  if (bx.empty()) return bottom;
  if (x <= bx.front()) return by.front();
  if (x >= bx.back()) return by.back();
  const std::size_t k = std::size_t(std::upper_bound(bx.begin(), bx.end(), x) - bx.begin());
  const double w = (x - bx[k - 1]) / (bx[k] - bx[k - 1]);
  return by[k - 1] + w * (by[k] - by[k - 1]);
}

BoundaryKind boundary_kind(const std::string& s) {
  if (s == "free-slip") return BoundaryKind::FreeSlip;
  if (s == "open") return BoundaryKind::Open;
  if (s == "generating") return BoundaryKind::Generating;
  if (s == "piston") return BoundaryKind::Piston;
  if (s == "radiating") return BoundaryKind::Radiating;
  return BoundaryKind::NoSlip;
}

}  // namespace

Config config_from_case(const cosim::Case& c) {
  Config cfg;
  cfg.grid.x = blocks(c, "flume.grid.x");
  cfg.grid.y = blocks(c, "flume.grid.y");
  cfg.grid.refine = int(c.integer("flume.grid.refine"));
  cfg.grid.max_ratio = c.real("flume.grid.max_ratio");
  for (const char* key : {"flume.grid.x", "flume.grid.y"}) {
    try {
      axis_faces(std::string(key) == "flume.grid.x" ? cfg.grid.x : cfg.grid.y, cfg.grid.refine, cfg.grid.max_ratio);
    } catch (const std::invalid_argument& e) {
      c.fail(key, e.what());
    }
  }
  const Extent ex{cfg.grid.x.front().x0, cfg.grid.x.back().x1, "x", "flume.grid.x"};
  const Extent ey{cfg.grid.y.front().x0, cfg.grid.y.back().x1, "y", "flume.grid.y"};
  Numerics& n = cfg.numerics;
  n.cfl = c.real("flume.time.cfl");
  n.cfl_air = c.real("flume.time.cfl_air") > 0 ? c.real("flume.time.cfl_air") : n.cfl;
  n.dt_initial = c.real("flume.time.dt_initial");
  n.dt_max = c.real("flume.time.dt_max");
  n.dt_growth = c.real("flume.time.dt_growth");
  n.dt_hold = c.real("flume.time.dt_hold");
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
  cfg.right_absorber_tuned = c.text("flume.boundary.right_absorber") == "tuned";
  if (c.has("flume.initial")) {
    cfg.water_init.has_level = true;
    cfg.water_init.level = c.real("flume.initial.level");
    if (!ey.holds(cfg.water_init.level))
      c.fail("flume.initial.level", "outside the domain, " + ey.text() + ": no water, or a tank full of it");
    cfg.water_init.amplitude = c.real("flume.initial.amplitude");
    cfg.water_init.wavelength = c.real("flume.initial.wavelength");
    cfg.water_init.x_crest = c.real("flume.initial.x_crest");
  }
  for (std::size_t k = 0; k < c.count("flume.initial_box"); ++k) {
    const cosim::Case b = c.item("flume.initial_box", k);
    const std::array<double, 4> box{b.real("x0"), b.real("x1"), b.real("y0"), b.real("y1")};
    if (!(box[1] > box[0])) b.fail("x1", "a box needs x1 > x0");
    if (!(box[3] > box[2])) b.fail("y1", "a box needs y1 > y0");
    const char* names[4] = {"x0", "x1", "y0", "y1"};
    for (int e = 0; e < 4; ++e)
      if (!(e < 2 ? ex : ey).holds(box[e]))
        b.fail(names[e], "the box reaches beyond the domain, " + (e < 2 ? ex : ey).text());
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
    cfg.obstacles.push_back(obstacle_polygon(c.item("flume.obstacle", k), ex, ey));
  }
  for (std::size_t k = 0; k < c.count("flume.porous"); ++k) {
    const cosim::Case z = c.item("flume.porous", k);
    PorousZone pz;
    pz.polygon = obstacle_polygon(z, ex, ey);
    pz.porosity = z.real("porosity");
    pz.diameter = z.real("diameter");
    pz.inertia = z.real("inertia");
    pz.law = z.text("law");
    pz.alpha = z.real("alpha");
    pz.beta = z.real("beta");
    pz.kc = z.real("kc");
    if (pz.law == "engelund" && z.given("kc"))
      z.fail("kc", "the Keulegan-Carpenter term is van Gent's (law = \"van-gent\"); engelund has none");
    cfg.porous.push_back(pz);
  }
  if (c.has("flume.caisson")) {
    const cosim::Case k = c.section("flume.caisson");
    CaissonSpec& cs = cfg.caisson;
    cs.present = true;
    cs.polygon = obstacle_polygon(k, ex, ey);
    if (k.has("cog")) {
      const auto& g = k.reals("cog");
      if (g.size() != 2) k.fail("cog", "give [x, y]");
      cs.has_cog = true;
      cs.cog = {g[0], g[1]};
    }
    cs.motion = k.text("motion");
    cs.u_max = k.real("u_max");
    cs.v_max = k.real("v_max");
    cs.max_displacement = k.real("max_displacement");
    cs.stop_on_displacement = k.flag("stop_on_displacement");
    cs.recut = k.flag("recut");
    if (cs.motion == "sine") {
      if (!k.has("period")) k.fail("motion", "a sine motion needs flume.caisson.period");
      cs.period = k.real("period");
      if (cs.u_max == 0 && cs.v_max == 0) k.fail("u_max", "a sine motion needs u_max or v_max (m/s)");
    } else {
      for (const char* key : {"u_max", "v_max", "period"})
        if (k.given(key)) k.fail(key, fmt::format("used by motion = \"sine\" only (motion is \"{}\")", cs.motion));
    }
    if ((cs.motion == "series") != k.has("file"))
      k.fail(cs.motion == "series" ? "motion" : "file",
             cs.motion == "series" ? "a series motion needs flume.caisson.file (rows t,u,v,omega)"
                                   : "a file is the input of motion = \"series\"");
    if (cs.motion == "series") {
      std::vector<std::vector<double>> rows;
      try {
        rows = cosim::read_columns(k.path_of("file"), "t,u,v,omega", 4);
      } catch (const std::invalid_argument& e) {
        k.fail("file", e.what());
      }
      if (rows.empty()) k.fail("file", k.path_of("file") + ": no rows t,u,v,omega");
      for (std::size_t r = 0; r < rows.size(); ++r) {
        if (r > 0 && !(rows[r][0] > rows[r - 1][0]))
          k.fail("file", fmt::format("{}: row {}: t = {:g} s does not follow {:g} s: times must increase",
                                     k.path_of("file"), r + 1, rows[r][0], rows[r - 1][0]));
        cs.series_t.push_back(rows[r][0]);
        cs.series_u.push_back(rows[r][1]);
        cs.series_v.push_back(rows[r][2]);
        cs.series_omega.push_back(rows[r][3]);
      }
    }
  }
  // A gauge measures open water at the still level: not inside a structure, not in the bed. Without
  // a still level (flume.still_level or flume.initial.level: a dam break's boxes of water) there is
  // none to look at, and the gauges measure from y = 0.
  const bool has_still = c.has("flume.still_level") || cfg.water_init.has_level;
  const double still = c.has("flume.still_level") ? c.real("flume.still_level")
                       : cfg.water_init.has_level ? cfg.water_init.level
                                                  : 0.0;
  for (std::size_t k = 0; k < c.count("flume.probe"); ++k) {
    const cosim::Case p = c.item("flume.probe", k);
    const double x = p.real("x");
    if (!ex.holds(x)) p.fail("x", "the gauge is outside the domain, " + ex.text());
    if (!has_still) continue;
    for (std::size_t o = 0; o < cfg.obstacles.size(); ++o)
      if (inside(cfg.obstacles[o], x, still))
        p.fail("x", fmt::format("the gauge is inside the structure flume.obstacle[{}] ({}) at the still level "
                                "y = {:g} m: no water to measure there; place it in open water",
                                o, c.where(fmt::format("flume.obstacle[{}].polygon", o)), still));
    if (cfg.caisson.present && inside(cfg.caisson.polygon, x, still))
      p.fail("x", fmt::format("the gauge is inside the caisson ({}) at the still level y = {:g} m: no water to "
                              "measure there; place it in open water",
                              c.where("flume.caisson.polygon"), still));
    const double bed = bed_height(cfg, x, ey.lo);
    if (!cfg.bed_x.empty() && bed > still + 1e-9 * std::max(1.0, std::abs(still)))
      p.fail("x", fmt::format("the gauge is in the bed: the bed is at y = {:g} m there, above the still level "
                              "y = {:g} m (flume.bed): no water to measure; place it in open water",
                              bed, still));
  }
  const bool wave_side = cfg.boundary[kLeft] == BoundaryKind::Generating || cfg.boundary[kLeft] == BoundaryKind::Piston;
  const bool source = c.has("flume.wave") && c.has("flume.wave.source_x");
  if (wave_side || source) {
    if (!c.has("flume.wave")) c.fail("flume.boundary.left", "a wave-making side needs a [flume.wave] table");
    WaveMakerSpec& w = cfg.wave;
    cfg.has_wave = true;
    w.theory = c.text("flume.wave.theory");
    if (source) {
      if (wave_side)
        c.fail("flume.wave.source_x", "the wave is made by the left side already (flume.boundary.left = \"" +
                                          c.text("flume.boundary.left") + "\"): make the left side a wall");
      const std::string& th = w.theory;
      if (th == "solitary" || th == "solitary-boussinesq" || th == "jonswap" || th == "bretschneider-mitsuyasu" ||
          th == "series")
        c.fail("flume.wave.source_x",
               "an internal source makes periodic waves only (theory \"" + th + "\" is a generating side's)");
      w.internal_source = true;
      w.source_x = c.real("flume.wave.source_x");
      if (!ex.holds(w.source_x)) c.fail("flume.wave.source_x", "the source is outside the domain, " + ex.text());
    }
    const bool solitary = w.theory == "solitary" || w.theory == "solitary-boussinesq";
    const bool series = w.theory == "series", piston = cfg.boundary[kLeft] == BoundaryKind::Piston;
    const bool spectrum = w.theory == "jonswap" || w.theory == "bretschneider-mitsuyasu";
    if (piston && (solitary || series || spectrum))
      c.fail("flume.wave.theory", "a piston makes regular waves only: use flume.boundary.left = \"generating\"");
    w.depth = c.real("flume.wave.depth");
    if (solitary && c.given("flume.wave.ramp_periods"))
      c.fail("flume.wave.ramp_periods", "a solitary wave is not ramped: it starts outside the flume and runs in");
    if ((!series && !(piston && c.has("flume.wave.stroke"))) || c.has("flume.wave.height")) {
      if (!c.has("flume.wave.height"))
        c.fail("flume.wave", fmt::format("flume.wave.height is required for theory \"{}\" ({})", w.theory,
                                         w.theory == "jonswap"                   ? "Hm0 = 4 sqrt(m0), m"
                                         : w.theory == "bretschneider-mitsuyasu" ? "H1/3, m"
                                                                                 : "H, m"));
      if (series) c.fail("flume.wave.height", "not used by a series (its height is the record's)");
      w.height = c.real("flume.wave.height");
    }
    if (solitary || series) {
      if (c.has("flume.wave.period"))
        c.fail("flume.wave.period", fmt::format("not used by theory \"{}\" (a {} has no period): leave it out",
                                                w.theory, solitary ? "solitary wave" : "record"));
    } else {
      if (!c.has("flume.wave.period"))
        c.fail("flume.wave", fmt::format("flume.wave.period is required for theory \"{}\" ({}, s, > 0)", w.theory,
                                         w.theory == "jonswap"                   ? "the peak period Tp"
                                         : w.theory == "bretschneider-mitsuyasu" ? "the significant period T1/3"
                                                                                 : "the wave period T"));
      w.period = c.real("flume.wave.period");
    }
    if (solitary && !(w.height < 0.78 * w.depth))
      c.fail("flume.wave.height", fmt::format("a solitary wave breaks above 0.78 h = {:g} m (McCowan): allowed (0, "
                                              "{:g}) m",
                                              0.78 * w.depth, 0.78 * w.depth));
    for (const char* key : {"flume.wave.gamma", "flume.wave.components", "flume.wave.repeat_period", "flume.wave.seed"})
      if (c.given(key) && !spectrum)
        c.fail(key, fmt::format("used by theory \"jonswap\" or \"bretschneider-mitsuyasu\", not \"{}\"", w.theory));
    if (c.given("flume.wave.gamma") && w.theory != "jonswap")
      c.fail("flume.wave.gamma", "a JONSWAP spectrum's (theory \"jonswap\")");
    w.gamma = c.real("flume.wave.gamma");
    w.components = int(c.integer("flume.wave.components"));
    w.seed = c.integer("flume.wave.seed");
    if (c.has("flume.wave.repeat_period")) {
      if (c.given("flume.wave.components"))
        c.fail("flume.wave.repeat_period", "give flume.wave.components or flume.wave.repeat_period, not both");
      w.repeat_period = c.real("flume.wave.repeat_period");
      const double n = std::ceil(
          3.5 / (spectrum && w.theory == "bretschneider-mitsuyasu" ? 1.0496 * w.period : w.period) * w.repeat_period);
      if (n > 2048)
        c.fail("flume.wave.repeat_period",
               fmt::format("needs {:.0f} components (3.5 f_p T_R), more than 2048: allowed up to {:.5g} s", n,
                           w.repeat_period * 2048 / n));
    }
    if (series != c.has("flume.wave.file"))
      c.fail(series ? "flume.wave" : "flume.wave.file",
             series ? "theory \"series\" needs flume.wave.file (a t,eta file)" : "a file is theory \"series\"'s input");
    if (series) {
      w.file = c.path_of("flume.wave.file");
      try {
        const waves::ElevationRecord r = waves::read_elevation_csv(w.file);
        w.series_t0 = r.start_time, w.series_dt = r.time_step, w.series_eta = r.eta;
        const waves::RecordedSea sea(r, w.depth, waves::RecordedSeaOptions{INFINITY, 0, -cfg.gravity[1]});
        w.height = sea.height();
      } catch (const waves::WaveInputError& e) {
        c.fail("flume.wave.file", e.what());
      } catch (const std::invalid_argument& e) {
        c.fail("flume.wave.file", e.what());
      }
    }
    w.ramp_periods = c.real("flume.wave.ramp_periods");
    w.modes = int(c.integer("flume.wave.modes"));
    w.absorption = c.text("flume.wave.absorption");
    if (c.has("flume.wave.stroke")) {
      if (cfg.boundary[kLeft] != BoundaryKind::Piston) c.fail("flume.wave.stroke", "a stroke is a piston's");
      w.stroke = c.real("flume.wave.stroke");
    }
    if (cfg.boundary[kTop] != BoundaryKind::Open)
      c.fail("flume.boundary.top", "a generating side needs an open top: the water it pushes in displaces air");
    // the still level the wave is made on must be the water's at rest
    const double bed = bed_height(cfg, w.internal_source ? w.source_x : cfg.grid.x.front().x0);
    if (!cfg.water_init.has_level || std::abs(cfg.water_init.level - (bed + w.depth)) > 1e-9 * (1 + w.depth))
      c.fail("flume.wave.depth", "the still level bed + depth = " + std::to_string(bed + w.depth) +
                                     " m must be flume.initial.level (the water at rest)");
  } else if (c.has("flume.wave")) {
    c.fail("flume.wave",
           "a [flume.wave] table needs flume.boundary.left = \"generating\" or \"piston\", or flume.wave.source_x");
  }
  for (std::size_t k = 0; k < c.count("flume.damping"); ++k) {
    const cosim::Case d = c.item("flume.damping", k);
    const bool by_x0 = d.has("x0"), by_length = d.has("wavelengths");
    if (by_x0 == by_length) d.fail("x1", "a damping zone needs its start: x0 or wavelengths, one of them");
    const double x1 = d.real("x1");
    double x0 = by_x0 ? d.real("x0") : 0.0;
    if (by_length) {
      if (!cfg.has_wave || !(cfg.wave.period > 0))
        d.fail("wavelengths", "a length in wavelengths needs the period of a [flume.wave] table");
      const double h = cfg.water_init.level - bed_height(cfg, x1);
      if (!(h > 0)) d.fail("wavelengths", fmt::format("no water at x1 = {:g} m to take a wavelength at", x1));
      const double L = 2 * M_PI / waves::wavenumber(2 * M_PI / cfg.wave.period, h, std::abs(cfg.gravity[1]));
      const double n = d.real("wavelengths"), mid = 0.5 * (ex.lo + ex.hi);
      x0 = x1 > mid ? x1 - n * L : x1 + n * L;
    }
    const DampingZone z{x0, x1, d.real("strength")};
    if (z.x1 == z.x0) d.fail("x1", "a damping zone needs x1 != x0 (x1 < x0: a zone rising towards the left)");
    if (!ex.holds(z.x0) || !ex.holds(z.x1)) d.fail("x1", "the zone reaches beyond the domain, " + ex.text());
    cfg.damping.push_back(z);
  }
  return cfg;
}

}  // namespace flume
