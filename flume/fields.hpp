// The flume's hot state: structure of arrays on the MAC grid (grid.hpp gives the indexing).
#pragma once
#include <vector>

namespace flume {

struct Fields {
  // cells (nx ny)
  std::vector<double> F;       // water volume fraction of the cell's open area, 0..1
  std::vector<double> p;       // pressure (Pa, gauge: 0 at an open top, else the initial hydrostatic level)
  std::vector<double> rho;     // density, F rho_w + (1 - F) rho_a (kg/m^3)
  std::vector<double> mu;      // dynamic viscosity, F mu_w + (1 - F) mu_a, plus rho nu_t (Pa s)
  std::vector<double> nut;     // eddy viscosity (m^2/s); empty: laminar, no turbulence model constructed
  std::vector<double> p_last;  // the pressure a step before p (the pressure solve's guess extrapolates); empty: none
  // x-faces ((nx+1) ny) and y-faces (nx (ny+1))
  std::vector<double> u, v;          // velocity (m/s)
  std::vector<double> rho_u, rho_v;  // face densities, from the two adjacent cells
};

}  // namespace flume
