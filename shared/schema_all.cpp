// The one schema of the product: each part declares its keys in its own file.
#include "cosim/case.hpp"

namespace cosim {
void declare_run_keys(Schema& s);
void declare_flume_keys(Schema& s);     // flume/schema.cpp
void declare_dem_keys(Schema& s);       // dem/schema.cpp
void declare_coupling_keys(Schema& s);  // coupler/schema.cpp

const Schema& full_schema() {
  static const Schema schema = [] {
    Schema s;
    declare_run_keys(s);
    declare_flume_keys(s);
    declare_dem_keys(s);
    declare_coupling_keys(s);
    return s;
  }();
  return schema;
}

}  // namespace cosim
