// Keys of the [dem] section of a case file.
#include "cosim/case.hpp"

namespace cosim {

void declare_dem_keys(Schema& s) {
  s.section("dem", "The dem solver.");
}

}  // namespace cosim
