#include "model.hpp"

#include <algorithm>
#include <numbers>

#include "superquadric.hpp"

namespace dem {

std::size_t Particles::add(double x0, double y0, double r, double m, int mat, std::uint8_t fl, int body_id) {
  const bool fixed = fl & kFixed;
  x.push_back(x0), y.push_back(y0), theta.push_back(0);
  vx.push_back(0), vy.push_back(0), omega.push_back(0);
  fx.push_back(0), fy.push_back(0), torque.push_back(0);
  radius.push_back(r);
  mass.push_back(m);
  const bool member = body_id >= 0;
  inv_mass.push_back(fixed || member ? 0.0 : 1.0 / m);
  inv_inertia.push_back(fixed || member || (fl & kLockRotation) ? 0.0 : 2.0 / (m * r * r));
  material.push_back(mat);
  body.push_back(body_id);
  flags.push_back(fl);
  if (!shapes.of_particle.empty()) shapes.of_particle.push_back(-1);
  return x.size() - 1;
}

void ForceHistory::at(double time, double& Fx, double& Fy, double& M) const {
  Fx = fx, Fy = fy, M = moment;
  if (t.empty() || time < t.front() || time > t.back()) return;
  const auto hi = std::upper_bound(t.begin(), t.end(), time);
  if (hi == t.end()) {  // time == t.back()
    Fx += hx.back(), Fy += hy.back(), M += hm.back();
    return;
  }
  const std::size_t k = static_cast<std::size_t>(hi - t.begin());
  const double w = (time - t[k - 1]) / (t[k] - t[k - 1]);
  Fx += (1 - w) * hx[k - 1] + w * hx[k];
  Fy += (1 - w) * hy[k - 1] + w * hy[k];
  M += (1 - w) * hm[k - 1] + w * hm[k];
}

int Scene::material_index(const std::string& n) const {
  for (std::size_t k = 0; k < materials.size(); ++k)
    if (materials[k].name == n) return static_cast<int>(k);
  return -1;
}

int Scene::add_material(const std::string& n, double density) {
  materials.push_back({n, density});
  return static_cast<int>(materials.size()) - 1;
}

std::size_t Scene::add_disc(double x, double y, double d, int mat, std::uint8_t flags) {
  const double r = 0.5 * d;
  const double m = materials[static_cast<std::size_t>(mat)].density * std::numbers::pi * r * r * settings.thickness;
  const std::size_t i = particles.add(x, y, r, m, mat, flags);
  bodies.member_dx.push_back(0), bodies.member_dy.push_back(0), bodies.member_dtheta.push_back(0);
  return i;
}

std::size_t Scene::add_superquadric(double x, double y, double theta, double a, double b, double n, int mat,
                                    std::uint8_t fl) {
  const double rho = materials[static_cast<std::size_t>(mat)].density * settings.thickness;
  const double A = sq::area(a, b, n), m = rho * A;
  const std::size_t i = particles.add(x, y, sq::bounding_radius(a, b, n), m, mat, fl);
  Particles& p = particles;
  p.theta[i] = theta;
  if (p.inv_inertia[i] > 0) p.inv_inertia[i] = 1.0 / (rho * sq::polar_moment(a, b, n));
  SuperquadricShapes& S = p.shapes;
  if (S.of_particle.empty()) S.of_particle.assign(p.size(), -1);
  S.of_particle[i] = static_cast<int>(S.size());
  S.particle.push_back(static_cast<int>(i));
  S.a.push_back(a), S.b.push_back(b), S.n.push_back(n), S.area.push_back(A);
  S.ia.push_back(1.0 / a), S.ib.push_back(1.0 / b), S.cls.push_back(n == 2.0 ? 1 : n == 4.0 ? 2 : 0);
  bodies.member_dx.push_back(0), bodies.member_dy.push_back(0), bodies.member_dtheta.push_back(0);
  return i;
}

int Scene::add_body(const std::string& n, const std::vector<double>& mx, const std::vector<double>& my,
                    const std::vector<double>& md, int mat, double mass, double cx, double cy, double inertia) {
  const int b = static_cast<int>(bodies.size());
  Bodies& B = bodies;
  B.x.push_back(cx), B.y.push_back(cy), B.theta.push_back(0);
  B.vx.push_back(0), B.vy.push_back(0), B.omega.push_back(0);
  B.fx.push_back(0), B.fy.push_back(0), B.torque.push_back(0);
  B.mass.push_back(mass), B.inertia.push_back(inertia), B.lock_rotation.push_back(0);
  B.prescribed.emplace_back();
  B.forcing.emplace_back();
  B.ext_fx.push_back(0), B.ext_fy.push_back(0), B.ext_m.push_back(0);
  B.name.push_back(n);
  B.first_member.push_back(static_cast<int>(particles.size()));
  B.member_count.push_back(static_cast<int>(mx.size()));
  const double rho = materials[static_cast<std::size_t>(mat)].density;
  for (std::size_t k = 0; k < mx.size(); ++k) {
    const double r = 0.5 * md[k];
    particles.add(mx[k], my[k], r, rho * std::numbers::pi * r * r * settings.thickness, mat, 0, b);
    B.member_dx.push_back(mx[k] - cx), B.member_dy.push_back(my[k] - cy), B.member_dtheta.push_back(0);
  }
  return b;
}

}  // namespace dem
