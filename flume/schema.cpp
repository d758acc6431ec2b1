// Keys of the [flume] section of a case file.
#include "cosim/case.hpp"

namespace cosim {

void declare_flume_keys(Schema& s) {
  s.section("flume", "The flume solver.");
}

}  // namespace cosim
