// The caisson's added mass against its own mass, estimated from the case before a coupled run
// (REFERENCES.md 4.2): the impulsive pressure on a rigid vertical wall of wetted height h'
// accelerating into water of depth h' gives 0.54275 rho h'^2 per face, so a caisson with water on
// both faces has the horizontal added mass
//
//   M_a = 28 zeta(3) / pi^3 rho h'^2 = 1.0855 rho h'^2   (kg per metre of width)
//
// with h' the still level less the caisson's base (the top if the caisson is under water). The
// formula assumes a long, flat bed at the caisson's base on both sides and no mound; the water
// squeezed through a porous crest when the caisson moves vertically is not in it. With M_a / m
// above 1 an explicit exchange without coupling.added_mass is unstable (README, the coupler:
// stability); the implicit scheme is not limited by it.
#pragma once
#include <optional>
#include <string>

#include "cosim/case.hpp"

namespace coupler {

struct AddedMass {
  double wet_height = 0;  // h' (m)
  double density = 0;     // rho of the flume's water (kg/m^3)
  double added = 0;       // M_a (kg/m)
  double mass = 0;        // the DEM caisson's mass per metre (kg/m)
  double ratio() const { return added / mass; }
};

/// 28 zeta(3) / pi^3 (REFERENCES.md 4.2).
inline constexpr double kAddedMassCoefficient = 1.0855;

/// The estimate from the case's flume.caisson.polygon, still level (flume.still_level, else
/// flume.initial.level), flume.water.density and the DEM's caisson body (dem.body[] with role
/// "caisson": its mass per dem.thickness); none when the case lacks one of them, or the caisson is
/// dry.
std::optional<AddedMass> estimate_added_mass(const cosim::Case& c);

/// The start-up log line: the formula, its numbers and what the ratio means for the scheme.
std::string describe(const AddedMass& a, const std::string& scheme, double coupling_added_x);

}  // namespace coupler
