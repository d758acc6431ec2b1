// Momentum terms: each adds its acceleration to the predictor and states its stability limit.
//
//   u* = u^n + dt sum_terms a_term(u^n),   then the projection removes div u*.
//
// The predictor runs the terms a case registers, in order; a term a case does not use is never
// constructed. Later terms (porous drag, wave source, damping zone, moving walls) plug in here.
#pragma once
#include <limits>
#include <memory>
#include <vector>

#include "config.hpp"

namespace flume {

struct Grid;

class Flume;

class MomentumTerm {
 public:
  virtual ~MomentumTerm() = default;
  virtual const char* name() const = 0;
  /// Largest stable dt for this term in the current state (s); infinity when it sets no limit.
  virtual double max_dt(const Flume&) const { return std::numeric_limits<double>::infinity(); }
  /// Whether the term is scaled by gamma / lambda in a porous zone (flume/porous.hpp): all but
  /// advection, whose inertia is the lambda on both sides of the equation.
  virtual bool scaled_in_pores() const { return true; }
  /// Add this term's acceleration (m/s^2) at every x-face to au and every y-face to av.
  virtual void add(const Flume& f, std::vector<double>& au, std::vector<double>& av) = 0;
};

std::unique_ptr<MomentumTerm> make_advection();                                                    // advection.cpp
std::unique_ptr<MomentumTerm> make_viscosity();                                                    // viscosity.cpp
std::unique_ptr<MomentumTerm> make_gravity();                                                      // gravity.cpp
std::unique_ptr<MomentumTerm> make_damping(const Grid& g, const std::vector<DampingZone>& zones);  // damping.cpp

}  // namespace flume
