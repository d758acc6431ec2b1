// Superquadric (superellipse) particles: shape, mass properties and contact geometry,
// Amamori et al. eqs. (21)-(30).
//   Shape (21), in the particle's frame (x along its axis at angle theta):
//     (|x|/a)^n + (|y|/b)^n = 1,  a, b half-axes (m), n >= 2 (2: an ellipse; large n: a rectangle).
//   Geometric potential (22): F(x, y) = (|x|/a)^n + (|y|/b)^n - 1, < 0 inside, > 0 outside.
//   Surface by the polar angle phi: p(phi) = r(phi) (cos phi, sin phi),
//     r(phi) = ((|cos phi|/a)^n + (|sin phi|/b)^n)^(-1/n), smooth for n >= 2 (a parameter of the
//     usual kind, x = a cos^(2/n) t, has an infinite derivative at a face centre when n > 2);
//     an ellipse (n = 2) by its eccentric angle, (a cos t, b sin t), which is smooth too.
//   Contact point (23)-(25): the point of i's surface deepest in j's potential, min over phi of
//     F_j(p_i(phi)) with p_i moved into j's frame (24); and the same with i and j swapped. No
//     negative value: no contact.
//   Curvature radius (26) and normal (27) at a surface point, from the potential's derivatives:
//     rho = |grad F|^3 / (F_y^2 F_xx + F_x^2 F_yy) (F_xy = 0), n = grad F / |grad F|. Where n > 2
//     rho is infinite at a face centre (F_xx = 0 there): it is capped at kRhoCap x max(a, b).
//   Virtual contact circles (28)-(29): centres c = p - rho n, overlap delta_n = rho_i + rho_j - d,
//     d = |c_j - c_i|; the force acts along c_j - c_i (eq. 30), applied at one point, the midpoint
//     of the two contact points, so that the pair's forces are equal, opposite and collinear and
//     angular momentum is conserved.
//   Against a disc (its own circle) the point of the superquadric closest to the disc's centre is
//   the deepest in the disc's potential; against a wall (a half-plane) the deepest point is the
//   support point in the wall's direction, in closed form (support()).
// Mass properties (REFERENCES 6.4): area A = 4ab G(1+1/n)^2 / G(1+2/n), polar moment
//   J = (4/3) G(1+1/n) G(1+3/n) / G(1+4/n) (a b^3 + a^3 b), G the Gamma function.
// Units: m, rad; the potential is dimensionless.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace dem::sq {

/// Cap of the curvature radius, as a multiple of the particle's larger half-axis. Large enough
/// that the line of the circles' centres stays within 1/200 rad of a flat face's normal for
/// contact points a particle size apart; the overlap's cancellation error (eps rho / delta) stays
/// below 1e-9 for overlaps above 1e-5 of the size.
inline constexpr double kRhoCap = 100.0;
/// Exponents accepted from input (a larger n is a rectangle to 3 % of its corner, and its
/// powers lose precision).
inline constexpr double kMinExponent = 2.0, kMaxExponent = 20.0;
/// Largest aspect ratio max(a, b) / min(a, b) accepted from input.
inline constexpr double kMaxAspect = 10.0;

struct Shape {
  double a, b, n;  // half-axes (m), exponent (-)
  double ia, ib;   // 1/a, 1/b (1/m): the hot loops multiply
  Shape(double a_, double b_, double n_) : a(a_), b(b_), n(n_), ia(1.0 / a_), ib(1.0 / b_) {}
  /// With the inverses already at hand (a kernel's per-step arrays): no division.
  Shape(double a_, double b_, double n_, double ia_, double ib_) : a(a_), b(b_), n(n_), ia(ia_), ib(ib_) {}
};

/// Area (m^2) of the shape (REFERENCES 6.4).
inline double area(double a, double b, double n) {
  const double g1 = std::tgamma(1.0 + 1.0 / n);
  return 4.0 * a * b * g1 * g1 / std::tgamma(1.0 + 2.0 / n);
}
/// Polar moment of area J = I_xx + I_yy (m^4) about the centre (REFERENCES 6.4).
inline double polar_moment(double a, double b, double n) {
  const double c = 4.0 / 3.0 * std::tgamma(1.0 + 1.0 / n) * std::tgamma(1.0 + 3.0 / n) / std::tgamma(1.0 + 4.0 / n);
  return c * (a * b * b * b + a * a * a * b);
}

/// Radius of the bounding circle, the largest |p| over the surface: max(a, b) for n = 2; for
/// n > 2 the corners reach beyond (a square of n = 4: 2^(1/4) a), up to sqrt(a^2 + b^2). In
/// closed form: with u = cos^2 phi, r^-n = u^(n/2) / a^n + (1 - u)^(n/2) / b^n is convex in u, and
/// its stationary point gives r_max = (a^m + b^m)^(1/m), m = 2n / (n - 2) (n = 4: m = 4),
/// evaluated as M (1 + (min / M)^m)^(1/m), M = max(a, b), which tends to M as n -> 2.
inline double bounding_radius(double a, double b, double n) {
  const double M = std::max(a, b);
  if (!(n > 2.0)) return M * (1.0 + 1e-12);
  const double m = 2.0 * n / (n - 2.0);
  return M * std::pow(1.0 + std::pow(std::min(a, b) / M, m), 1.0 / m) * (1.0 + 1e-12);
}

/// Exponent classes with a fast path in integer powers: 2 (an ellipse), 4; 0 is any n (std::pow).
inline int exponent_class(double n) { return n == 2.0 ? 2 : n == 4.0 ? 4 : 0; }

/// The exponent of the class N: a compile-time constant for 2 and 4 (so that n (n - 1), 1/n fold).
template <int N>
inline double exponent(const Shape& s) {
  if constexpr (N == 2) return 2.0;
  if constexpr (N == 4) return 4.0;
  return s.n;
}

// Powers of v >= 0 for the exponent class N.
template <int N>
inline double pow_n(double v, double n) {  // v^n
  if constexpr (N == 2) return v * v;
  if constexpr (N == 4) return (v * v) * (v * v);
  return std::pow(v, n);
}
template <int N>
inline double pow_n1(double v, double n) {  // v^(n - 1)
  if constexpr (N == 2) return v;
  if constexpr (N == 4) return v * v * v;
  return std::pow(v, n - 1.0);
}
template <int N>
inline double pow_n2(double v, double n) {  // v^(n - 2)
  if constexpr (N == 2) return 1.0;
  if constexpr (N == 4) return v * v;
  return std::pow(v, n - 2.0);
}
template <int N>
inline double root_n(double v, double n) {  // v^(1/n)
  if constexpr (N == 2) return std::sqrt(v);
  if constexpr (N == 4) return std::sqrt(std::sqrt(v));
  return std::pow(v, 1.0 / n);
}
template <int N>
inline double root_n1(double v, double n) {  // v^(1/(n - 1))
  if constexpr (N == 2) return v;
  if constexpr (N == 4) return std::cbrt(v);
  return std::pow(v, 1.0 / (n - 1.0));
}

/// The potential F (22) at (x, y) in the particle's frame.
template <int N>
inline double potential(const Shape& s, double x, double y) {
  return pow_n<N>(std::abs(x) * s.ia, s.n) + pow_n<N>(std::abs(y) * s.ib, s.n) - 1.0;
}

/// The surface point of the parameter (c, sn) = (cos phi, sin phi): in the direction (c, sn)
/// from the centre, r(phi) (c, sn); for the ellipse class (N = 2) the eccentric angle instead,
/// (a c, b sn), the same curve with no root and no division (both smooth; the searches and the
/// contact geometry use one and the same parameter of a shape).
template <int N>
inline void surface(const Shape& s, double c, double sn, double& x, double& y) {
  if constexpr (N == 2) {
    x = s.a * c, y = s.b * sn;
  } else {
    const double r = 1.0 / root_n<N>(pow_n<N>(std::abs(c) * s.ia, s.n) + pow_n<N>(std::abs(sn) * s.ib, s.n), s.n);
    x = r * c, y = r * sn;
  }
}

/// Outward unit normal (27) at the surface point (x, y), and the curvature radius (26), capped.
/// The gradient and Hessian are taken without their common factor n (the normal and the radius
/// are homogeneous of degree 0 in them); one square root and one division.
template <int N>
inline double normal_and_radius(const Shape& s, double x, double y, double& nx, double& ny) {
  const double n = exponent<N>(s), X = std::abs(x) * s.ia, Y = std::abs(y) * s.ib;
  const double X2 = pow_n2<N>(X, n), Y2 = pow_n2<N>(Y, n);
  const double gx = std::copysign(s.ia * X2 * X, x), gy = std::copysign(s.ib * Y2 * Y, y);
  const double hxx = (n - 1.0) * s.ia * s.ia * X2, hyy = (n - 1.0) * s.ib * s.ib * Y2;
  const double g2 = gx * gx + gy * gy, g = std::sqrt(g2);
  const double k = gy * gy * hxx + gx * gx * hyy, g3 = g2 * g;  // curvature = k / g^3
  const double cap = kRhoCap * std::max(s.a, s.b);
  if (k * cap > g3) {
    const double t = 1.0 / (g * k);  // 1/g = k t, g^3/k = g^4 t
    nx = gx * (k * t), ny = gy * (k * t);
    return g2 * g2 * t;
  }
  const double ig = 1.0 / g;
  nx = gx * ig, ny = gy * ig;
  return cap;
}

/// The support point: the surface point whose outward normal is the unit vector (ux, uy),
/// the farthest in that direction: with w = (a u_x, b u_y), x = a sgn(u_x) |w_x|^(1/(n-1)) / T,
/// T = (|w_x|^(n/(n-1)) + |w_y|^(n/(n-1)))^(1/n) (the dual norm's maximiser), likewise y.
template <int N>
inline void support(const Shape& s, double ux, double uy, double& x, double& y) {
  const double wx = std::abs(s.a * ux), wy = std::abs(s.b * uy);
  const double kx = root_n1<N>(wx, s.n), ky = root_n1<N>(wy, s.n);
  const double T = root_n<N>(wx * kx + wy * ky, s.n);
  x = std::copysign(s.a * kx / T, ux), y = std::copysign(s.b * ky / T, uy);
}

/// The warm start of a contact-point search: the unit direction (cos phi, sin phi) of the
/// surface parameter (polar or, for n = 2, eccentric angle) to start from; c = NaN: none.
/// d (rad): the turn it is ahead of the last contact point: the search predicts where the point
/// goes by turning it on by its change over the step before (0: the last contact point itself).
/// r: the polar radius r(phi) there when known (n = 4), the first guess of the root S^(-1/n)
/// (surface_derivatives); NaN: none.
struct WarmStart {
  double c = std::numeric_limits<double>::quiet_NaN(), s = 0.0;
  double r = std::numeric_limits<double>::quiet_NaN();
  double d = 0.0;
};

/// A separation g (m) that a pair of stones found open keeps while they stay near the poses they
/// had then (x, y, theta of i and j): apart as long as the farthest any point of either has moved
/// since, |x - x0| + |y - y0| + |theta - theta0| R per stone (R its bounding radius), stays below
/// g. g = 0: none.
struct Gap {
  double g = 0.0, xi = 0.0, yi = 0.0, ti = 0.0, xj = 0.0, yj = 0.0, tj = 0.0;
};

/// A rigid map of i's frame into j's: q = R(c, s) p + (tx, ty).
struct Frame {
  double c, s, tx, ty;
};
/// The map from the frame of a particle at (xi, yi, thi) into that of one at (xj, yj, thj).
inline Frame relative_frame(double xi, double yi, double ci, double si, double xj, double yj, double cj, double sj) {
  const double dx = xi - xj, dy = yi - yj;
  // R(thi - thj) = R(-thj) R(thi)
  return {cj * ci + sj * si, cj * si - sj * ci, cj * dx + sj * dy, -sj * dx + cj * dy};
}

/// F_j at the surface point of i in the direction (c, sn) of i's frame.
template <int Ni, int Nj>
inline double depth_at(const Shape& si, const Shape& sj, const Frame& f, double c, double sn) {
  double px, py;
  surface<Ni>(si, c, sn, px, py);
  return potential<Nj>(sj, f.c * px - f.s * py + f.tx, f.s * px + f.c * py + f.ty);
}

/// The surface point of the parameter (c, sn) and its first and second derivatives with respect
/// to the parameter's angle phi. Polar angle: p = r u, u = (c, sn), r = S^(-1/n),
/// S = |c/a|^n + |sn/b|^n; with A = c/a, B = sn/b (A' = -sn/a, B' = c/b, A'' = -A, B'' = -B):
///   S' = n (|A|^(n-1) sgn(A) A' + |B|^(n-1) sgn(B) B'),
///   S'' = n (n-1) (|A|^(n-2) A'^2 + |B|^(n-2) B'^2) - n S,
///   (ln r)' = -S'/(n S), (ln r)'' = -(S'' S - S'^2)/(n S^2), r' = r (ln r)', r'' = r ((ln r)'' + (ln r)'^2),
///   p' = r' u + r u_perp, p'' = r'' u + 2 r' u_perp - r u  (u_perp = (-sn, c)).
/// Eccentric angle (N = 2): p = (a c, b sn), p' = (-a sn, b c), p'' = -p (r, r', r'' unused).
/// r0: a guess of r (N = 4; NaN: none). With e = 1 - r0^4 S below 1e-5, r = r0 (1 - e)^(-1/4) =
/// r0 (1 + e/4 + 5 e^2/32), its error below e^3/8 (1e-16), and 1/S = r^4: no root, no division.
/// The warm searches' guesses are the last step's radius along the same direction (e ~ 1e-13).
struct SurfaceJet {
  double p[2], d1[2], d2[2];
  double r, r1, r2;  // polar parameter: r(phi) and its two derivatives
};
template <int N>
inline void surface_derivatives(const Shape& s, double c, double sn, SurfaceJet& J,
                                double r0 = std::numeric_limits<double>::quiet_NaN()) {
  if constexpr (N == 2) {
    J.p[0] = s.a * c, J.p[1] = s.b * sn, J.d1[0] = -s.a * sn, J.d1[1] = s.b * c, J.d2[0] = -J.p[0], J.d2[1] = -J.p[1];
    J.r = J.r1 = J.r2 = 0.0;
  } else {
    const double n = exponent<N>(s), X = std::abs(c) * s.ia, Y = std::abs(sn) * s.ib;
    const double x2 = pow_n2<N>(X, n), y2 = pow_n2<N>(Y, n), x1 = x2 * X, y1 = y2 * Y;
    const double S = x1 * X + y1 * Y;
    double r, iS;
    const double r02 = r0 * r0, e = 1.0 - r02 * r02 * S;
    if (N == 4 && std::abs(e) < 1e-5) {
      r = r0 * (1.0 + e * (0.25 + e * (5.0 / 32.0)));
      iS = (r * r) * (r * r);
    } else {
      iS = 1.0 / S, r = root_n<N>(iS, n);  // one division
    }
    const double Ad = -sn * s.ia, Bd = c * s.ib;  // A', B'
    // S'/n and S''/n: the factor n of S', S'' cancels in (ln r)', (ln r)''
    const double S1 = std::copysign(x1, c) * Ad + std::copysign(y1, sn) * Bd;
    const double S2 = (n - 1.0) * (x2 * Ad * Ad + y2 * Bd * Bd) - S;
    const double e1 = S1 * iS, L1 = -e1, L2 = -(S2 * iS - n * e1 * e1);
    const double r1 = r * L1, r2 = r * (L2 + L1 * L1);
    J.r = r, J.r1 = r1, J.r2 = r2;
    J.p[0] = r * c, J.p[1] = r * sn;
    J.d1[0] = r1 * c - r * sn, J.d1[1] = r1 * sn + r * c;
    J.d2[0] = r2 * c - 2.0 * r1 * sn - r * c, J.d2[1] = r2 * sn + 2.0 * r1 * c - r * sn;
  }
}

/// g = F_j at i's surface point of the parameter (c, sn), and dg/dphi, d2g/dphi2:
///   g' = grad F . q',  g'' = q'^T H q' + grad F . q''  (q = R p + t in j's frame; H diagonal).
/// J: i's surface point and its derivatives there.
template <int Ni, int Nj>
inline double depth_derivatives(const Shape& si, const Shape& sj, const Frame& f, double c, double sn, double& g1,
                                double& g2, SurfaceJet& J, double r0 = std::numeric_limits<double>::quiet_NaN()) {
  surface_derivatives<Ni>(si, c, sn, J, r0);
  const double *p = J.p, *d1 = J.d1, *d2 = J.d2;
  const double qx = f.c * p[0] - f.s * p[1] + f.tx, qy = f.s * p[0] + f.c * p[1] + f.ty;
  const double q1x = f.c * d1[0] - f.s * d1[1], q1y = f.s * d1[0] + f.c * d1[1];
  const double q2x = f.c * d2[0] - f.s * d2[1], q2y = f.s * d2[0] + f.c * d2[1];
  const double n = exponent<Nj>(sj), U = std::abs(qx) * sj.ia, V = std::abs(qy) * sj.ib;
  const double u2 = pow_n2<Nj>(U, n), v2 = pow_n2<Nj>(V, n), u1 = u2 * U, v1 = v2 * V;
  const double Fx = std::copysign(n * sj.ia * u1, qx), Fy = std::copysign(n * sj.ib * v1, qy);
  const double Hxx = n * (n - 1.0) * sj.ia * sj.ia * u2, Hyy = n * (n - 1.0) * sj.ib * sj.ib * v2;
  g1 = Fx * q1x + Fy * q1y;
  g2 = Hxx * q1x * q1x + Hyy * q1y * q1y + Fx * q2x + Fy * q2y;
  return u1 * U + v1 * V - 1.0;
}
template <int Ni, int Nj>
inline double depth_derivatives(const Shape& si, const Shape& sj, const Frame& f, double c, double sn, double& g1,
                                double& g2) {
  SurfaceJet J;
  return depth_derivatives<Ni, Nj>(si, sj, f, c, sn, g1, g2, J);
}

/// Newton's step (rad) below which a search for the deepest point ends (dem.search_tolerance's
/// default): the error after the step is of order its square times g'''/g''.
inline constexpr double kSearchTolerance = 1e-4;

/// Search statistics (for the bench and the tests): calls, Newton iterations, fallbacks.
struct SearchCounters {
  long calls = 0, iterations = 0, cold = 0, fallbacks = 0;
};

namespace detail {
/// Golden-section search of g over [lo, hi] to 1e-10 rad; returns the argmin.
template <class G>
double golden(G g, double lo, double hi) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo), g1 = g(x1), g2 = g(x2);
  while (hi - lo > 1e-10) {
    if (g1 < g2)
      hi = x2, x2 = x1, g2 = g1, x1 = hi - r * (hi - lo), g1 = g(x1);
    else
      lo = x1, x1 = x2, g1 = g2, x2 = lo + r * (hi - lo), g2 = g(x2);
  }
  return 0.5 * (lo + hi);
}
}  // namespace detail

namespace detail {
/// Turn the unit vector (c, s) by t: a short Taylor series below 0.02 rad (error < 1e-13), then
/// one Newton step back onto the unit circle; no sincos on the search's usual small steps.
inline void turn(double& c, double& s, double t) {
  double ct, st;
  if (std::abs(t) < 2e-2) {
    const double t2 = t * t;
    ct = 1.0 - t2 * (0.5 - t2 * (1.0 / 24.0)), st = t * (1.0 - t2 * (1.0 / 6.0 - t2 * (1.0 / 120.0)));
  } else {
    ct = std::cos(t), st = std::sin(t);
  }
  const double c2 = c * ct - s * st, s2 = s * ct + c * st, k = 1.5 - 0.5 * (c2 * c2 + s2 * s2);
  c = c2 * k, s = s2 * k;
}
/// Largest turn of a warm start's prediction (rad): a contact point that moved as far over a step
/// is started from where it is (the prediction is for points that turn steadily).
inline constexpr double kMaxPrediction = 2e-2;
static_assert(kMaxPrediction <= 2e-2, "the paired path turns the prediction by turn()'s series, below 2e-2 rad");
/// The next step's warm start from a search that ended at the direction (c, sn) by the last step
/// `step` from the evaluation J (r0: the polar radius there), having turned by D since the last
/// contact point: that point's change over the step, D, taken again (the direction turned on by D,
/// its radius from J's series at step + D), so that a point turning steadily is found in one
/// Newton iteration. None (d = 0, the point itself) after a search from samples (`warm` false) or
/// for |D| >= kMaxPrediction.
inline WarmStart predicted(double c, double sn, double r0, double r, double r1, double r2, double step, double D,
                           bool warm) {
  if (!warm || !(std::abs(D) < kMaxPrediction)) return {c, sn, r0, 0.0};
  turn(c, sn, D);
  const double t = step + D;
  return {c, sn, r + t * (r1 + 0.5 * t * r2), D};
}
/// cos and sin of 2 pi k / 64, k = 0..63: the sampled starts.
struct Circle64 {
  double c[64], s[64];
  Circle64() {
    for (int k = 0; k < 64; ++k)
      c[k] = std::cos(2.0 * std::numbers::pi * k / 64), s[k] = std::sin(2.0 * std::numbers::pi * k / 64);
  }
};
inline const Circle64& circle64() {
  static const Circle64 table;
  return table;
}

}  // namespace detail

/// The point of i's surface deepest in j's potential, as the direction w = (cos phi, sin phi) of
/// its polar angle, and that potential. `w` holds the warm start (the last step's contact point;
/// none: 32 samples over the whole surface pick the start). Newton's method on dg/dphi = 0 with
/// the exact derivatives (depth_derivatives: one evaluation a step; the direction turned by the
/// step without sincos), steps at most 0.25 rad. Converged when the step is below `tol` (default 1e-4 rad; taken,
/// without evaluating again: the error after it is of order tol^2 g'''/g'', 1e-10 m on a 1 cm stone at 1e-4) or the
/// predicted decrease of g is below 1e-14 (a flat minimum: face on face, where g ~ phi^4 and the point is ill-defined
/// but the overlap is not). Not converged in 12 iterations, or a concave g on the way: the fallback samples 64 points
/// and refines the best bracket by golden section. `p` returns the surface point of w in i's frame: after a last step s
/// taken without evaluating, for N = 4 the radius from the evaluated one by its Taylor series, r + s r' + s^2 r''/2
/// (error below s^3 r'''/6, 2e-13 r''' for s < 1e-4 rad, 1e-14 m on a 1 cm stone, 2e-8 m at tol = 1e-2: no root, no
/// division); for N = 2 (a c, b s) exactly; for any other n by surface(). first > 0: the search's first iterations were
/// taken outside (contact_sq_sq's paired step); it goes on from w at iteration `first` (12: straight to the fallback).
template <int Ni, int Nj>
double deepest(const Shape& si, const Shape& sj, const Frame& f, WarmStart& w, double p[2],
               SearchCounters* count = nullptr, int first = 0, double tol = kSearchTolerance) {
  auto g_at = [&](double t) { return depth_at<Ni, Nj>(si, sj, f, std::cos(t), std::sin(t)); };
  const detail::Circle64& circle = detail::circle64();
  auto sample = [&](int stride) {  // the best of 64 / stride samples: its index
    double g_best = std::numeric_limits<double>::infinity();
    int best = 0;
    for (int k = 0; k < 64; k += stride)
      if (const double g = depth_at<Ni, Nj>(si, sj, f, circle.c[k], circle.s[k]); g < g_best) g_best = g, best = k;
    return best;
  };
  if (count) ++count->calls;
  double c = w.c, sn = w.s, r0 = w.r;  // r0: the guess of the polar radius at (c, sn)
  const bool warm = std::isfinite(c);
  double D = warm ? w.d : 0.0;  // the turn from the last contact point to (c, sn)
  if (!warm) {
    if (count) ++count->cold;
    const int k = sample(2);
    c = circle.c[k], sn = circle.s[k], r0 = std::numeric_limits<double>::quiet_NaN();
  }
  for (int it = first; it < 12; ++it) {
    if (count) ++count->iterations;
    double d1, d2;
    SurfaceJet J;
    const double g0 = depth_derivatives<Ni, Nj>(si, sj, f, c, sn, d1, d2, J, r0);
    if (!(d2 > 0.0)) break;
    const double step = std::clamp(-d1 / d2, -0.25, 0.25);
    if (!(std::abs(step) < tol) && 0.5 * std::abs(d1 * step) < 1e-14) {  // flat: stay
      w = {c, sn, J.r};
      p[0] = J.p[0], p[1] = J.p[1];
      return g0;
    }
    detail::turn(c, sn, step);
    r0 = J.r + step * (J.r1 + 0.5 * step * J.r2);  // N = 4: r at the new direction, to order step^3
    D += step;
    if (std::abs(step) < tol) {
      if constexpr (Ni == 2) {
        p[0] = si.a * c, p[1] = si.b * sn;
      } else if constexpr (Ni == 4) {
        p[0] = r0 * c, p[1] = r0 * sn;
      } else {
        surface<Ni>(si, c, sn, p[0], p[1]);
      }
      w = detail::predicted(c, sn, r0, J.r, J.r1, J.r2, step, D, warm);
      return g0 + 0.5 * d1 * step;  // the quadratic's minimum
    }
  }
  if (count) ++count->fallbacks;
  const double dt = 2.0 * std::numbers::pi / 64, best = dt * sample(1);
  const double phi = detail::golden(g_at, best - dt, best + dt);
  w = {std::cos(phi), std::sin(phi)};
  surface<Ni>(si, w.c, w.s, p[0], p[1]);
  if constexpr (Ni == 4) w.r = std::hypot(p[0], p[1]);
  return g_at(phi);
}

/// (dx, dy) / d, d = |(dx, dy)| (one division); (1, 0) when d = 0.
inline void unit_or_x(double dx, double dy, double d, double& ux, double& uy) {
  if (d > 0) {
    const double id = 1.0 / d;
    ux = dx * id, uy = dy * id;
  } else {
    ux = 1.0, uy = 0.0;
  }
}

namespace detail {
/// Where the first Newton iteration of deepest() leaves a search begun outside it: ended; to go
/// on from the turned direction (its second iteration); to the fallback (a concave g); or not run.
enum class Newton { kDone, kGoOn, kFallback, kNotRun };
/// The end of one Newton iteration of deepest() from the evaluation (g0, d1, d2, J) at (c, sn),
/// w, p and the returned potential g set exactly as deepest() sets them (w: the turned direction
/// when it goes on; unchanged for the fallback).
template <int N>
inline Newton newton_step(const Shape& s, double c, double sn, double g0, double d1, double d2, const SurfaceJet& J,
                          WarmStart& w, double p[2], double& g, double tol) {
  if (!(d2 > 0.0)) return Newton::kFallback;
  const double step = std::clamp(-d1 / d2, -0.25, 0.25);
  if (!(std::abs(step) < tol) && 0.5 * std::abs(d1 * step) < 1e-14) {  // flat: stay
    w = {c, sn, J.r}, p[0] = J.p[0], p[1] = J.p[1], g = g0;
    return Newton::kDone;
  }
  turn(c, sn, step);
  const double r0 = J.r + step * (J.r1 + 0.5 * step * J.r2), D = w.d + step;
  if (!(std::abs(step) < tol)) {
    w = {c, sn, r0, D};  // deepest() goes on from here, D the turn so far
    return Newton::kGoOn;
  }
  if constexpr (N == 2) {
    p[0] = s.a * c, p[1] = s.b * sn;
  } else {
    p[0] = r0 * c, p[1] = r0 * sn;
  }
  w = predicted(c, sn, r0, J.r, J.r1, J.r2, step, D, true);
  g = g0 + 0.5 * d1 * step;
  return Newton::kDone;
}

#if defined(__SSE2__)
/// The first Newton evaluation of both searches of a pair of n = 4 stones at once, i's point in
/// j's potential in lane 0 and j's in i's in lane 1 (SSE2, two doubles a register): the same
/// operations in the same order as depth_derivatives<4, 4> (so the same bits), half the
/// instructions, the two divisions and roots side by side.
using V2 = double __attribute__((vector_size(16)));
using V2i = long long __attribute__((vector_size(16)));
inline V2 v_abs(V2 x) { return (V2)((V2i)x & V2i{0x7fffffffffffffffLL, 0x7fffffffffffffffLL}); }
inline V2 v_copysign(V2 m, V2 s) {
  const V2i sign{static_cast<long long>(0x8000000000000000ULL), static_cast<long long>(0x8000000000000000ULL)};
  return (V2)(((V2i)m & ~sign) | ((V2i)s & sign));
}
inline V2 v_sqrt(V2 x) { return (V2)_mm_sqrt_pd((__m128d)x); }
/// turn() of both lanes by t, each |t| below 2e-2 (its series): the same operations.
[[gnu::always_inline]] inline void turn_pair(V2& c, V2& s, V2 t) {
  const V2 t2 = t * t;
  const V2 ct = 1.0 - t2 * (0.5 - t2 * (1.0 / 24.0)), st = t * (1.0 - t2 * (1.0 / 6.0 - t2 * (1.0 / 120.0)));
  const V2 c2 = c * ct - s * st, s2 = s * ct + c * st, k = 1.5 - 0.5 * (c2 * c2 + s2 * s2);
  c = c2 * k, s = s2 * k;
}

/// Lane k: the surface of shape s[k] at (c[k], sn[k]) (guess r0[k]) in the potential of o[k]
/// through the frame f[k]: g[k], d1[k], d2[k] and of the jets J[k] the point and r, r', r''.
[[gnu::always_inline]] inline void depth_derivatives_pair4(const Shape* const s[2], const Shape* const o[2],
                                                           const Frame* const f[2], const double c[2],
                                                           const double sn[2], const double r0[2], double g[2],
                                                           double d1[2], double d2[2], SurfaceJet J[2]) {
  constexpr double n = 4.0;
  const V2 C{c[0], c[1]}, Sn{sn[0], sn[1]}, ia{s[0]->ia, s[1]->ia}, ib{s[0]->ib, s[1]->ib};
  const V2 X = v_abs(C) * ia, Y = v_abs(Sn) * ib;
  const V2 x2 = X * X, y2 = Y * Y, x1 = x2 * X, y1 = y2 * Y;
  const V2 S = x1 * X + y1 * Y;
  const V2 R0{r0[0], r0[1]}, r02 = R0 * R0, e = 1.0 - r02 * r02 * S;
  V2 r = R0 * (1.0 + e * (0.25 + e * (5.0 / 32.0))), iS = (r * r) * (r * r);
  const V2i series = v_abs(e) < 1e-5;
  if (!(series[0] && series[1])) {  // a lane without a close guess: the root
    const V2 iSx = 1.0 / S, rx = v_sqrt(v_sqrt(iSx));
    iS = series ? iS : iSx, r = series ? r : rx;
  }
  const V2 Ad = -Sn * ia, Bd = C * ib;
  const V2 S1 = v_copysign(x1, C) * Ad + v_copysign(y1, Sn) * Bd;
  const V2 S2 = (n - 1.0) * (x2 * Ad * Ad + y2 * Bd * Bd) - S;
  const V2 e1 = S1 * iS, L1 = -e1, L2 = -(S2 * iS - n * e1 * e1);
  const V2 r1 = r * L1, r2 = r * (L2 + L1 * L1);
  const V2 p0 = r * C, p1 = r * Sn;
  const V2 d10 = r1 * C - r * Sn, d11 = r1 * Sn + r * C;
  const V2 d20 = r2 * C - 2.0 * r1 * Sn - r * C, d21 = r2 * Sn + 2.0 * r1 * C - r * Sn;
  const V2 fc{f[0]->c, f[1]->c}, fs{f[0]->s, f[1]->s}, tx{f[0]->tx, f[1]->tx}, ty{f[0]->ty, f[1]->ty};
  const V2 qx = fc * p0 - fs * p1 + tx, qy = fs * p0 + fc * p1 + ty;
  const V2 q1x = fc * d10 - fs * d11, q1y = fs * d10 + fc * d11;
  const V2 q2x = fc * d20 - fs * d21, q2y = fs * d20 + fc * d21;
  const V2 oa{o[0]->ia, o[1]->ia}, ob{o[0]->ib, o[1]->ib};
  const V2 U = v_abs(qx) * oa, W = v_abs(qy) * ob;
  const V2 u2 = U * U, w2 = W * W, u1 = u2 * U, w1 = w2 * W;
  const V2 Fx = v_copysign(n * oa * u1, qx), Fy = v_copysign(n * ob * w1, qy);
  const V2 Hxx = n * (n - 1.0) * oa * oa * u2, Hyy = n * (n - 1.0) * ob * ob * w2;
  const V2 G1 = Fx * q1x + Fy * q1y;
  const V2 G2 = Hxx * q1x * q1x + Hyy * q1y * q1y + Fx * q2x + Fy * q2y;
  const V2 G = u1 * U + w1 * W - 1.0;
  for (int k = 0; k < 2; ++k) {  // what the end of the iteration reads (newton_done)
    g[k] = G[k], d1[k] = G1[k], d2[k] = G2[k];
    J[k].p[0] = p0[k], J[k].p[1] = p1[k], J[k].r = r[k], J[k].r1 = r1[k], J[k].r2 = r2[k];
  }
}

/// relative_frame(i into j) in lane 0 and relative_frame(j into i) in lane 1: the same operations.
[[gnu::always_inline]] inline void relative_frames_pair(double xi, double yi, double ci, double si, double xj,
                                                        double yj, double cj, double sj, Frame& fij, Frame& fji) {
  const V2 X{xi, xj}, Y{yi, yj}, C{ci, cj}, S{si, sj}, Xo{xj, xi}, Yo{yj, yi}, Co{cj, ci}, So{sj, si};
  const V2 dx = X - Xo, dy = Y - Yo;
  const V2 fc = Co * C + So * S, fs = Co * S - So * C, tx = Co * dx + So * dy, ty = -So * dx + Co * dy;
  fij = {fc[0], fs[0], tx[0], ty[0]}, fji = {fc[1], fs[1], tx[1], ty[1]};
}

/// normal_and_radius<4> of lane k: shape s[k] at (x[k], y[k]), the same operations lane by lane.
[[gnu::always_inline]] inline void normal_and_radius_pair4(const Shape* const s[2], const double x[2],
                                                           const double y[2], double nx[2], double ny[2],
                                                           double rho[2]) {
  constexpr double n = 4.0;
  const V2 px{x[0], x[1]}, py{y[0], y[1]}, ia{s[0]->ia, s[1]->ia}, ib{s[0]->ib, s[1]->ib};
  const V2 X = v_abs(px) * ia, Y = v_abs(py) * ib, X2 = X * X, Y2 = Y * Y;
  const V2 gx = v_copysign(ia * X2 * X, px), gy = v_copysign(ib * Y2 * Y, py);
  const V2 hxx = (n - 1.0) * ia * ia * X2, hyy = (n - 1.0) * ib * ib * Y2;
  const V2 g2 = gx * gx + gy * gy, g = v_sqrt(g2);
  const V2 k = gy * gy * hxx + gx * gx * hyy, g3 = g2 * g;
  const V2 cap{kRhoCap * std::max(s[0]->a, s[0]->b), kRhoCap * std::max(s[1]->a, s[1]->b)};
  const V2i capped = !(k * cap > g3);
  const V2 t = 1.0 / (capped ? g : g * k), m = capped ? t : k * t;
  const V2 Nx = gx * m, Ny = gy * m, R = capped ? cap : g2 * g2 * t;
  nx[0] = Nx[0], nx[1] = Nx[1], ny[0] = Ny[0], ny[1] = Ny[1], rho[0] = R[0], rho[1] = R[1];
}

/// newton_step<4> of both lanes of depth_derivatives_pair4 (shape s[k] at (c[k], sn[k]), its
/// evaluation g0[k], d1[k], d2[k], J[k], warm start w[k]), the same operations lane by lane; where
/// both searches end at this step (a step below tol and the series' 2e-2 rad: nearly every warm
/// step) in the two lanes of a register, else by newton_step itself. w, p, g, st: as newton_step
/// sets them.
[[gnu::always_inline]] inline void newton_step_pair4(const Shape* const s[2], const double c[2], const double sn[2],
                                                     const double g0[2], const double d1[2], const double d2[2],
                                                     const SurfaceJet J[2], WarmStart* const w[2], double* const p[2],
                                                     double g[2], Newton st[2], double tol) {
  const V2 G0{g0[0], g0[1]}, G1{d1[0], d1[1]}, G2{d2[0], d2[1]};
  const V2 q = -G1 / G2, lo = V2{} - 0.25, hi = V2{} + 0.25;
  const V2 step = q < lo ? lo : hi < q ? hi : q;  // std::clamp
  const V2i usual = (G2 > 0.0) & (v_abs(step) < 2e-2);
  const V2i done = v_abs(step) < tol;
  if (!(usual[0] && usual[1] && done[0] && done[1])) {
    for (int k = 0; k < 2; ++k)
      st[k] = newton_step<4>(*s[k], c[k], sn[k], g0[k], d1[k], d2[k], J[k], *w[k], p[k], g[k], tol);
    return;
  }
  // turn() by the step (its series), then r there, the points, the quadratic's minimum, and
  // predicted() of both lanes: the same operations
  const V2 C{c[0], c[1]}, Sn{sn[0], sn[1]}, r{J[0].r, J[1].r}, r1{J[0].r1, J[1].r1}, r2{J[0].r2, J[1].r2};
  V2 Cn = C, Sn2 = Sn;
  turn_pair(Cn, Sn2, step);
  const V2 r0 = r + step * (r1 + 0.5 * step * r2), D = V2{w[0]->d, w[1]->d} + step;
  const V2 P0 = r0 * Cn, P1 = r0 * Sn2, G = G0 + 0.5 * G1 * step;
  const V2i ahead = v_abs(D) < kMaxPrediction;
  V2 Cp = Cn, Sp = Sn2;
  turn_pair(Cp, Sp, D);
  const V2 t = step + D, rp = r + t * (r1 + 0.5 * t * r2);
  for (int k = 0; k < 2; ++k) {
    *w[k] = ahead[k] ? WarmStart{Cp[k], Sp[k], rp[k], D[k]} : WarmStart{Cn[k], Sn2[k], r0[k], 0.0};
    p[k][0] = P0[k], p[k][1] = P1[k], g[k] = G[k], st[k] = Newton::kDone;
  }
}
#endif
}  // namespace detail

/// A separation (m) that the shapes i and j keep when the least potential of j on i's surface is
/// g >= 0 (contact_sq_sq's `open`): every point of i has j's gauge (F_j + 1)^(1/n) of at least
/// s = (1 + g)^(1/n), so i lies outside s K_j (K_j scaled about its centre), which holds
/// K_j + (s - 1) min(a, b) (K_j holds the disc of radius min(a, b) about its centre, n >= 2).
/// s - 1 without cancellation: g / ((s + 1)(s^2 + 1)) for n = 4, g / (s + 1) for n = 2; less a
/// millionth for round-off.
template <int N>
inline double open_gap(const Shape& sj, double g) {
  double s1;
  if constexpr (N == 4) {
    const double s = std::sqrt(std::sqrt(1.0 + g));
    s1 = g / ((s + 1.0) * (s * s + 1.0));
  } else if constexpr (N == 2) {
    s1 = g / (std::sqrt(1.0 + g) + 1.0);
  } else {
    s1 = std::expm1(std::log1p(g) / sj.n);
  }
  return s1 * std::min(sj.a, sj.b) * (1.0 - 1e-6);
}

/// A closed contact's geometry in the world frame.
struct ContactGeometry {
  double delta;               // m: overlap of the virtual contact circles, eq. (29)
  double nx, ny;              // unit normal from i to j: along the line of the circles' centres
  double mx, my;              // the point the force acts at: midpoint of the two contact points
  double pix, piy, pjx, pjy;  // the contact points of i (deepest in j) and of j (deepest in i)
  double rho_i, rho_j;        // m: curvature radii (capped)
};

/// Contact of the superquadrics i and j at (x, y, cos theta, sin theta); w_i, w_j hold and
/// return the warm starts (a kernel drops both when the pair's bounding circles or boxes are
/// apart, so that a pair that comes back starts from samples). Returns false (geometry untouched)
/// when i has no point inside j; then `open`, if given, receives the least potential of j found on
/// i's surface (>= 0).
template <int Ni, int Nj>
bool contact_sq_sq(const Shape& si, double xi, double yi, double ci, double s_i, const Shape& sj, double xj, double yj,
                   double cj, double s_j, WarmStart& w_i, WarmStart& w_j, ContactGeometry& g,
                   SearchCounters* count = nullptr, double tol = kSearchTolerance, double* open = nullptr) {
  Frame fij, fji;
#if defined(__SSE2__)
  if constexpr (Ni == 4 && Nj == 4) {
    detail::relative_frames_pair(xi, yi, ci, s_i, xj, yj, cj, s_j, fij, fji);
  } else
#endif
  {
    fij = relative_frame(xi, yi, ci, s_i, xj, yj, cj, s_j);
    fji = relative_frame(xj, yj, cj, s_j, xi, yi, ci, s_i);
  }
  double pi[2], pj[2];  // the contact points in their particles' frames
  // Both searches warm (most steps): their first Newton evaluations side by side; a search
  // that does not end after it goes on in deepest() from its second iteration or its fallback
  // (the same numbers as one deepest()).
  detail::Newton st_i = detail::Newton::kNotRun, st_j = detail::Newton::kNotRun;
  double g_i = 0.0, g_j = 0.0;  // (the first iteration turns w_i, w_j on as deepest() would)
#if defined(__SSE2__)
  if constexpr (Ni == 4 && Nj == 4) {
    if (std::isfinite(w_i.c) && std::isfinite(w_j.c)) {
      const Shape *own[2] = {&si, &sj}, *other[2] = {&sj, &si};
      const Frame* fr[2] = {&fij, &fji};
      const double c[2] = {w_i.c, w_j.c}, sn[2] = {w_i.s, w_j.s}, r0[2] = {w_i.r, w_j.r};
      double g0[2], d1[2], d2[2];
      SurfaceJet J[2];
      detail::depth_derivatives_pair4(own, other, fr, c, sn, r0, g0, d1, d2, J);
      WarmStart* v[2] = {&w_i, &w_j};
      double* p[2] = {pi, pj};
      double g[2];
      detail::Newton st[2];
      detail::newton_step_pair4(own, c, sn, g0, d1, d2, J, v, p, g, st, tol);
      st_i = st[0], st_j = st[1], g_i = g[0], g_j = g[1];
    }
  }
#endif
  // the iteration deepest() takes a search on at (0: from the start), -1: ended
  auto begun = [&](detail::Newton st) {
    if (st == detail::Newton::kNotRun) return 0;
    if (count) ++count->iterations, count->calls += st == detail::Newton::kDone;
    return st == detail::Newton::kDone ? -1 : st == detail::Newton::kGoOn ? 1 : 12;
  };
  if (const int k = begun(st_i); k >= 0) g_i = deepest<Ni, Nj>(si, sj, fij, w_i, pi, count, k, tol);
  if (g_i >= 0.0) {
    w_j = WarmStart{};  // j's point is not followed while the pair is open: stale when it closes
    if (open) {
      // i's warm start is the point found, without a prediction: the pair may skip steps now
      *open = g_i;
      if constexpr (Ni == 2) {
        w_i = {pi[0] * si.ia, pi[1] * si.ib, 0.0, 0.0};
      } else {
        const double r = std::hypot(pi[0], pi[1]);
        w_i = {pi[0] / r, pi[1] / r, r, 0.0};
      }
    }
    return false;
  }
  if (const int k = begun(st_j); k >= 0) g_j = deepest<Nj, Ni>(sj, si, fji, w_j, pj, count, k, tol);
  // Two convex shapes that overlap each have a point inside the other: a warm start that ends
  // outside followed a minimum that is no longer the deepest; search again from samples.
  if (g_j >= 0.0) {
    w_j = WarmStart{};
    deepest<Nj, Ni>(sj, si, fji, w_j, pj, count, 0, tol);
  }
  double nx[2], ny[2];        // the normals of i at pi and of j at pj, in their frames
  double cix, ciy, cjx, cjy;  // the centres of the virtual circles (world frame)
#if defined(__SSE2__)
  if constexpr (Ni == 4 && Nj == 4) {
    const Shape* own[2] = {&si, &sj};
    const double x[2] = {pi[0], pj[0]}, y[2] = {pi[1], pj[1]};
    double rho[2];
    detail::normal_and_radius_pair4(own, x, y, nx, ny, rho);
    g.rho_i = rho[0], g.rho_j = rho[1];
    // the contact points and the circles' centres in the world frame, i in lane 0, j in lane 1
    using detail::V2;
    const V2 X{xi, xj}, Y{yi, yj}, C{ci, cj}, S{s_i, s_j}, px{pi[0], pj[0]}, py{pi[1], pj[1]};
    const V2 Nx{nx[0], nx[1]}, Ny{ny[0], ny[1]}, R{rho[0], rho[1]};
    const V2 PX = X + C * px - S * py, PY = Y + S * px + C * py;
    const V2 CX = PX - R * (C * Nx - S * Ny), CY = PY - R * (S * Nx + C * Ny);
    g.pix = PX[0], g.piy = PY[0], g.pjx = PX[1], g.pjy = PY[1];
    cix = CX[0], ciy = CY[0], cjx = CX[1], cjy = CY[1];
  } else
#endif
  {
    g.rho_i = normal_and_radius<Ni>(si, pi[0], pi[1], nx[0], ny[0]);
    g.rho_j = normal_and_radius<Nj>(sj, pj[0], pj[1], nx[1], ny[1]);
    g.pix = xi + ci * pi[0] - s_i * pi[1], g.piy = yi + s_i * pi[0] + ci * pi[1];
    cix = g.pix - g.rho_i * (ci * nx[0] - s_i * ny[0]), ciy = g.piy - g.rho_i * (s_i * nx[0] + ci * ny[0]);
    g.pjx = xj + cj * pj[0] - s_j * pj[1], g.pjy = yj + s_j * pj[0] + cj * pj[1];
    cjx = g.pjx - g.rho_j * (cj * nx[1] - s_j * ny[1]), cjy = g.pjy - g.rho_j * (s_j * nx[1] + cj * ny[1]);
  }
  const double dx = cjx - cix, dy = cjy - ciy, d = std::sqrt(dx * dx + dy * dy);
  g.delta = g.rho_i + g.rho_j - d;
  unit_or_x(dx, dy, d, g.nx, g.ny);
  g.mx = 0.5 * (g.pix + g.pjx), g.my = 0.5 * (g.piy + g.pjy);
  return true;
}

/// Contact of the superquadric i with the disc (xj, yj, R): i's point closest to the disc's
/// centre (deepest in its potential), its circle of curvature against the disc itself.
template <int Ni>
bool contact_sq_disc(const Shape& si, double xi, double yi, double ci, double s_i, double xj, double yj, double R,
                     WarmStart& w_i, ContactGeometry& g, SearchCounters* count = nullptr,
                     double tol = kSearchTolerance) {
  const double iR = 1.0 / R;
  const Shape disc{R, R, 2.0, iR, iR};
  const Frame f = relative_frame(xi, yi, ci, s_i, xj, yj, 1.0, 0.0);
  double p[2];
  if (deepest<Ni, 2>(si, disc, f, w_i, p, count, 0, tol) >= 0.0) return false;
  double nx, ny;
  g.rho_i = normal_and_radius<Ni>(si, p[0], p[1], nx, ny);
  g.rho_j = R;
  g.pix = xi + ci * p[0] - s_i * p[1], g.piy = yi + s_i * p[0] + ci * p[1];
  const double cix = g.pix - g.rho_i * (ci * nx - s_i * ny), ciy = g.piy - g.rho_i * (s_i * nx + ci * ny);
  const double dx = xj - cix, dy = yj - ciy, d = std::sqrt(dx * dx + dy * dy);
  g.delta = g.rho_i + R - d;
  unit_or_x(dx, dy, d, g.nx, g.ny);
  g.pjx = xj - R * g.nx, g.pjy = yj - R * g.ny;
  g.mx = 0.5 * (g.pix + g.pjx), g.my = 0.5 * (g.piy + g.pjy);
  return true;
}

/// Contact of the superquadric i with a wall through the point (qx, qy) with the unit normal
/// (nx, ny) pointing from i's centre into the wall: i's support point in that direction,
/// delta = its depth past the wall; the force at the midpoint of it and its foot on the wall.
template <int Ni>
bool contact_sq_wall(const Shape& si, double xi, double yi, double ci, double s_i, double qx, double qy, double nx,
                     double ny, ContactGeometry& g) {
  double px, py;
  support<Ni>(si, ci * nx + s_i * ny, -s_i * nx + ci * ny, px, py);  // the normal in i's frame
  g.pix = xi + ci * px - s_i * py, g.piy = yi + s_i * px + ci * py;
  g.delta = (g.pix - qx) * nx + (g.piy - qy) * ny;
  if (!(g.delta > 0.0)) return false;
  g.nx = nx, g.ny = ny;
  g.pjx = g.pix - g.delta * nx, g.pjy = g.piy - g.delta * ny;
  g.mx = 0.5 * (g.pix + g.pjx), g.my = 0.5 * (g.piy + g.pjy);
  g.rho_i = g.rho_j = std::numeric_limits<double>::infinity();
  return true;
}

}  // namespace dem::sq
