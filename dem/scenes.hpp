// Scene builders shared by the case loader (run.cpp), the tests and the benchmarks, so that a
// scene is written once (STYLE.md 10).
#pragma once
#include <string>
#include <vector>

#include "model.hpp"

namespace dem {

/// One row of a particle file: `id,x,y,d` (discs; m), lines starting with '#' are comments.
struct DiscRow {
  long id;
  double x, y, d;
};
/// One row of a superquadric file: `id,x,y,theta,a,b,n` (m, m, rad, m, m, -).
struct SuperquadricRow {
  long id;
  double x, y, theta, a, b, n;
};
/// The particles of a CSV file: discs (header id,x,y,d) or superquadrics (id,x,y,theta,a,b,n).
struct ParticleRows {
  std::vector<DiscRow> discs;
  std::vector<SuperquadricRow> superquadrics;
};
/// Read a particle CSV; throws std::runtime_error "file:line: ..." on a malformed line or a
/// value out of range (d, a, b > 0; 2 <= n <= 20; aspect max(a, b)/min(a, b) <= 10).
ParticleRows read_particle_csv(const std::string& path);
/// Why a superquadric shape is refused ("" when it is accepted): a, b > 0 and finite, n in
/// [sq::kMinExponent, sq::kMaxExponent], aspect at most sq::kMaxAspect.
std::string superquadric_shape_error(double a, double b, double n);

/// A rectangle rigid body (the caisson) of width B and height H with its lower-left corner at
/// (x0, y0), made of member discs of diameter d along its outline: the bottom row overlapped
/// (spacing d/2, so the base is smooth), the sides and the top at spacing d; the members' outer
/// edges lie on the rectangle. Mass, centre of gravity (cx, cy) and inertia are the real body's.
int add_rectangle_body(Scene& s, const std::string& name, double x0, double y0, double B, double H, double d, int mat,
                       double mass, double cx, double cy, double inertia);

/// A two-material scene for impacts and slopes: material 0 "disc", material 1 "wall", every
/// pair with `law`; gravity (gx, gy); thickness 1 m; density 2650.
Scene two_material_scene(const PairLaw& law, double dt, double gx, double gy);

/// The packing benchmark (DESIGN.md section 3): discs from `rows` in a box 0 < x < width with a
/// floor at y = 0, one material "rubble" of density 2650 and the law k_n 6.2e5, k_s 2.4e5,
/// c_n 890, c_s 550, friction 0.5 (Table 1's rubble springs x100, dashpots x10), the clamp divider
/// (as LAMMPS's `limit_damping` in the reference run), dt 2e-5.
Scene packing_scene(const std::vector<DiscRow>& rows, double width);
/// The box width of a packing CSV from its "# box 0<x<W" comment line (0 when absent).
double packing_width(const std::string& path);

}  // namespace dem
