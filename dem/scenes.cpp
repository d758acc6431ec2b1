#include "scenes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "superquadric.hpp"

namespace dem {

namespace {

/// A line as it may be shown in a message: at most 60 characters, non-printable bytes as '?'.
std::string shown(const std::string& line) {
  std::string out;
  for (char c : line.substr(0, 60))
    out += (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) ? '?' : c;
  return line.size() > 60 ? out + "..." : out;
}

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

}  // namespace

std::string superquadric_shape_error(double a, double b, double n) {
  char buf[160];
  if (!(a > 0) || !(b > 0) || !std::isfinite(a) || !std::isfinite(b))
    return std::snprintf(buf, sizeof buf, "a = %g, b = %g: half-axes must be > 0", a, b), buf;
  if (!(n >= sq::kMinExponent && n <= sq::kMaxExponent))
    return std::snprintf(buf, sizeof buf, "n = %g: the exponent must be in [%g, %g]", n, sq::kMinExponent,
                         sq::kMaxExponent),
           buf;
  if (std::max(a, b) > sq::kMaxAspect * std::min(a, b))
    return std::snprintf(buf, sizeof buf, "a = %g, b = %g: the aspect ratio %.3g is above %g", a, b,
                         std::max(a, b) / std::min(a, b), sq::kMaxAspect),
           buf;
  return {};
}

ParticleRows read_particle_csv(const std::string& path) {
  static const char* kDisc = "id,x,y,d";
  static const char* kSq = "id,x,y,theta,a,b,n";
  static const char* kNames[7] = {"id", "x", "y", "theta", "a", "b", "n"};
  static const char* kDiscNames[4] = {"id", "x", "y", "d"};
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the particle file");
  ParticleRows rows;
  std::string line;
  int columns = 0;  // 4: discs, 7: superquadrics, 0: no header yet
  bool any_line = false;
  const std::string expected = std::string("the header ") + kDisc + " (discs) or " + kSq + " (superquadrics)";
  for (int no = 1; std::getline(in, line); ++no) {
    any_line = true;
    const std::string at = path + ":" + std::to_string(no) + ": ";
    if (line.find('\0') != std::string::npos)
      throw std::runtime_error(at + "a NUL byte: not a text file (expected a CSV with " + expected + ")");
    if (trimmed(line).empty() || line[0] == '#') continue;
    if (columns == 0) {
      columns = trimmed(line) == kDisc ? 4 : trimmed(line) == kSq ? 7 : 0;
      if (columns == 0) throw std::runtime_error(at + "expected " + expected + ", found '" + shown(line) + "'");
      continue;
    }
    const char* const* names = columns == 4 ? kDiscNames : kNames;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(trimmed(cell));
    if (!line.empty() && line.back() == ',') cells.push_back("");
    if (cells.size() != std::size_t(columns))
      throw std::runtime_error(at + "expected " + std::to_string(columns) + " values " + (columns == 4 ? kDisc : kSq) +
                               ", found " + std::to_string(cells.size()) + " in '" + shown(line) + "'");
    double v[7];
    for (int k = 0; k < columns; ++k) {
      std::size_t used = 0;
      try {
        v[k] = std::stod(cells[k], &used);
      } catch (const std::out_of_range&) {
        throw std::runtime_error(at + names[k] + " = " + shown(cells[k]) + " is beyond the range of a number");
      } catch (const std::exception&) {
        used = 0;
      }
      if (cells[k].empty() || used != cells[k].size())
        throw std::runtime_error(at + names[k] + " = '" + shown(cells[k]) + "' is not a number");
      if (!std::isfinite(v[k])) throw std::runtime_error(at + names[k] + " = " + cells[k] + " is not a finite number");
    }
    if (v[0] != std::floor(v[0])) throw std::runtime_error(at + "id = " + cells[0] + " is not a whole number");
    if (columns == 4) {
      if (!(v[3] > 0)) throw std::runtime_error(at + "d = " + cells[3] + ": a diameter must be > 0");
      rows.discs.push_back({static_cast<long>(v[0]), v[1], v[2], v[3]});
      continue;
    }
    if (const std::string why = superquadric_shape_error(v[4], v[5], v[6]); !why.empty())
      throw std::runtime_error(at + why);
    rows.superquadrics.push_back({static_cast<long>(v[0]), v[1], v[2], v[3], v[4], v[5], v[6]});
  }
  if (columns == 0)
    throw std::runtime_error(
        path + (any_line ? ": no header (expected " + expected + ")" : ": an empty file (expected " + expected + ")"));
  return rows;
}

double packing_width(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && !line.empty() && line[0] == '#') {
    const auto at = line.find("<x<");
    if (at != std::string::npos) return std::stod(line.substr(at + 3));
  }
  return 0.0;
}

int add_rectangle_body(Scene& s, const std::string& name, double x0, double y0, double B, double H, double d, int mat,
                       double mass, double cx, double cy, double inertia) {
  const double r = 0.5 * d;
  std::vector<double> mx, my, md;
  auto put = [&](double x, double y) { mx.push_back(x), my.push_back(y), md.push_back(d); };
  const int n_bottom = static_cast<int>((B - d) / (0.5 * d) + 0.5);
  for (int k = 0; k <= n_bottom; ++k) put(x0 + r + (B - d) * k / n_bottom, y0 + r);  // overlapped base
  const int n_side = static_cast<int>((H - d) / d + 0.5);
  for (int k = 1; k <= n_side; ++k) {
    const double y = y0 + r + (H - d) * k / n_side;
    put(x0 + r, y);
    put(x0 + B - r, y);
  }
  const int n_top = static_cast<int>((B - d) / d + 0.5);
  for (int k = 1; k < n_top; ++k) put(x0 + r + (B - d) * k / n_top, y0 + H - r);
  return s.add_body(name, mx, my, md, mat, mass, cx, cy, inertia);
}

Scene two_material_scene(const PairLaw& law, double dt, double gx, double gy) {
  Scene s;
  s.settings.dt = dt;
  s.settings.gx = gx, s.settings.gy = gy;
  s.add_material("disc", 2650);
  s.add_material("wall", 2650);
  s.laws.resize(2, law);
  return s;
}

Scene packing_scene(const std::vector<DiscRow>& rows, double width) {
  PairLaw law = stiffened(table1_rubble_rubble(), 100);
  law.divider = Divider::Clamp;  // as the LAMMPS reference run (limit_damping)
  Scene s;
  s.settings.dt = 2e-5;
  s.add_material("rubble", 2650);
  s.laws.resize(1, law);
  for (const DiscRow& r : rows) s.add_disc(r.x, r.y, r.d, 0);
  const double top = 1e3;
  s.add_wall(-1.0, 0.0, width + 1.0, 0.0, 0);  // floor
  s.add_wall(0.0, -1.0, 0.0, top, 0);
  s.add_wall(width, -1.0, width, top, 0);
  return s;
}

}  // namespace dem
