#include "case_scene.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "cosim/columns.hpp"
#include "cosim/errors.hpp"
#include "cosim/h5.hpp"
#include "model_wave.hpp"
#include "mound.hpp"
#include "scenes.hpp"
#include "superquadric.hpp"

namespace dem {

namespace {

std::uint8_t disc_flags(bool fixed, bool lock) {
  return static_cast<std::uint8_t>((fixed ? kFixed : 0) | (lock ? kLockRotation : 0));
}

int material_of(const cosim::Case& c, const Scene& s, const std::string& key) {
  const int m = s.material_index(c.text(key));
  if (m < 0) {
    std::string names;
    for (const Material& mat : s.materials) names += (names.empty() ? "" : ", ") + mat.name;
    c.fail(key, "unknown material (defined: " + names + ")");
  }
  return m;
}

void read_materials(const cosim::Case& c, Scene& s, std::vector<std::string>& kinds) {
  const std::size_t n = c.count("dem.material");
  if (n == 0) {
    s.add_material("rubble", 2650), kinds.push_back("rubble");
    s.add_material("caisson", 2100), kinds.push_back("caisson");
    s.add_material("wall", 2650), kinds.push_back("wall");
    return;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const cosim::Case m = c.item("dem.material", k);
    if (s.material_index(m.text("name")) >= 0) m.fail("name", "material defined twice");
    s.add_material(m.text("name"), m.real("density"));
    kinds.push_back(m.text("kind"));
  }
}

void read_pairs(const cosim::Case& c, Scene& s, const std::vector<std::string>& kinds) {
  const int nm = static_cast<int>(s.materials.size());
  s.laws.resize(nm);
  for (int a = 0; a < nm; ++a)
    for (int b = a; b < nm; ++b)
      s.laws.set(a, b, kinds[a] == "rubble" && kinds[b] == "rubble" ? table1_rubble_rubble() : table1_rubble_caisson());
  for (std::size_t k = 0; k < c.count("dem.pair"); ++k) {
    const cosim::Case p = c.item("dem.pair", k);
    const int a = material_of(p, s, "a"), b = material_of(p, s, "b");
    PairLaw law = s.laws(a, b);
    if (p.has("k_n")) law.k_n = p.real("k_n");
    if (p.has("k_s")) law.k_s = p.real("k_s");
    if (p.has("c_n")) law.c_n = p.real("c_n");
    if (p.has("c_s")) law.c_s = p.real("c_s");
    if (p.has("friction")) law.friction = p.real("friction");
    law = stiffened(law, p.real("stiffen"));
    if (p.text("normal") == "hertz") p.fail("normal", "the Hertz normal law is a slot, not built yet (use linear)");
    law.tangential = p.text("tangential") == "none" ? TangentialModel::None : TangentialModel::LinearSlider;
    law.divider = p.text("divider") == "clamp" ? Divider::Clamp : Divider::Paper;
    s.laws.set(a, b, law);
  }
}

void read_single_discs(const cosim::Case& c, Scene& s);
void read_single_superquadrics(const cosim::Case& c, Scene& s);

/// The rigid-mound variant replaces the stones: a dem.particles.file of the particle mound (a
/// `dem pack` file) is not read, and the caisson starts as the case draws it, on the crest.
bool skips_particle_file(const cosim::Case& c) { return c.text("dem.mound.model") == "rigid"; }

/// The free and fixed discs (not body members) of the last /particles snapshot of a dem.h5, with
/// their materials (by name) and, when the file has them, /restart velocities and flags.
/// Errors name the file; read_discs adds the key and the case line. Returns the scene's index of
/// each of the file's particles (-1 for body members: bodies come from [[dem.body]]).
std::vector<long> read_dem_h5(const std::string& file, Scene& s) {
  namespace h5 = cosim::h5;
  auto bad = [&](const std::string& what) { throw cosim::InputError(file + ": " + what); };
  std::vector<std::uint64_t> shape_dims, state_dims;
  const std::vector<double> shape = h5::read(file, "/particles/shape", &shape_dims);
  const std::vector<double> state = h5::read(file, "/particles/state", &state_dims);
  const std::vector<double> body = h5::read(file, "/particles/body", nullptr);
  const std::vector<double> mat = h5::read(file, "/particles/material", nullptr);
  std::vector<std::string> names;
  {
    std::stringstream ss(h5::read_attribute(file, "/particles", "materials"));
    for (std::string n; std::getline(ss, n, ',');) names.push_back(n);
  }
  if (shape_dims.size() != 2 || shape_dims[1] != 3) bad("/particles/shape is not (N, 3), as a dem.h5 writes it");
  if (state_dims.size() != 3 || state_dims[0] == 0 || state_dims[1] != shape_dims[0] || state_dims[2] != 3)
    bad("/particles/state is not (ns, N, 3) with ns >= 1 and N = /particles/shape rows");
  const std::size_t n = shape_dims[0], last = (state_dims[0] - 1) * n * 3;
  if (body.size() != n || mat.size() != n) bad("/particles/body and /particles/material need one value per disc");
  const bool restart = h5::exists(file, "/restart/velocity");
  const std::vector<double> vel = restart ? h5::read(file, "/restart/velocity", nullptr) : std::vector<double>{};
  const std::vector<double> flags = restart ? h5::read(file, "/restart/flags", nullptr) : std::vector<double>{};
  if (restart && (vel.size() != 3 * n || flags.size() != n))
    bad("/restart/velocity and /restart/flags are not (N, 3) and (N) with N = /particles/shape rows");
  std::vector<long> index(n, -1);  // file index -> index in the scene
  for (std::size_t i = 0; i < n; ++i) {
    if (body[i] >= 0) continue;  // bodies come from [[dem.body]]
    index[i] = static_cast<long>(s.particles.size());
    if (!(mat[i] >= 0 && mat[i] < static_cast<double>(names.size())))
      bad(fmt::format("disc {}: material index {} is not in the /particles attribute materials ({} names)", i, mat[i],
                      names.size()));
    const std::string& name = names[static_cast<std::size_t>(mat[i])];
    const int m = s.material_index(name);
    if (m < 0) bad("material '" + name + "' is not defined in [[dem.material]]");
    const double x = state[last + 3 * i], y = state[last + 3 * i + 1], d = 2 * shape[3 * i];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(state[last + 3 * i + 2]))
      bad(fmt::format("disc {}: its last position is not finite ({}, {})", i, x, y));
    const auto fl = restart ? static_cast<std::uint8_t>(flags[i]) : std::uint8_t{0};
    // a shape row (a, b, n) is a disc when it reads (r, r, 2), else a superquadric
    const double a = shape[3 * i], b = shape[3 * i + 1], n = shape[3 * i + 2];
    std::size_t k;
    if (a == b && n == 2.0) {
      if (!(d > 0) || !std::isfinite(d)) bad(fmt::format("disc {}: diameter {} (must be > 0)", i, d));
      k = s.add_disc(x, y, d, m, fl);
    } else {
      if (const std::string why = superquadric_shape_error(a, b, n); !why.empty())
        bad(fmt::format("particle {}: /particles/shape {}", i, why));
      k = s.add_superquadric(x, y, 0.0, a, b, n, m, fl);
    }
    s.particles.theta[k] = state[last + 3 * i + 2];
    if (restart && !(fl & kFixed)) {
      s.particles.vx[k] = vel[3 * i], s.particles.vy[k] = vel[3 * i + 1];
      if (!(fl & kLockRotation)) s.particles.omega[k] = vel[3 * i + 2];
    }
  }
  return index;
}

/// The bodies' poses and velocities of /restart/bodies (x, y, theta, vx, vy, omega per body) when
/// the file holds as many bodies as the case (a `dem pack` with its settled caisson): the case's
/// bodies move there rigidly, members and all. Returns the moves (old and new pose) per body.
struct BodyMove {
  double x0, y0, th0, x1, y1, th1;
};
/// The file's members of body k, in file order, take the scene's members of body k when their
/// counts agree (`index`, file -> scene, gets them), so their springs are restored too.
std::vector<BodyMove> restore_bodies(const std::string& file, Scene& s, std::vector<long>& index) {
  namespace h5 = cosim::h5;
  std::vector<BodyMove> moves;
  if (!h5::exists(file, "/restart/bodies")) return moves;
  const std::vector<double> rows = h5::read(file, "/restart/bodies", nullptr);
  Bodies& B = s.bodies;
  if (B.size() == 0 || rows.size() != 6 * B.size()) return moves;
  const std::vector<double> body = h5::read(file, "/particles/body", nullptr);
  for (std::size_t k = 0; k < B.size(); ++k) {
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < body.size() && i < index.size(); ++i)
      if (body[i] == double(k)) members.push_back(i);
    if (members.size() != std::size_t(B.member_count[k])) continue;
    for (std::size_t m = 0; m < members.size(); ++m) index[members[m]] = B.first_member[k] + long(m);
  }
  Particles& p = s.particles;
  for (std::size_t k = 0; k < B.size(); ++k) {
    const double* r = &rows[6 * k];
    moves.push_back({B.x[k], B.y[k], B.theta[k], r[0], r[1], r[2]});
    B.x[k] = r[0], B.y[k] = r[1], B.theta[k] = r[2], B.vx[k] = r[3], B.vy[k] = r[4];
    B.omega[k] = B.lock_rotation[k] ? 0.0 : r[5];
    const double c = std::cos(B.theta[k]), sn = std::sin(B.theta[k]);
    for (int m = B.first_member[k]; m < B.first_member[k] + B.member_count[k]; ++m) {
      const double rx = c * B.member_dx[m] - sn * B.member_dy[m], ry = sn * B.member_dx[m] + c * B.member_dy[m];
      p.x[m] = B.x[k] + rx, p.y[m] = B.y[k] + ry, p.theta[m] = B.theta[k] + B.member_dtheta[m];
      p.vx[m] = B.vx[k] - B.omega[k] * ry, p.vy[m] = B.vy[k] + B.omega[k] * rx, p.omega[m] = B.omega[k];
    }
  }
  return moves;
}

/// The tangential springs of /restart/contacts between the file's particles that the scene took
/// (`index`, file -> scene, -1 for none), and of /restart/wall_contacts against walls that the
/// case defines at the same coordinates (to 1e-9 m); the others restart at zero.
void restore_springs(const std::string& file, const std::vector<long>& index, Scene& s) {
  namespace h5 = cosim::h5;
  if (!h5::exists(file, "/restart/contacts")) return;
  const std::size_t n = index.size();
  const std::vector<double> springs = h5::read(file, "/restart/contacts", nullptr);
  for (std::size_t r = 0; r + 2 < springs.size(); r += 3) {
    const auto i = static_cast<std::size_t>(springs[r]), j = static_cast<std::size_t>(springs[r + 1]);
    if (i < n && j < n && index[i] >= 0 && index[j] >= 0)
      s.springs.push_back({static_cast<int>(index[i]), static_cast<int>(index[j]), springs[r + 2]});
  }
  const std::vector<double> walls = h5::read(file, "/restart/walls", nullptr);
  std::vector<int> wall_index(walls.size() / 4, -1);
  for (std::size_t w = 0; w < wall_index.size(); ++w)
    for (std::size_t v = 0; v < s.walls.size(); ++v) {
      const Segment& g = s.walls[v];
      const double* f = &walls[4 * w];  // the same coordinates to 1e-9 m (a case gives them in decimals)
      if (std::max({std::abs(g.x0 - f[0]), std::abs(g.y0 - f[1]), std::abs(g.x1 - f[2]), std::abs(g.y1 - f[3])}) < 1e-9)
        wall_index[w] = static_cast<int>(v);
    }
  const std::vector<double> ws = h5::read(file, "/restart/wall_contacts", nullptr);
  for (std::size_t r = 0; r + 2 < ws.size(); r += 3) {
    const auto i = static_cast<std::size_t>(ws[r]), w = static_cast<std::size_t>(ws[r + 1]);
    if (i < n && index[i] >= 0 && w < wall_index.size() && wall_index[w] >= 0)
      s.wall_springs.push_back({static_cast<int>(index[i]), wall_index[w], ws[r + 2]});
  }
}

/// A dem.h5 to start from: named *.h5, or a file of any name that starts with the HDF5 signature.
bool hdf5_named_or_signed(const std::string& file) {
  if (file.size() > 3 && file.substr(file.size() - 3) == ".h5") return true;
  std::ifstream in(file, std::ios::binary);
  char head[8] = {};
  return in.read(head, sizeof head) && std::string(head, 8) == std::string("\x89HDF\r\n\x1a\n", 8);
}

/// The discs of the case; `from_file` gets a dem.h5's index (file -> scene) when it gives them.
void read_discs(const cosim::Case& c, Scene& s, std::vector<long>& from_file) {
  if (c.has("dem.particles") && !skips_particle_file(c)) {
    const std::string file = c.path_of("dem.particles.file");
    if (hdf5_named_or_signed(file)) {
      try {
        from_file = read_dem_h5(file, s);
      } catch (const cosim::InputError& e) {
        c.fail("dem.particles.file", e.what());
      }
      s.restarted = s.particles.size();
      read_single_discs(c, s);
      return;
    }
    const int mat = material_of(c, s, "dem.particles.material");
    ParticleRows rows;
    try {
      rows = read_particle_csv(file);
    } catch (const std::runtime_error& e) {
      c.fail("dem.particles.file", e.what());
    }
    for (const DiscRow& r : rows.discs) s.add_disc(r.x, r.y, r.d, mat);
    for (const SuperquadricRow& r : rows.superquadrics) s.add_superquadric(r.x, r.y, r.theta, r.a, r.b, r.n, mat);
  }
  read_single_discs(c, s);
}

void read_single_discs(const cosim::Case& c, Scene& s) {
  read_single_superquadrics(c, s);
  for (std::size_t k = 0; k < c.count("dem.disc"); ++k) {
    const cosim::Case d = c.item("dem.disc", k);
    const std::size_t i = s.add_disc(d.real("x"), d.real("y"), d.real("diameter"), material_of(d, s, "material"),
                                     disc_flags(d.flag("fixed"), d.flag("lock_rotation")));
    const auto& v = d.reals("velocity");
    if (v.size() != 3) d.fail("velocity", "give [vx, vy, omega]");
    if (!d.flag("fixed")) {
      s.particles.vx[i] = v[0], s.particles.vy[i] = v[1];
      if (!d.flag("lock_rotation")) s.particles.omega[i] = v[2];
    }
  }
}

void read_single_superquadrics(const cosim::Case& c, Scene& s) {
  for (std::size_t k = 0; k < c.count("dem.superquadric"); ++k) {
    const cosim::Case q = c.item("dem.superquadric", k);
    const double a = q.real("a"), b = q.real("b");
    if (std::max(a, b) > sq::kMaxAspect * std::min(a, b))
      q.fail(a > b ? "a" : "b", fmt::format("the aspect ratio max(a, b) / min(a, b) = {:.3g} is above {}",
                                            std::max(a, b) / std::min(a, b), sq::kMaxAspect));
    const std::size_t i =
        s.add_superquadric(q.real("x"), q.real("y"), q.real("theta"), a, b, q.real("n"), material_of(q, s, "material"),
                           disc_flags(q.flag("fixed"), q.flag("lock_rotation")));
    const auto& v = q.reals("velocity");
    if (v.size() != 3) q.fail("velocity", "give [vx, vy, omega]");
    if (!q.flag("fixed")) {
      s.particles.vx[i] = v[0], s.particles.vy[i] = v[1];
      if (!q.flag("lock_rotation")) s.particles.omega[i] = v[2];
    }
  }
}

void read_walls(const cosim::Case& c, Scene& s) {
  for (std::size_t k = 0; k < c.count("dem.wall"); ++k) {
    const cosim::Case w = c.item("dem.wall", k);
    const auto& p = w.reals("points");
    if (p.size() < 4 || p.size() % 2) w.fail("points", "give [x0, y0, x1, y1, ...]: at least two vertices");
    const int mat = material_of(w, s, "material");
    for (std::size_t v = 0; v + 3 < p.size(); v += 2)
      if (p[v] == p[v + 2] && p[v + 1] == p[v + 3])
        w.fail("points", fmt::format("vertices {} and {} are the same point ({}, {}): a segment needs a length",
                                     v / 2 + 1, v / 2 + 2, p[v], p[v + 1]));
    for (std::size_t v = 0; v + 3 < p.size(); v += 2) s.add_wall(p[v], p[v + 1], p[v + 2], p[v + 3], mat, v > 0);
  }
}

/// A force history CSV: header t,Fx,Fy,M; '#' comments (cosim::read_columns).
void read_force_file(const cosim::Case& b, const std::string& path, ForceHistory& f) {
  std::vector<std::vector<double>> rows;
  try {
    rows = cosim::read_columns(path, "t,Fx,Fy,M", 4);
  } catch (const std::invalid_argument& e) {
    b.fail("force_file", e.what());
  }
  for (const auto& r : rows) f.t.push_back(r[0]), f.hx.push_back(r[1]), f.hy.push_back(r[2]), f.hm.push_back(r[3]);
}

void set_history(const cosim::Case& b, const std::vector<std::vector<double>>& rows, ForceHistory& f) {
  for (const auto& r : rows) f.t.push_back(r[0]), f.hx.push_back(r[1]), f.hy.push_back(r[2]), f.hm.push_back(r[3]);
  // Times must not decrease; two equal times make a jump (a rectangular pulse), three may not.
  for (std::size_t k = 1; k < f.t.size(); ++k)
    if (f.t[k] < f.t[k - 1] || (k > 1 && f.t[k] == f.t[k - 2]))
      b.fail("force_history", "times must increase (two rows may share a time, for a jump)");
}

int read_body(const cosim::Case& b, Scene& s) {
  const int mat = material_of(b, s, "material");
  const double mass = b.real("mass");
  int id;
  if (b.text("shape") == "rectangle") {
    const double x0 = b.real("x0"), y0 = b.real("y0"), B = b.real("width"), H = b.real("height");
    const double d = b.real("diameter");
    if (d > std::min(B, H)) b.fail("diameter", "member discs larger than the rectangle");
    double cx = x0 + 0.5 * B, cy = y0 + 0.5 * H;
    if (b.has("cog")) {
      if (b.reals("cog").size() != 2) b.fail("cog", "give [x, y]");
      cx = b.reals("cog")[0], cy = b.reals("cog")[1];
    }
    const double inertia = b.has("inertia") ? b.real("inertia") : mass * (B * B + H * H) / 12.0;
    id = add_rectangle_body(s, b.text("name"), x0, y0, B, H, d, mat, mass, cx, cy, inertia);
  } else {
    if (!b.has("members")) b.fail("members", "shape = \"discs\" needs members = [[x, y, d], ...]");
    std::vector<double> mx, my, md;
    double area = 0, ax = 0, ay = 0;
    for (const auto& r : b.table("members")) {
      if (r[2] <= 0) b.fail("members", "member diameters must be > 0");
      mx.push_back(r[0]), my.push_back(r[1]), md.push_back(r[2]);
      const double a = r[2] * r[2];
      area += a, ax += a * r[0], ay += a * r[1];
    }
    double cx = ax / area, cy = ay / area;
    if (b.has("cog")) {
      if (b.reals("cog").size() != 2) b.fail("cog", "give [x, y]");
      cx = b.reals("cog")[0], cy = b.reals("cog")[1];
    }
    double inertia = 0;
    const double rho = s.materials[static_cast<std::size_t>(mat)].density * s.settings.thickness;
    for (std::size_t k = 0; k < mx.size(); ++k) {
      const double r = 0.5 * md[k], m = rho * std::numbers::pi * r * r;
      inertia += 0.5 * m * r * r + m * ((mx[k] - cx) * (mx[k] - cx) + (my[k] - cy) * (my[k] - cy));
    }
    if (b.has("inertia")) inertia = b.real("inertia");
    id = s.add_body(b.text("name"), mx, my, md, mat, mass, cx, cy, inertia);
  }
  Bodies& B = s.bodies;
  const auto& v = b.reals("velocity");
  if (v.size() != 3) b.fail("velocity", "give [vx, vy, omega]");
  B.vx[id] = v[0], B.vy[id] = v[1], B.omega[id] = b.flag("lock_rotation") ? 0.0 : v[2];
  B.lock_rotation[id] = b.flag("lock_rotation");
  if (b.text("motion") == "sine") {
    if (!b.has("period")) b.fail("motion", "motion = \"sine\" needs its period (s)");
    if (v[0] != 0 || v[1] != 0 || v[2] != 0)
      b.fail("velocity", "a prescribed motion starts from rest (the sine's velocity at t = 0); leave velocity out");
    B.prescribed[std::size_t(id)] = {b.real("u_max"), b.real("v_max"), b.real("period"), B.x[id], B.y[id], B.theta[id]};
  }
  const auto& f = b.reals("force");
  if (f.size() != 3) b.fail("force", "give [Fx, Fy, M]");
  ForceHistory& h = B.forcing[id];
  h.fx = f[0], h.fy = f[1], h.moment = f[2];
  if (b.has("force_history")) set_history(b, b.table("force_history"), h);
  if (!b.text("force_file").empty()) {
    if (b.has("force_history")) b.fail("force_file", "give force_history or force_file, not both");
    read_force_file(b, b.path_of("force_file"), h);
  }
  // place the members at their initial velocity (rigid motion)
  for (int m = B.first_member[id]; m < B.first_member[id] + B.member_count[id]; ++m) {
    s.particles.vx[m] = B.vx[id] - B.omega[id] * B.member_dy[m];
    s.particles.vy[m] = B.vy[id] + B.omega[id] * B.member_dx[m];
    s.particles.omega[m] = B.omega[id];
  }
  return id;
}

/// [dem.mound] as a profile; with model = "rigid" its foundation walls are added.
MoundProfile read_mound_profile(const cosim::Case& c) {
  MoundProfile m;
  m.base_level = c.real("dem.mound.base_level");
  m.crest_level = c.real("dem.mound.crest_level");
  m.crest_x0 = c.real("dem.mound.crest_x0");
  m.crest_width = c.real("dem.mound.crest_width");
  m.front_slope = c.real("dem.mound.front_slope");
  m.back_slope = c.real("dem.mound.back_slope");
  m.apron = c.real("dem.mound.apron");
  if (!(m.crest_level > m.base_level))
    c.fail("dem.mound.crest_level", fmt::format("must be above dem.mound.base_level = {} ({}): a mound needs a height",
                                                m.base_level, c.where("dem.mound.base_level")));
  return m;
}

MoundProfile read_rigid_mound(const cosim::Case& c, Scene& s) {
  const MoundProfile m = read_mound_profile(c);
  add_rigid_mound(s, m, material_of(c, s, "dem.mound.material"));
  return m;
}

/// [dem.model_wave]: the caisson's force history from Goda's and Sainflou's formulas.
void read_model_wave(const cosim::Case& c, const cosim::Case& caisson, CaseScene& out) {
  Scene& s = out.scene;
  const auto k = std::size_t(out.caisson);
  if (caisson.text("shape") != "rectangle")
    caisson.fail("shape", "[dem.model_wave] needs the caisson as a rectangle (x0, y0, width, height)");
  if (!c.has("dem.water")) c.fail("dem.model_wave", "needs [dem.water] (the still-water level)");
  if (caisson.has("force_history") || !caisson.text("force_file").empty())
    caisson.fail(caisson.has("force_history") ? "force_history" : "force_file",
                 "give a force history or [dem.model_wave], not both");
  ModelWave w;
  w.height = c.real("dem.model_wave.height"), w.period = c.real("dem.model_wave.period");
  w.start = c.real("dem.model_wave.start"), w.waves = c.integer("dem.model_wave.waves");
  w.impulse_duration = c.real("dem.model_wave.impulse_duration");
  w.impulse_ratio = c.real("dem.model_wave.impulse_ratio");
  w.takahashi = c.text("dem.model_wave.pressure") == "takahashi";
  w.beta = c.real("dem.model_wave.angle"), w.h_b = c.real("dem.model_wave.breaker_depth");
  const MoundProfile m = read_mound_profile(c);
  Breakwater b{
      s.settings.still_water_level, m.base_level,          m.crest_level,          m.crest_x0,    caisson.real("x0"),
      caisson.real("y0"),           caisson.real("width"), caisson.real("height"), s.bodies.x[k], s.bodies.y[k],
      s.settings.water_density,     -s.settings.gy};
  const ModelWaveForces f = model_wave_forces(w, b);
  if (!f.problem.empty()) c.fail("dem.model_wave", f.problem + " (the caisson, [dem.mound] and dem.water.level)");
  model_wave_history(w, b, f, s.settings.thickness, c.real("run.end_time"), s.bodies.forcing[k]);
  const GodaInput& in = f.input;
  const GodaResult& g = f.goda;
  out.notes.push_back(fmt::format(
      "model wave H {} m, T {} s on h {:.4g} m, d {:.4g} m, h' {:.4g} m, hc {:.4g} m, B {:.4g} m, BM {:.4g} m: "
      "L {:.4g} m, alpha1 {:.4f}, alpha2 {:.4f}, alphaI {:.4f}, alpha3 {:.4f}, p1 {:.1f} Pa ({}), p3 {:.1f}, p4 "
      "{:.1f}, "
      "pu {:.1f} Pa",
      w.height, w.period, in.h, in.d, in.h_prime, in.hc, in.B, in.BM, g.L, g.alpha1, g.alpha2, g.alphaI, g.alpha3, g.p1,
      w.takahashi ? "Takahashi" : "Goda", g.p3, g.p4, g.pu));
  const double W = s.bodies.mass[k] * b.g / s.settings.thickness;
  out.notes.push_back(fmt::format(
      "model wave per metre: push P {:.1f} N at {:.4g} m above the base, impulse {:.3g} P over {:.3g} s, uplift U "
      "{:.1f} N, pull {:.1f} N (Sainflou trough) at {:.4g} m, buoyancy {:.1f} N; weight {:.1f} N, "
      "(W - buoyancy - U) / P = {:.3f} (times mu: the sliding safety factor)",
      g.P, f.arm_push, w.impulse_ratio, w.impulse_duration * w.period, g.U, f.pull, f.arm_pull, f.buoyancy, W,
      (W - f.buoyancy - g.U) / g.P));
}

/// The caisson's panels: [dem.panels] outline (or the caisson rectangle) cut at dx, dy.
void read_panels(const cosim::Case& c, const cosim::Case* caisson, CaseScene& out) {
  std::vector<double> px, py;
  if (c.has("dem.panels.outline")) {
    for (const auto& r : c.table("dem.panels.outline")) px.push_back(r[0]), py.push_back(r[1]);
    if (px.size() < 3) c.fail("dem.panels.outline", "give at least three vertices [[x, y], ...]");
    double area2 = 0;
    for (std::size_t k = 0; k < px.size(); ++k) {
      const std::size_t n = (k + 1) % px.size();
      area2 += px[k] * py[n] - px[n] * py[k];
      if (px[k] == px[n] && py[k] == py[n])
        c.fail("dem.panels.outline", fmt::format("vertices {} and {} are the same point", k, n));
    }
    if (!(area2 > 0)) c.fail("dem.panels.outline", "the outline must be counter-clockwise (positive area)");
    out.panels_from = "dem.panels.outline (" + c.where("dem.panels.outline") + ")";
  } else if (caisson && caisson->text("shape") == "rectangle") {
    rectangle_outline(caisson->real("x0"), caisson->real("y0"), caisson->real("width"), caisson->real("height"), px,
                      py);
    out.panels_from = "the caisson rectangle (" + caisson->where("x0") + ")";
  } else {
    return;  // no outline: a replay refuses, saying what to give
  }
  std::vector<int> edges;
  for (double e : c.reals("dem.panels.edges")) {
    if (e != std::floor(e) || e >= static_cast<double>(px.size()))
      c.fail("dem.panels.edges", fmt::format("edge {} is not one of the outline's edges 0 .. {}", e, px.size() - 1));
    edges.push_back(static_cast<int>(e));
  }
  const double dx = c.real("dem.panels.dx"), dy = c.real("dem.panels.dy");
  out.panels = cut_outline(px, py, edges, dx, dy);
  out.panel_cell = std::max(dx, dy);
}

}  // namespace

namespace {
void read_settings(const cosim::Case& c, Settings& st) {
  st.dt = c.real("dem.dt");
  st.thickness = c.real("dem.thickness");
  const auto& g = c.reals("dem.gravity");
  if (g.size() != 2) c.fail("dem.gravity", "give [gx, gy]");
  st.gx = g[0], st.gy = g[1];
  if (c.has("dem.water"))
    st.still_water_level = c.real("dem.water.level"), st.water_density = c.real("dem.water.density");
  st.skin = c.real("dem.skin");
  st.threads = static_cast<int>(c.integer("dem.threads"));
  st.search_tolerance = c.real("dem.search_tolerance");
}
}  // namespace

Scene laws_from_case(const cosim::Case& c, std::vector<std::string>* kinds) {
  if (!c.has("dem")) c.fail("dem", "the case has no [dem] section: nothing for the DEM to run");
  Scene s;
  read_settings(c, s.settings);
  std::vector<std::string> k;
  read_materials(c, s, k);
  read_pairs(c, s, k);
  if (kinds) *kinds = k;
  return s;
}

int case_material(const cosim::Case& c, const Scene& s, const std::string& key) { return material_of(c, s, key); }

MoundProfile mound_from_case(const cosim::Case& c) { return read_mound_profile(c); }

CaseScene scene_from_case(const cosim::Case& c) {
  CaseScene out;
  out.scene = laws_from_case(c);
  Scene& s = out.scene;
  out.dt_policy = c.text("dem.dt_policy");
  out.dt_safety = c.real("dem.dt_safety");
  out.overlap_warning = c.real("dem.overlap_warning");
  out.initial_overlap_limit = c.real("dem.initial_overlap_limit");

  read_walls(c, s);
  if (c.text("dem.mound.model") == "rigid") {
    out.mound = read_rigid_mound(c, s);
    if (c.has("dem.particles"))
      out.notes.push_back(
          fmt::format("dem.mound.model = \"rigid\": the stones of dem.particles.file ({}) are not "
                      "read; the caisson starts as drawn, on the rigid crest",
                      c.text("dem.particles.file")));
  }
  std::vector<long> from_file;  // a dem.h5's particles -> the scene's
  read_discs(c, s, from_file);
  std::size_t caisson_item = 0;
  for (std::size_t k = 0; k < c.count("dem.body"); ++k) {
    const cosim::Case b = c.item("dem.body", k);
    // Names are what the logs call bodies: two given alike would be confused (unnamed ones are "body").
    for (std::size_t j = 0; j < k && b.given("name"); ++j)
      if (const cosim::Case o = c.item("dem.body", j); o.given("name") && o.text("name") == b.text("name"))
        b.fail("name", fmt::format("also the name of dem.body[{}] ({}): body names must differ", j, o.where("name")));
    const int id = read_body(b, s);
    if (b.text("role") == "caisson") {
      if (out.caisson >= 0) b.fail("role", "only one body may be the caisson");
      out.caisson = id;
      caisson_item = k;
    }
  }
  std::vector<BodyMove> moves;
  if (c.has("dem.particles") && s.restarted > 0) {
    try {
      const std::string file = c.path_of("dem.particles.file");
      moves = restore_bodies(file, s, from_file);
      for (std::size_t k = 0; k < s.bodies.size(); ++k)  // a prescribed motion starts where the file put the body
        if (s.bodies.prescribed[k].period > 0)
          s.bodies.prescribed[k].x0 = s.bodies.x[k], s.bodies.prescribed[k].y0 = s.bodies.y[k],
          s.bodies.prescribed[k].theta0 = s.bodies.theta[k];
      restore_springs(file, from_file, s);  // after read_walls: wall springs are matched by coordinates
    } catch (const cosim::InputError& e) {
      c.fail("dem.particles.file", e.what());
    }
  }
  if (out.caisson >= 0) {
    const cosim::Case b = c.item("dem.body", caisson_item);
    read_panels(c, &b, out);
    out.body_panels = out.panels;
    if (!moves.empty()) {  // the panels go with the caisson to its settled pose
      const BodyMove& mv = moves[std::size_t(out.caisson)];
      const double dth = mv.th1 - mv.th0, cs = std::cos(dth), sn = std::sin(dth);
      for (Panel& q : out.body_panels) {
        const double rx = q.x - mv.x0, ry = q.y - mv.y0, nx = q.nx;
        q.x = mv.x1 + cs * rx - sn * ry, q.y = mv.y1 + sn * rx + cs * ry;
        q.nx = cs * nx - sn * q.ny, q.ny = sn * nx + cs * q.ny;
      }
      out.notes.push_back(fmt::format(
          "the caisson starts from its settled pose in {}: centre of gravity x {:.6g}, y "
          "{:.6g} m, theta {:.3g} rad ({:+.3g} mm, {:+.3g} mm from the case's)",
          c.text("dem.particles.file"), mv.x1, mv.y1, mv.th1, 1e3 * (mv.x1 - mv.x0), 1e3 * (mv.y1 - mv.y0)));
    }
    if (c.has("dem.model_wave")) read_model_wave(c, b, out);
  } else if (c.has("dem.model_wave")) {
    c.fail("dem.model_wave", "needs a [[dem.body]] with role = \"caisson\"");
  }
  if (s.particles.size() == 0)
    c.fail("dem", "no discs: give dem.particles.file, [[dem.disc]], [[dem.superquadric]] or [[dem.body]]");
  return out;
}

}  // namespace dem
