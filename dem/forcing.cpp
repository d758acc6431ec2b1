#include "forcing.hpp"

namespace dem {

void add_body_forcing(Bodies& b, double t) {
  for (std::size_t k = 0; k < b.size(); ++k) {
    double Fx, Fy, M;
    b.forcing[k].at(t, Fx, Fy, M);
    b.ext_fx[k] = Fx, b.ext_fy[k] = Fy, b.ext_m[k] = M;
    b.fx[k] += Fx, b.fy[k] += Fy, b.torque[k] += M;
  }
}

}  // namespace dem
