#include "added_mass.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace coupler {

std::optional<AddedMass> estimate_added_mass(const cosim::Case& c) {
  if (!c.has("flume.caisson.polygon") || !c.has("dem")) return std::nullopt;
  const double level = c.has("flume.still_level")     ? c.real("flume.still_level")
                       : c.has("flume.initial.level") ? c.real("flume.initial.level")
                                                      : -1e300;
  if (level == -1e300) return std::nullopt;
  double base = 1e300, top = -1e300;
  for (const auto& v : c.table("flume.caisson.polygon")) base = std::min(base, v[1]), top = std::max(top, v[1]);
  AddedMass a;
  a.wet_height = std::min(level, top) - base;
  if (!(a.wet_height > 0)) return std::nullopt;
  for (std::size_t k = 0; k < c.count("dem.body"); ++k) {
    const cosim::Case b = c.item("dem.body", k);
    if (b.text("role") == "caisson" && b.has("mass")) a.mass = b.real("mass") / c.real("dem.thickness");
  }
  if (!(a.mass > 0)) return std::nullopt;  // no caisson body, or its mass from its members' density
  a.density = c.real("flume.water.density");
  a.added = kAddedMassCoefficient * a.density * a.wet_height * a.wet_height;
  return a;
}

std::string describe(const AddedMass& a, const std::string& scheme, double coupling_added_x) {
  std::string meaning;
  if (scheme == "implicit")
    meaning = "the implicit scheme is not limited by it";
  else if (a.ratio() <= 1)
    meaning = fmt::format(
        "below 1 in still water; waves breaking on the front face raise it (the paper's case: about 300 kg/m, "
        "README coupler), which coupling.added_mass[0] = {:g} guards against",
        coupling_added_x);
  else
    meaning = fmt::format(
        "above 1: the explicit exchange is unstable horizontally unless coupling.added_mass[0] = {:g} exceeds "
        "(M_a - m) / 2 = {:.3g} kg/m; coupling.scheme = \"implicit\" needs no added mass",
        coupling_added_x, (a.added - a.mass) / 2);
  return fmt::format(
      "added mass (REFERENCES.md 4.2, horizontal, water on both faces to h' = {:.4g} m): M_a = 1.0855 rho h'^2 = "
      "{:.4g} kg/m against the caisson's m = {:.4g} kg/m: M_a / m = {:.3g}, {} (the water squeezed through a porous "
      "crest adds more vertically, not in the estimate)",
      a.wet_height, a.added, a.mass, a.ratio(), meaning);
}

}  // namespace coupler
