// Prescribed external forces on rigid bodies: F(t) = (Fx, Fy, M) from a constant part and a
// piecewise-linear history (a table in the case file or a CSV), M about the body's centre of
// gravity, counter-clockwise positive. Stands in for the fluid force until the flume is coupled.
// Units: N, N, N m per thickness. Stability: none of its own (a force, not a stiffness).
#pragma once
#include "model.hpp"

namespace dem {

/// Add each body's prescribed force at time t to its accumulators; remember it for output.
void add_body_forcing(Bodies& b, double t);

}  // namespace dem
