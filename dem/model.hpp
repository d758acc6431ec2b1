// The DEM's state: discs (hot arrays, structure of arrays), rigid bodies made of member discs,
// fixed walls (line segments) and the contact law of each material pair.
//
// Everything here is plain data so that the solver core builds without the case loader or
// HDF5: a case file (run.cpp), a test or a benchmark fills a Scene and hands it to Simulation.
// SI units throughout; masses, weights and inertias are per `thickness` metres out of plane,
// springs (N/m) and dashpots (N s/m) are per contact, as Table 1 of Amamori et al. gives them.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "contact_law.hpp"

namespace dem {

/// Shape kinds of the narrow phase (the [kind][kind] table of list kernels in contact_forces.cpp).
enum class ShapeKind : std::uint8_t { Disc = 0, Superquadric = 1, Segment = 2 };
inline constexpr int kShapeKinds = 3;

/// The superquadric shapes (superquadric.hpp) of the particles that have one; the others are
/// discs. Empty, and never read, in a disc-only scene (DESIGN.md section 3). 4 doubles + 1 int
/// per superquadric, 1 int per particle once there is one.
struct SuperquadricShapes {
  std::vector<int> of_particle;  // particle -> index here, -1 for a disc; empty while there is none
  std::vector<int> particle;     // index here -> particle
  std::vector<double> a, b, n;   // half-axes (m), exponent (-)
  std::vector<double> area;      // m^2 (for the buoyancy)
  std::vector<double> ia, ib;    // 1/a, 1/b (1/m): the contact kernels multiply
  std::vector<int> cls;          // exponent class index: 1 for n = 2, 2 for n = 4, 0 any other n
  std::size_t size() const { return a.size(); }
  bool empty() const { return a.empty(); }
  bool is_sq(std::size_t i) const { return !of_particle.empty() && of_particle[i] >= 0; }
};

/// Per-disc flags (cold in meaning, but read in the integration loop, hence one byte).
enum ParticleFlag : std::uint8_t {
  kFixed = 1,         // a ground element: never moves (inv_mass = inv_inertia = 0)
  kLockRotation = 2,  // translates only (inv_inertia = 0)
  kFallen = 4,        // fell past every support and was parked there (fixed from then on; dem run)
};

/// Discs. Hot arrays, one entry per disc; 13 doubles + 2 ints + 1 byte = 113 bytes per disc.
/// Members of a rigid body are discs too (body >= 0): the body integrates them and places them.
struct Particles {
  std::vector<double> x, y, theta;            // m, m, rad: position at whole steps
  std::vector<double> vx, vy, omega;          // m/s, rad/s: velocity at half steps (t - dt/2 before a step)
  std::vector<double> fx, fy, torque;         // N, N m: force accumulators of the current step
  std::vector<double> radius;                 // m
  std::vector<double> inv_mass, inv_inertia;  // 1/kg, 1/(kg m^2); 0 for fixed, members and locks
  std::vector<double> mass;                   // kg (per thickness): for weight, energy and dt check
  std::vector<int> material;                  // index into Scene::materials
  std::vector<int> body;                      // rigid body id, -1 for a free disc
  std::vector<std::uint8_t> flags;            // ParticleFlag bits
  SuperquadricShapes shapes;                  // radius is then the bounding circle's

  std::size_t size() const { return x.size(); }
  /// Append a disc of radius r and the given mass (kg per thickness); inertia m r^2 / 2.
  std::size_t add(double x0, double y0, double r, double m, int mat, std::uint8_t fl = 0, int body_id = -1);
  bool is_fixed(std::size_t i) const { return flags[i] & kFixed; }
};

/// A fixed wall: the segment from (x0, y0) to (x1, y1); both sides are solid to a disc.
/// In a polyline the vertex shared with the previous segment belongs to that one
/// (`shared_start`), so a disc on a convex corner gets one contact there, not two.
struct Segment {
  double x0, y0, x1, y1;
  int material;
  bool shared_start = false;
  /// The point (qx, qy) of the segment closest to (px, py); returns its parameter u in [0, 1].
  double closest(double px, double py, double& qx, double& qy) const {
    const double ex = x1 - x0, ey = y1 - y0, len2 = ex * ex + ey * ey;
    const double u = len2 > 0 ? std::clamp(((px - x0) * ex + (py - y0) * ey) / len2, 0.0, 1.0) : 0.0;
    qx = x0 + u * ex, qy = y0 + u * ey;
    return u;
  }
};

/// A prescribed external force on a rigid body, added in the external-forces phase: a constant
/// part plus a piecewise-linear history F(t) = (Fx, Fy, M) (zero outside the table's range).
/// M is the moment about the body's centre of gravity, counter-clockwise positive.
struct ForceHistory {
  double fx = 0, fy = 0, moment = 0;  // N, N, N m (per thickness)
  std::vector<double> t, hx, hy, hm;  // s; N, N, N m
  bool empty() const { return t.empty() && fx == 0 && fy == 0 && moment == 0; }
  /// Force and moment at time `time`: the constant part plus the linear interpolation.
  void at(double time, double& Fx, double& Fy, double& M) const;
};

/// Rigid bodies (the caisson, clumps). Few, so one array each is fine; members are discs whose
/// offsets in the body frame (at theta = 0) are stored here. Equivalent to the paper's member
/// correction, eqs. (33)-(38), with the mass-weighted centre (SEED-NOTES misprint table).
struct Bodies {
  std::vector<double> x, y, theta, vx, vy, omega;  // centre of gravity; velocities at half steps
  std::vector<double> fx, fy, torque;              // N, N m about the CoG: summed from members
  std::vector<double> mass, inertia;               // kg, kg m^2 (of the real body, per thickness)
  std::vector<std::uint8_t> lock_rotation;
  // A prescribed motion (motion = "sine"): the velocity (u_max, v_max) sin(2 pi t / period) from
  // the pose at t = 0 (x0, y0, theta0), no rotation; forces are computed (and recorded) but move
  // nothing. period 0: free (integrated from its forces).
  struct Prescribed {
    double u_max = 0, v_max = 0, period = 0, x0 = 0, y0 = 0, theta0 = 0;
  };
  std::vector<Prescribed> prescribed;
  std::vector<ForceHistory> forcing;          // external force (fluid or prescribed)
  std::vector<double> ext_fx, ext_fy, ext_m;  // the external force of the last step (output)
  // Added mass of a coupled body (kg, kg, kg m^2 per thickness; empty or 0: none): inertia only,
  // no weight; the coupling adds the matching force (panels.hpp, PanelLoad::added).
  std::vector<double> added_mx, added_my, added_inertia;
  std::vector<std::string> name;
  std::vector<int> first_member, member_count;              // members are discs [first, first + count)
  std::vector<double> member_dx, member_dy, member_dtheta;  // per disc (size = particles), body frame

  std::size_t size() const { return x.size(); }
};

/// A material: a name and a density; the contact law lives with the pair of materials.
struct Material {
  std::string name;
  double density = 2650;  // kg/m^3
};

/// Global settings of a run.
struct Settings {
  double dt = 2e-5;                                                     // s
  double thickness = 1.0;                                               // m, out of plane
  double gx = 0.0, gy = -9.81;                                          // m/s^2
  double still_water_level = std::numeric_limits<double>::quiet_NaN();  // m; NaN: no water
  double water_density = 1000.0;                                        // kg/m^3
  double skin = 0.0;               // m, neighbour-list skin; 0: a tenth of the largest diameter
  int threads = 1;                 // OpenMP threads over contacts
  double search_tolerance = 1e-4;  // rad: superquadric contact search, Newton's step at its end
};

/// Everything a run needs, as plain data.
struct Scene {
  Settings settings;
  std::vector<Material> materials;
  PairLaws laws;  // per material pair (walls have materials too)
  Particles particles;
  Bodies bodies;
  std::vector<Segment> walls;
  /// Tangential springs to start from (a restart): particle pairs (i < j, any shapes) and
  /// particle-wall (j = wall segment), e_s in N.
  struct Spring {
    int i, j;
    double e_s;
  };
  std::vector<Spring> springs, wall_springs;
  /// Particles [0, restarted) come from a dem.h5 restart (they carry their springs and overlaps).
  std::size_t restarted = 0;

  int material_index(const std::string& name) const;  // -1 if unknown
  /// Add a material and return its index (laws grow; set them after adding every material).
  int add_material(const std::string& name, double density);
  /// A disc of diameter d of material `mat`, mass from the density and thickness.
  std::size_t add_disc(double x, double y, double d, int mat, std::uint8_t flags = 0);
  /// A superquadric (a, b, n) of material `mat` at (x, y) turned by theta; mass and moment of
  /// inertia from its exact area and polar moment (REFERENCES 6.4), the density and thickness.
  std::size_t add_superquadric(double x, double y, double theta, double a, double b, double n, int mat,
                               std::uint8_t flags = 0);
  /// A rigid body from member discs given in world coordinates (x, y, d); mass, centre and
  /// inertia of the real body are given (they are not the sums over the members).
  int add_body(const std::string& name, const std::vector<double>& mx, const std::vector<double>& my,
               const std::vector<double>& md, int mat, double mass, double cx, double cy, double inertia);
  void add_wall(double x0, double y0, double x1, double y1, int mat, bool shared_start = false) {
    walls.push_back({x0, y0, x1, y1, mat, shared_start});
  }
};

}  // namespace dem
