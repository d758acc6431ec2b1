// From a validated case file to the solver's Scene: materials, pair laws, discs, walls and
// rigid bodies (keys declared in schema.cpp). Input errors name the key and its line.
#pragma once
#include <optional>

#include "cosim/case.hpp"
#include "model.hpp"
#include "mound.hpp"
#include "panels.hpp"

namespace dem {

struct CaseScene {
  Scene scene;
  int caisson = -1;                   // the body with role = "caisson" (-1: none)
  std::optional<MoundProfile> mound;  // dem.mound.model = "rigid": the foundation's profile
  std::vector<Panel> panels;  // the caisson's panels ([dem.panels]) as drawn (the flume's); empty without an outline
  std::vector<Panel> body_panels;  // the same where the caisson starts (moved with it to a pack's settled pose)
  std::string panels_from;         // how they were made, for messages
  double panel_cell = 0.02;        // m: the larger of dem.panels.dx, dy
  std::vector<std::string> notes;  // derived numbers to log at start (the model wave's forces)
  std::string dt_policy;
  double dt_safety = 0.2;
  double overlap_warning = 0.05;
  double initial_overlap_limit = 0.05;
};

CaseScene scene_from_case(const cosim::Case& c);
/// The case's settings, materials and pair laws only (no particles, walls or bodies); `kinds`
/// gets each material's kind.
Scene laws_from_case(const cosim::Case& c, std::vector<std::string>* kinds = nullptr);
/// The index of the material named by `key` (c.fail when unknown).
int case_material(const cosim::Case& c, const Scene& s, const std::string& key);
/// [dem.mound] as a profile (checked: crest above base).
MoundProfile mound_from_case(const cosim::Case& c);

}  // namespace dem
