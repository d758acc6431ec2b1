// Piecewise-linear interface reconstruction (PLIC) in a rectangle.
//
// In a cell of size w x h with local coordinates (x, y) in [0, w] x [0, h], the water is the half
// plane  n1 x + n2 y <= alpha,  n = (n1, n2) pointing from water to air. The area formula and its
// inverse are the 2-D case of Scardovelli & Zaleski (2000), "Analytical relations connecting linear
// interfaces and volume fractions in rectangular grids", J. Comput. Phys. 164:228-237: exact on any
// rectangle, so non-uniform cells need no special treatment. Units: lengths in m, areas in m^2.
#pragma once

namespace flume::plic {

/// Water area of the half plane n1 x + n2 y <= alpha inside [0, w] x [0, h].
double area(double n1, double n2, double alpha, double w, double h);

/// The alpha for which area(n1, n2, alpha, w, h) = F w h, 0 <= F <= 1.
double intercept(double n1, double n2, double F, double w, double h);

/// Water area of the same half plane inside the sub-rectangle [x0, x1] x [y0, y1] of the cell.
inline double area_in(double n1, double n2, double alpha, double x0, double x1, double y0, double y1) {
  return area(n1, n2, alpha - n1 * x0 - n2 * y0, x1 - x0, y1 - y0);
}

}  // namespace flume::plic
