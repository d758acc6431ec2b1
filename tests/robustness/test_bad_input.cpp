// Bad input, as a suite: each class feeds one executable (flume, dem, coupler) a bad case, a bad
// file the case names, or a bad command line, and checks the exit code (2: bad input) and the
// fragments the message must hold (file:line, the key, the value, what is allowed).
// Every message of an exit-2 class must also be free of the HDF5 library's own error stack and
// of "internal" errors. README "Tests" lists the classes.
//
// Placeholders in the case text, the overrides, the extra files, --out and the fragments:
// {dir} the class's own scratch folder, {src} the source tree.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "../common/run_command.hpp"
#include "cosim/h5.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSrc = COSIM_SOURCE_DIR, kBin = COSIM_BIN_DIR;
const fs::path kScratch = fs::temp_directory_path() / ("cosim_bad_input_" + std::to_string(getpid()));

struct BadInput {
  std::string name{};
  std::string exe{};                                         // flume, dem, coupler
  std::string base{};                                        // a shipped case under cases/, or empty: `text` is it
  std::string text{};                                        // the case, written to {dir}/case.toml
  std::vector<std::string> sets{};                           // --set KEY=VALUE
  int code = -1;                                             // expected exit status
  std::vector<std::string> fragments{};                      // the message holds each
  std::vector<std::pair<std::string, std::string>> files{};  // more files in {dir}: name, content
  std::function<void(const fs::path&)> prepare{};            // files that need code (HDF5), given {dir}
  std::string case_path{};                                   // instead of the case: another path
  std::string out{};                                         // --out (default {dir}/out.h5, coupler {dir}/run)
  std::string replay{};                                      // dem: --replay FILE.h5
  std::string command{"run"};                                // dem: run or pack
};

std::string expand(std::string s, const fs::path& dir) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"{dir}", dir.string()}, {"{src}", kSrc}})
    for (std::size_t at; (at = s.find(from)) != std::string::npos;) s.replace(at, from.size(), to);
  return s;
}

std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void write(const fs::path& p, const std::string& content) { std::ofstream(p, std::ios::binary) << content; }

/// Text with NUL bytes in it, from a literal.
template <std::size_t N>
std::string bytes(const char (&s)[N]) {
  return std::string(s, N - 1);
}

// ---- HDF5 files for dem.particles.file, written with the product's own writer ---------------

/// A dem.h5 of one disc at (x, y), d 0.03 m, material index `mat`, the materials "rubble,wall".
void dem_h5(const fs::path& p, double x, double y, double mat = 0, std::vector<double> shape = {0.015, 0.015, 2.0}) {
  cosim::h5::File f(p.string(), "# test");
  const std::vector<double> state{x, y, 0.0};
  const std::vector<std::int64_t> body{-1}, material{static_cast<std::int64_t>(mat)};
  f.write("/particles/shape", shape, {1, 3});
  f.write("/particles/body", body);
  f.write("/particles/material", material);
  f.attribute("/particles", "materials", "rubble,wall");
  f.write("/particles/state", state, {1, 1, 3});
}

/// A valid dem.h5, cut to half its size.
void truncated_h5(const fs::path& dir) {
  const fs::path p = dir / "start.h5";
  dem_h5(p, 0.0, 0.1);
  fs::resize_file(p, fs::file_size(p) / 2);
}

/// A file in the layout of flume.h5 (no /particles).
void flume_like_h5(const fs::path& dir) {
  cosim::h5::File f((dir / "flume.h5").string(), "# test");
  const std::vector<double> xf{0.0, 0.5, 1.0};
  f.write("/grid/xf", xf);
  f.write("/grid/yf", xf);
}

/// A flume.h5 /interface of the sliding block's caisson (80 panels: front, bottom, back, top at
/// 0.02 m) at the times 0 and 2 s, pressure `p` on every panel (`p_bad` on panel 7 at the second
/// time).
void interface_h5(const fs::path& dir, double p_bad) {
  cosim::h5::File f((dir / "flume.h5").string(), "# test");
  std::vector<double> panels;
  for (int k = 0; k < 20; ++k) panels.insert(panels.end(), {0.0, 0.39 - 0.02 * k, -1.0, 0.0, 0.02});
  for (int k = 0; k < 20; ++k) panels.insert(panels.end(), {0.01 + 0.02 * k, 0.0, 0.0, -1.0, 0.02});
  for (int k = 0; k < 20; ++k) panels.insert(panels.end(), {0.4, 0.01 + 0.02 * k, 1.0, 0.0, 0.02});
  for (int k = 0; k < 20; ++k) panels.insert(panels.end(), {0.39 - 0.02 * k, 0.4, 0.0, 1.0, 0.02});
  std::vector<double> time{0.0, 2.0}, pressure(160, 100.0);
  pressure[87] = p_bad;
  f.write("/interface/panels", panels, {80, 5});
  f.write("/interface/time", time);
  f.write("/interface/pressure", pressure, {2, 80});
}

/// /particles/state of 2 discs where /particles/shape has 1.
void wrong_dims_h5(const fs::path& dir) {
  cosim::h5::File f((dir / "start.h5").string(), "# test");
  const std::vector<double> shape{0.015, 0.015, 2.0}, state{0, 0.1, 0, 1, 0.1, 0};
  const std::vector<std::int64_t> one{0};
  f.write("/particles/shape", shape, {1, 3});
  f.write("/particles/body", one);
  f.write("/particles/material", one);
  f.attribute("/particles", "materials", "rubble");
  f.write("/particles/state", state, {1, 2, 3});
}

// ---- the classes -----------------------------------------------------------------------------

const std::string kDamBreak = "verification/dambreak.toml";        // flume only
const std::string kHydrostatic = "verification/hydrostatic.toml";  // flume only, still water
const std::string kRestitution = "verification/restitution.toml";  // DEM only: discs and a wall
const std::string kSliding = "verification/sliding_block.toml";    // DEM only: the caisson body
const std::string kIncline = "verification/incline.toml";          // DEM only: two named clumps
const std::string kPaper = "takayama2004.toml";                    // both sides

/// A DEM case whose discs come from `file`, over a wall, without gravity.
std::string particles_case(const std::string& file) {
  return "[run]\nend_time = 0.001\n\n[dem]\ngravity = [0.0, 0.0]\n\n[dem.particles]\nfile = \"" + file +
         "\"\n\n[[dem.wall]]\npoints = [-1.0, 0.0, 1.0, 0.0]\n";
}

/// The dam break, run for 1 ms, with more keys (from line 4 on).
std::string on_dambreak(const std::string& more) {
  return "base = \"{src}/cases/verification/dambreak.toml\"\n[run]\nend_time = 0.001\n" + more;
}

/// A caisson on a wall pushed by the force history in force.csv.
const std::string kForceFileCase =
    "[run]\nend_time = 0.001\n[dem]\n[[dem.wall]]\npoints = [-1.0, 0.0, 1.0, 0.0]\n[[dem.body]]\nmass = 280.0\n"
    "force_file = \"force.csv\"\n";

std::vector<BadInput> classes() {
  const int kBad = 2;
  return {
      // -- the case file as text
      {.name = "toml_syntax",
       .exe = "flume",
       .text = "[run]\nend_time = 0.001\n[flume.grid\n",
       .code = kBad,
       .fragments = {"case.toml:3:", "TOML syntax error"}},
      {.name = "toml_nul_bytes",
       .exe = "dem",
       .text = bytes("[run]\nend_time = 0.001\n\0\0\x01\x02[dem]\n"),
       .code = kBad,
       .fragments = {"case.toml:3:1: a NUL byte: this is not a text file"}},
      {.name = "toml_not_utf8",
       .exe = "flume",
       .text = "# Ma\xefs, caf\xe9\n[run]\nend_time = 0.001\n",
       .code = kBad,
       .fragments = {"case.toml:1:5: byte 0xef is not UTF-8"}},
      {.name = "toml_duplicate_key",
       .exe = "coupler",
       .text = "[run]\nend_time = 0.001\nend_time = 0.002\n",
       .code = kBad,
       .fragments = {"case.toml:3:", "TOML syntax error", "already exists"}},
      {.name = "case_missing",
       .exe = "flume",
       .code = kBad,
       .fragments = {"{dir}/nothere.toml: cannot open the case file"},
       .case_path = "{dir}/nothere.toml"},
      {.name = "case_is_folder",
       .exe = "dem",
       .code = kBad,
       .fragments = {"{dir}: a folder, not a case file"},
       .case_path = "{dir}"},
      {.name = "base_missing",
       .exe = "flume",
       .text = "base = \"nothere.toml\"\n[run]\nend_time = 0.001\n",
       .code = kBad,
       .fragments = {"case.toml:1: base = \"nothere.toml\": cannot open {dir}/nothere.toml"}},
      {.name = "base_cycle",
       .exe = "flume",
       .text = "base = \"other.toml\"\n",
       .code = kBad,
       .fragments =
           {"other.toml:1: base = \"case.toml\": a cycle of base cases: {dir}/case.toml -> {dir}/other.toml -> "
            "{dir}/case.toml"},
       .files = {{"other.toml", "base = \"case.toml\"\n"}}},
      {.name = "unknown_key",
       .exe = "flume",
       .text = on_dambreak("[flume.grid]\nrefin = 2\n"),
       .code = kBad,
       .fragments = {"case.toml:5: unknown key 'flume.grid.refin' (did you mean 'flume.grid.refine'?)"}},
      {.name = "unknown_key_set",
       .exe = "dem",
       .base = kRestitution,
       .sets = {"dem.gravty=[0.0, 0.0]"},
       .code = kBad,
       .fragments = {"--set dem.gravty=[0.0, 0.0]: unknown key 'dem.gravty' (did you mean 'dem.gravity'?)"}},
      {.name = "unknown_section",
       .exe = "coupler",
       .text = "[run]\nend_time = 0.001\n[flume.porus]\nporosity = 0.4\n",
       .code = kBad,
       .fragments = {"case.toml:3: unknown key 'flume.porus'"}},
      {.name = "wrong_type",
       .exe = "flume",
       .text = on_dambreak("[flume.grid]\nrefine = \"two\"\n"),
       .code = kBad,
       .fragments = {"case.toml:5: flume.grid.refine = \"two\": expected integer"}},
      {.name = "wrong_type_set",
       .exe = "coupler",
       .base = kPaper,
       .sets = {"run.end_time=soon"},
       .code = kBad,
       .fragments = {"--set run.end_time=soon: run.end_time = \"soon\": expected number"}},
      {.name = "out_of_range",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.time.cfl=0.9"},
       .code = kBad,
       .fragments = {"--set flume.time.cfl=0.9: flume.time.cfl = 0.9: out of range, allowed (0, 0.5]"}},
      {.name = "option_misspelt",
       .exe = "coupler",
       .base = kPaper,
       .sets = {"coupling.scheme=paralel"},
       .code = kBad,
       .fragments =
           {"coupling.scheme = \"paralel\": not one of parallel, serial, implicit (did you mean \"parallel\"?)"}},
      {.name = "set_no_such_item",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.probe[5].x=0.1"},
       .code = kBad,
       .fragments = {"--set flume.probe[5].x=0.1: there is no [[probe]] number 5 in the case"}},
      {.name = "set_without_value",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.grid.refine"},
       .code = kBad,
       .fragments = {"--set flume.grid.refine: expected KEY=VALUE"}},
      {.name = "set_section_as_value",
       .exe = "dem",
       .base = kRestitution,
       .sets = {"dem.output=3"},
       .code = kBad,
       .fragments = {"--set dem.output=3: dem.output is a section: write [dem.output] and its keys below it"}},
      {.name = "set_table_array_as_value",
       .exe = "dem",
       .base = kRestitution,
       .sets = {"dem.disc=3"},
       .code = kBad,
       .fragments = {"--set dem.disc=3: dem.disc: expected an array of tables, [[dem.disc]]"}},
      {.name = "coupler_out_of_range",
       .exe = "coupler",
       .base = kPaper,
       .sets = {"coupling.max_window=-1"},
       .code = kBad,
       .fragments = {"--set coupling.max_window=-1: coupling.max_window = -1.0: out of range, allowed > 0 s"}},
      {.name = "nan_in_file",
       .exe = "dem",
       .text = "base = \"{src}/cases/verification/restitution.toml\"\n[run]\nend_time = nan\n",
       .code = kBad,
       .fragments = {"case.toml:3: run.end_time = nan: not a finite number, allowed > 0 s"}},
      {.name = "inf_via_set",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.probe[0].x=inf"},
       .code = kBad,
       .fragments = {"--set flume.probe[0].x=inf: flume.probe[0].x = inf: not a finite number"}},
      {.name = "nan_in_array",
       .exe = "dem",
       .base = kRestitution,
       .sets = {"dem.disc[0].velocity=[0.0, nan, 0.0]"},
       .code = kBad,
       .fragments = {"dem.disc[0].velocity = [0.0, nan, 0.0]: value 2 = nan is not a finite number"}},
      {.name = "nan_in_table",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.grid.y=[[0.0, 0.4672, nan]]"},
       .code = kBad,
       .fragments = {"flume.grid.y = [[0.0, 0.4672, nan]]: row 1, value 3 = nan is not a finite number"}},
      {.name = "negative_diameter",
       .exe = "dem",
       .base = kRestitution,
       .sets = {"dem.disc[0].diameter=-0.03"},
       .code = kBad,
       .fragments = {"dem.disc[0].diameter = -0.03: out of range, allowed > 0 m"}},
      // -- the flume's grid and geometry
      {.name = "grid_empty",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.grid.x=[]"},
       .code = kBad,
       .fragments = {"flume.grid.x = []: needs at least one block [x0, x1, dx]"}},
      {.name = "grid_inverted",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.grid.x=[[0.9344, 0.0, 0.0146]]"},
       .code = kBad,
       .fragments = {"flume.grid.x = [[0.9344, 0.0, 0.0146]]: block 0: need x1 > x0 and d > 0"}},
      {.name = "grid_zero_spacing",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.grid.y=[[0.0, 0.4672, 0.0]]"},
       .code = kBad,
       .fragments = {"flume.grid.y = [[0.0, 0.4672, 0.0]]: block 0: need x1 > x0 and d > 0"}},
      {.name = "grid_gap",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.grid.x=[[0.0, 0.5, 0.05], [0.6, 1.0, 0.05]]"},
       .code = kBad,
       .fragments = {"block 1 starts at 0.600000 but the previous one ends at 0.500000"}},
      {.name = "grid_not_whole_cells",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.grid.x=[[0.0, 1.0, 0.3]]"},
       .code = kBad,
       .fragments = {"flume.grid.x", "is not a whole number of cells"}},
      {.name = "grid_graded_ratio",
       .exe = "flume",
       .base = kPaper,
       .sets = {"flume.grid.y=[[0.0, 0.3, 0.05, 0.02], [0.3, 1.1, 0.02], [1.1, 1.4, 0.02, 0.042]]"},
       .code = kBad,
       .fragments = {"flume.grid.y = [[0.0, 0.3, 0.05, 0.02], ", "block 0 [0, 0.3] grades 0.05 to 0.02 m in",
                     "above flume.grid.max_ratio = 1.1: make it at least 0.35 m long"}},
      {.name = "grid_row_length",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.grid.x=[[0.0, 0.9344, 0.0146, 0.0146, 1.0]]"},
       .code = kBad,
       .fragments = {"flume.grid.x: row 1 has 5 values, expected 3 or 4"}},
      {.name = "probe_in_structure",
       .exe = "flume",
       .base = kPaper,
       .sets = {"flume.probe[4].x=35.0"},
       .code = kBad,
       .fragments = {"--set flume.probe[4].x=35.0: flume.probe[4].x = 35.0: the gauge is inside the caisson (",
                     "at the still level y = 0.7 m"}},
      {.name = "grid_too_large",  // refused before anything is allocated (450 bytes a cell)
       .exe = "flume",
       .base = "takayama2004.toml",
       .sets = {"flume.grid.refine=64"},
       .code = kBad,
       .fragments = {"flume.grid.refine = 64", "2.35e+08 cells need about 105.7 GB", "of memory is available"}},
      {.name = "wave_needs_open_top",  // a generating side in a closed domain
       .exe = "flume",
       .base = "verification/regular_waves.toml",
       .sets = {"flume.boundary.top=no-slip"},
       .code = kBad,
       .fragments = {"flume.boundary.top = \"no-slip\": a generating side needs an open top"}},
      {.name = "wave_depth_not_the_level",
       .exe = "flume",
       .base = "verification/regular_waves.toml",
       .sets = {"flume.wave.depth=0.5"},
       .code = kBad,
       .fragments = {"flume.wave.depth = 0.5: the still level bed + depth = 0.500000 m must be flume.initial.level"}},
      {.name = "wave_without_wave_maker",
       .exe = "flume",
       .base = "verification/regular_waves.toml",
       .sets = {"flume.boundary.left=no-slip"},
       .code = kBad,
       .fragments = {"flume.wave", "needs flume.boundary.left = \"generating\" or \"piston\""}},
      {.name = "wave_above_breaking",  // the theory refuses a wave it cannot make
       .exe = "flume",
       .base = "verification/regular_waves.toml",
       .sets = {"flume.wave.theory=stream-function", "flume.wave.height=0.5"},
       .code = kBad,
       .fragments = {"flume.wave.height = 0.5:"}},
      {.name = "damping_x0_and_wavelengths",
       .exe = "flume",
       .base = "verification/regular_waves.toml",
       .sets = {"flume.damping[0].wavelengths=1"},
       .code = kBad,
       .fragments = {"flume.damping[0].x1 = 9.0: a damping zone needs its start: x0 or wavelengths, one of them"}},
      {.name = "damping_wavelengths_without_a_wave",
       .exe = "flume",
       .base = "verification/dambreak.toml",
       .sets = {"flume.damping=[{x1 = 0.5, wavelengths = 1.0}]"},
       .code = kBad,
       .fragments = {"flume.damping[0].wavelengths = 1.0: a length in wavelengths needs the period of a [flume.wave]"}},
      {.name = "radiating_on_the_left",
       .exe = "flume",
       .base = "verification/regular_waves.toml",
       .sets = {"flume.boundary.left=radiating"},
       .code = kBad,
       .fragments = {"flume.boundary.left = \"radiating\": not one of"}},
      {.name = "probe_outside",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.probe[0].x=-3"},
       .code = kBad,
       .fragments =
           {"--set flume.probe[0].x=-3: flume.probe[0].x = -3.0: the gauge is outside the domain, x = 0 to 0.9344 m "
            "(flume.grid.x)"}},
      {.name = "initial_box_outside",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.initial_box[0].x1=5"},
       .code = kBad,
       .fragments =
           {"flume.initial_box[0].x1 = 5.0: the box reaches beyond the domain, x = 0 to 0.9344 m (flume.grid.x)"}},
      {.name = "initial_box_inverted",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.initial_box[0].y1=-0.1"},
       .code = kBad,
       .fragments = {"--set flume.initial_box[0].y1=-0.1: flume.initial_box[0].y1 = -0.1: a box needs y1 > y0"}},
      {.name = "initial_level_outside",
       .exe = "flume",
       .base = kHydrostatic,
       .sets = {"flume.initial.level=-5"},
       .code = kBad,
       .fragments = {"flume.initial.level = -5.0: outside the domain, y = 0 to"}},
      {.name = "obstacle_two_vertices",
       .exe = "flume",
       .text = on_dambreak("[[flume.obstacle]]\npolygon = [[0.3, 0.0], [0.4, 0.1]]\n"),
       .code = kBad,
       .fragments = {"case.toml:5: flume.obstacle[0].polygon = [[0.3, 0.0], [0.4, 0.1]]: 2 vertices"}},
      {.name = "obstacle_self_intersecting",
       .exe = "flume",
       .text = on_dambreak("[[flume.obstacle]]\npolygon = [[0.3, 0.0], [0.5, 0.1], [0.5, 0.0], [0.3, 0.1]]\n"),
       .code = kBad,
       .fragments = {"case.toml:5: flume.obstacle[0].polygon",
                     "edges 1-2 and 3-4 cross: the polygon intersects itself"}},
      {.name = "obstacle_zero_area",
       .exe = "flume",
       .text = on_dambreak("[[flume.obstacle]]\npolygon = [[0.3, 0.0], [0.4, 0.05], [0.5, 0.1]]\n"),
       .code = kBad,
       .fragments = {"flume.obstacle[0].polygon", "zero area: the vertices lie on one line"}},
      {.name = "porous_porosity_above_one",
       .exe = "flume",
       .text = on_dambreak("[[flume.porous]]\npolygon = [[0.3, 0.0], [0.5, 0.0], [0.5, 0.1]]\nporosity = 1.2\n"),
       .code = kBad,
       .fragments = {"case.toml:6:", "flume.porous[0].porosity", "1.2"}},
      {.name = "porous_overlaps_obstacle",
       .exe = "flume",
       .text = on_dambreak("[[flume.obstacle]]\npolygon = [[0.4, 0.0], [0.6, 0.0], [0.6, 0.2]]\n"
                           "[[flume.porous]]\npolygon = [[0.3, 0.0], [0.5, 0.0], [0.5, 0.1], [0.3, 0.1]]\n"),
       .code = kBad,
       .fragments = {"case.toml:7: flume.porous[0].polygon", "overlaps a solid in the cell"}},
      {.name = "porous_kc_with_engelund",
       .exe = "flume",
       .text = on_dambreak(
           "[[flume.porous]]\npolygon = [[0.3, 0.0], [0.5, 0.0], [0.5, 0.1]]\nlaw = \"engelund\"\nkc = 20.0\n"),
       .code = kBad,
       .fragments = {"case.toml:7: flume.porous[0].kc", "van Gent"}},
      {.name = "caisson_off_the_faces",
       .exe = "flume",
       .text = on_dambreak("[flume.caisson]\npolygon = [[0.5, 0.0], [0.6, 0.0], [0.6, 0.2], [0.5, 0.2]]\n"),
       .code = kBad,
       .fragments = {"case.toml:5: flume.caisson.polygon", "the outline cuts the cell i 68, j 0",
                     "must lie on cell faces; the vertex (0.5, 0) is not on cell faces, the nearest are x = 0.4964"}},
      {.name = "caisson_sine_without_period",
       .exe = "flume",
       .text = on_dambreak("[flume.caisson]\npolygon = [[0.4964, 0.0], [0.6132, 0.0], [0.6132, 0.2044], [0.4964, "
                           "0.2044]]\nmotion = \"sine\"\nu_max = 0.1\n"),
       .code = kBad,
       .fragments = {"case.toml:6: flume.caisson.motion = \"sine\": a sine motion needs flume.caisson.period"}},
      {.name = "obstacle_repeated_vertex",
       .exe = "flume",
       .text = on_dambreak("[[flume.obstacle]]\npolygon = [[0.3, 0.0], [0.4, 0.0], [0.4, 0.0], [0.35, 0.1]]\n"),
       .code = kBad,
       .fragments = {"flume.obstacle[0].polygon", "vertices 2 and 3 are the same point (0.4, 0)"}},
      {.name = "obstacle_outside",
       .exe = "flume",
       .text = on_dambreak("[[flume.obstacle]]\npolygon = [[3.3, 0.0], [3.4, 0.0], [3.4, 1.0]]\n"),
       .code = kBad,
       .fragments = {"flume.obstacle[0].polygon",
                     "lies wholly outside the domain, x = 0 to 0.9344 m (flume.grid.x) and y = 0 "
                     "to 0.4672 m (flume.grid.y)"}},
      {.name = "bed_descending",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.bed=[[0.0, 0.0], [0.5, 0.1], [0.4, 0.1]]"},
       .code = kBad,
       .fragments = {"flume.bed = [[0.0, 0.0], [0.5, 0.1], [0.4, 0.1]]: x must ascend"}},
      {.name = "bed_one_point",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.bed=[[0.0, 0.0]]"},
       .code = kBad,
       .fragments = {"flume.bed = [[0.0, 0.0]]: needs at least two points [x, y]"}},
      {.name = "fixed_dt_above_limit",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.time.dt=0.05"},
       .code = kBad,
       .fragments = {"flume.time.dt = 0.05: fixed dt 0.05 s is above the stability limit of gravity waves"}},
      {.name = "flume_on_dem_case",
       .exe = "flume",
       .base = kRestitution,
       .code = kBad,
       .fragments = {"restitution.toml: flume: the case has no [flume] section"}},
      // -- the DEM's scene
      {.name = "dem_on_flume_case",
       .exe = "dem",
       .base = kDamBreak,
       .code = kBad,
       .fragments = {"dambreak.toml: dem: the case has no [dem] section"}},
      {.name = "pair_unknown_material",
       .exe = "dem",
       .base = kRestitution,
       .sets = {"dem.pair[0].a=granite"},
       .code = kBad,
       .fragments = {"dem.pair[0].a = \"granite\": unknown material (defined: rubble, wall)"}},
      {.name = "body_unknown_material",
       .exe = "dem",
       .base = kSliding,
       .sets = {"dem.body[0].material=granite"},
       .code = kBad,
       .fragments = {"dem.body[0].material = \"granite\": unknown material (defined:"}},
      {.name = "material_duplicate",
       .exe = "dem",
       .base = kRestitution,
       .sets = {"dem.material[1].name=rubble"},
       .code = kBad,
       .fragments = {"dem.material[1].name = \"rubble\": material defined twice"}},
      {.name = "body_duplicate_name",
       .exe = "dem",
       .base = kIncline,
       .sets = {"dem.body[1].name=clump35"},
       .code = kBad,
       .fragments = {"dem.body[1].name = \"clump35\": also the name of dem.body[0] (",
                     "incline.toml:90): body names must differ"}},
      {.name = "two_caissons",
       .exe = "dem",
       .base = kIncline,
       .sets = {"dem.body[0].role=caisson", "dem.body[1].role=caisson"},
       .code = kBad,
       .fragments = {"dem.body[1].role = \"caisson\": only one body may be the caisson"}},
      {.name = "wall_one_point",
       .exe = "dem",
       .base = kRestitution,
       .sets = {"dem.wall[0].points=[0.0, 0.0]"},
       .code = kBad,
       .fragments = {"dem.wall[0].points = [0.0, 0.0]: give [x0, y0, x1, y1, ...]: at least two vertices"}},
      {.name = "wall_zero_length",
       .exe = "dem",
       .base = kRestitution,
       .sets = {"dem.wall[0].points=[0.0, 0.0, 0.0, 0.0]"},
       .code = kBad,
       .fragments = {"dem.wall[0].points = [0.0, 0.0, 0.0, 0.0]: vertices 1 and 2 are the same point (0, 0)"}},
      {.name = "gravity_one_value",
       .exe = "dem",
       .base = kRestitution,
       .sets = {"dem.gravity=[-9.81]"},
       .code = kBad,
       .fragments = {"dem.gravity = [-9.81]: give [gx, gy]"}},
      {.name = "dem_dt_above_limit",
       .exe = "dem",
       .base = kRestitution,
       .sets = {"dem.dt=0.01"},
       .code = kBad,
       .fragments = {"dem.dt = 0.01: above 0.2 x the critical step"}},
      {.name = "no_discs",
       .exe = "dem",
       .text = "[run]\nend_time = 0.001\n[dem]\n[[dem.wall]]\npoints = [0.0, 0.0, 1.0, 0.0]\n",
       .code = kBad,
       .fragments = {"case.toml:3: dem: no discs"}},
      {.name = "initial_overlap",
       .exe = "dem",
       .base = kRestitution,
       .sets = {"dem.disc[2].y=0.1"},
       .code = kBad,
       .fragments =
           {"dem.initial_overlap_limit = 0.05: particle 1 (disc, d 0.03 m at x 1, y 0.1) and particle 2 "
            "(disc, d 0.03 m at x 1, y 0.1) overlap by 0.03 m = 100.0 % of the smaller diameter at the start"}},
      // -- particle CSV files (dem.particles.file)
      {.name = "csv_bad_value",
       .exe = "dem",
       .text = particles_case("discs.csv"),
       .code = kBad,
       .fragments = {"case.toml:8: dem.particles.file = \"discs.csv\": {dir}/discs.csv:3: y = 'abc' is not a number"},
       .files = {{"discs.csv", "id,x,y,d\n0,0.0,0.1,0.02\n1,0.1,abc,0.02\n"}}},
      {.name = "csv_missing_column",
       .exe = "dem",
       .text = particles_case("discs.csv"),
       .code = kBad,
       .fragments = {"{dir}/discs.csv:1: expected the header id,x,y,d (discs) or id,x,y,theta,a,b,n (superquadrics), "
                     "found 'id,x,y'"},
       .files = {{"discs.csv", "id,x,y\n0,0.0,0.1\n"}}},
      {.name = "csv_short_row",
       .exe = "dem",
       .text = particles_case("discs.csv"),
       .code = kBad,
       .fragments = {"{dir}/discs.csv:3: expected 4 values id,x,y,d, found 3 in '1,0.2,0.1'"},
       .files = {{"discs.csv", "id,x,y,d\n0,0.0,0.1,0.02\n1,0.2,0.1\n"}}},
      {.name = "csv_extra_value",
       .exe = "dem",
       .text = particles_case("discs.csv"),
       .code = kBad,
       .fragments = {"{dir}/discs.csv:2: expected 4 values id,x,y,d, found 5"},
       .files = {{"discs.csv", "id,x,y,d\n0,0.0,0.1,0.02,7\n"}}},
      {.name = "csv_nan_coordinate",
       .exe = "dem",
       .text = particles_case("discs.csv"),
       .code = kBad,
       .fragments = {"{dir}/discs.csv:2: x = nan is not a finite number"},
       .files = {{"discs.csv", "id,x,y,d\n0,nan,0.1,0.02\n"}}},
      {.name = "csv_huge_coordinate",
       .exe = "dem",
       .text = particles_case("discs.csv"),
       .code = kBad,
       .fragments = {"{dir}/discs.csv:2: y = 1e999 is beyond the range of a number"},
       .files = {{"discs.csv", "id,x,y,d\n0,0.0,1e999,0.02\n"}}},
      {.name = "csv_negative_diameter",
       .exe = "dem",
       .text = particles_case("discs.csv"),
       .code = kBad,
       .fragments = {"{dir}/discs.csv:2: d = -0.02: a diameter must be > 0"},
       .files = {{"discs.csv", "id,x,y,d\n0,0.0,0.1,-0.02\n"}}},
      {.name = "csv_empty",
       .exe = "dem",
       .text = particles_case("discs.csv"),
       .code = kBad,
       .fragments =
           {"dem.particles.file = \"discs.csv\": {dir}/discs.csv: an empty file (expected the header id,x,y,d (discs) "
            "or id,x,y,theta,a,b,n (superquadrics))"},
       .files = {{"discs.csv", ""}}},
      {.name = "csv_binary",
       .exe = "dem",
       .text = particles_case("discs.csv"),
       .code = kBad,
       .fragments = {"{dir}/discs.csv:1: a NUL byte: not a text file"},
       .files = {{"discs.csv", bytes("\x7f\x01\0\0 binary\n")}}},
      // -- superquadric CSV files: id,x,y,theta,a,b,n
      {.name = "sq_csv_low_exponent",
       .exe = "dem",
       .text = particles_case("stones.csv"),
       .code = kBad,
       .fragments = {"case.toml:8: dem.particles.file = \"stones.csv\": {dir}/stones.csv:3: n = 1.5: the exponent "
                     "must be in [2, 20]"},
       .files = {{"stones.csv", "id,x,y,theta,a,b,n\n0,0.0,0.1,0.0,0.02,0.01,4\n1,0.1,0.1,0.0,0.02,0.01,1.5\n"}}},
      {.name = "sq_csv_huge_exponent",
       .exe = "dem",
       .text = particles_case("stones.csv"),
       .code = kBad,
       .fragments = {"{dir}/stones.csv:2: n = 400: the exponent must be in [2, 20]"},
       .files = {{"stones.csv", "id,x,y,theta,a,b,n\n0,0.0,0.1,0.0,0.02,0.01,400\n"}}},
      {.name = "sq_csv_negative_axis",
       .exe = "dem",
       .text = particles_case("stones.csv"),
       .code = kBad,
       .fragments = {"{dir}/stones.csv:2: a = 0.02, b = -0.01: half-axes must be > 0"},
       .files = {{"stones.csv", "id,x,y,theta,a,b,n\n0,0.0,0.1,0.0,0.02,-0.01,4\n"}}},
      {.name = "sq_csv_aspect",
       .exe = "dem",
       .text = particles_case("stones.csv"),
       .code = kBad,
       .fragments = {"{dir}/stones.csv:2: a = 0.2, b = 0.01: the aspect ratio 20 is above 10"},
       .files = {{"stones.csv", "id,x,y,theta,a,b,n\n0,0.0,0.1,0.0,0.2,0.01,4\n"}}},
      {.name = "sq_csv_short_row",
       .exe = "dem",
       .text = particles_case("stones.csv"),
       .code = kBad,
       .fragments = {"{dir}/stones.csv:2: expected 7 values id,x,y,theta,a,b,n, found 6"},
       .files = {{"stones.csv", "id,x,y,theta,a,b,n\n0,0.0,0.1,0.0,0.02,0.01\n"}}},
      {.name = "sq_case_exponent",
       .exe = "dem",
       .text = "[run]\nend_time = 0.001\n[dem]\n[[dem.superquadric]]\nx = 0.0\ny = 0.1\na = 0.02\nb = 0.01\nn = "
               "1.0\n",
       .code = kBad,
       .fragments = {"case.toml:9: dem.superquadric[0].n = 1"}},
      {.name = "sq_case_aspect",
       .exe = "dem",
       .text = "[run]\nend_time = 0.001\n[dem]\n[[dem.superquadric]]\nx = 0.0\ny = 0.1\na = 0.02\nb = 0.001\n",
       .code = kBad,
       .fragments = {"case.toml:7: dem.superquadric[0].a = 0.02: the aspect ratio max(a, b) / min(a, b) = 20 is above "
                     "10"}},
      {.name = "sq_h5_bad_shape",
       .exe = "dem",
       .text = particles_case("start.h5"),
       .code = kBad,
       .fragments = {"dem.particles.file = \"start.h5\": {dir}/start.h5: particle 0: /particles/shape n = 1: the "
                     "exponent must be in [2, 20]"},
       .prepare =
           [](const fs::path& dir) {
             dem_h5(dir / "start.h5", 0.0, 0.1, 0, {0.02, 0.01, 1.0});
           }},
      {.name = "csv_missing_file",
       .exe = "dem",
       .text = particles_case("nothere.csv"),
       .code = kBad,
       .fragments = {"dem.particles.file = \"nothere.csv\": {dir}/nothere.csv: cannot open the particle file"}},
      // -- HDF5 files given to dem.particles.file
      {.name = "h5_empty",
       .exe = "dem",
       .text = particles_case("start.h5"),
       .code = kBad,
       .fragments = {"case.toml:8: dem.particles.file = \"start.h5\": {dir}/start.h5: cannot open as an HDF5 file: an "
                     "empty file "
                     "(0 bytes)"},
       .files = {{"start.h5", ""}}},
      {.name = "h5_not_hdf5",
       .exe = "dem",
       .text = particles_case("start.h5"),
       .code = kBad,
       .fragments =
           {"dem.particles.file = \"start.h5\": {dir}/start.h5: cannot open as an HDF5 file: not an HDF5 file"},
       .files = {{"start.h5", "id,x,y,d\n0,0.0,0.1,0.02\n"}}},
      {.name = "h5_truncated",
       .exe = "dem",
       .text = particles_case("start.h5"),
       .code = kBad,
       .fragments = {"dem.particles.file = \"start.h5\": {dir}/start.h5: cannot open as an HDF5 file: an HDF5 file "
                     "that does not "
                     "open",
                     "truncated or damaged?"},
       .prepare = truncated_h5},
      {.name = "h5_wrong_layout",
       .exe = "dem",
       .text = particles_case("flume.h5"),
       .code = kBad,
       .fragments = {"dem.particles.file = \"flume.h5\": {dir}/flume.h5: no dataset /particles/shape"},
       .prepare = flume_like_h5},
      {.name = "h5_wrong_dimensions",
       .exe = "dem",
       .text = particles_case("start.h5"),
       .code = kBad,
       .fragments = {"{dir}/start.h5: /particles/state is not (ns, N, 3) with ns >= 1 and N = /particles/shape rows"},
       .prepare = wrong_dims_h5},
      {.name = "h5_bad_material_index",
       .exe = "dem",
       .text = particles_case("start.h5"),
       .code = kBad,
       .fragments = {"{dir}/start.h5: disc 0: material index 5 is not in the /particles attribute materials (2 names)"},
       .prepare = [](const fs::path& dir) { dem_h5(dir / "start.h5", 0.0, 0.1, 5); }},
      // -- force files of bodies
      {.name = "force_file_bad_row",
       .exe = "dem",
       .text = kForceFileCase,
       .code = kBad,
       .fragments =
           {"case.toml:8: dem.body[0].force_file = \"force.csv\": {dir}/force.csv:3: expected four numbers t,Fx,Fy,M, "
            "found '0.1,1.0,abc,0'"},
       .files = {{"force.csv", "t,Fx,Fy,M\n0.0,0,0,0\n0.1,1.0,abc,0\n"}}},
      {.name = "force_file_header",
       .exe = "dem",
       .text = kForceFileCase,
       .code = kBad,
       .fragments = {"{dir}/force.csv:1: expected the header t,Fx,Fy,M"},
       .files = {{"force.csv", "time,Fx,Fy\n0.0,0,0\n"}}},
      {.name = "force_file_missing",
       .exe = "dem",
       .text = kForceFileCase,
       .code = kBad,
       .fragments = {"dem.body[0].force_file = \"force.csv\": cannot open {dir}/force.csv"}},
      {.name = "mound_crest_below_base",
       .exe = "dem",
       .base = kSliding,
       .sets = {"dem.mound.crest_level=-0.2"},
       .code = kBad,
       .fragments = {"dem.mound.crest_level = -0.2: must be above dem.mound.base_level = -0.1 (",
                     "sliding_block.toml:"}},
      {.name = "still_water_without_water",  // the panels' still water needs a level
       .exe = "dem",
       .base = kSliding,
       .sets = {"dem.panels.still_water=true"},
       .code = kBad,
       .fragments = {"dem.panels.still_water = true: needs [dem.water] (the still-water level)"}},
      {.name = "mound_unknown_material",
       .exe = "dem",
       .base = kSliding,
       .sets = {"dem.mound.material=granite"},
       .code = kBad,
       .fragments = {"dem.mound.material = \"granite\": unknown material (defined: caisson, mound)"}},
      {.name = "mound_negative_slope",
       .exe = "dem",
       .base = kSliding,
       .sets = {"dem.mound.front_slope=-1"},
       .code = kBad,
       .fragments = {"dem.mound.front_slope = -1.0: out of range, allowed >= 0"}},
      // -- dem pack: [dem.pack]
      {.name = "pack_d50_outside_grading",
       .exe = "dem",
       .sets = {"dem.pack.d50=0.03"},
       .code = kBad,
       .fragments = {"dem.pack.d50 = 0.03: must lie in [dem.pack.d_min, dem.pack.d_max] = [0.0115, 0.0191] m"},
       .case_path = "{src}/tests/dem/pack_small.toml",
       .command = "pack"},
      {.name = "pack_aspect_range_reversed",
       .exe = "dem",
       .sets = {"dem.pack.aspect_min=0.9", "dem.pack.aspect_max=0.7"},
       .code = kBad,
       .fragments = {"dem.pack.aspect_min = 0.9: above dem.pack.aspect_max = 0.7"},
       .case_path = "{src}/tests/dem/pack_small.toml",
       .command = "pack"},
      {.name = "pack_aspect_above_one",
       .exe = "dem",
       .sets = {"dem.pack.aspect_max=1.5"},
       .code = kBad,
       .fragments = {"dem.pack.aspect_max = 1.5: out of range"},
       .case_path = "{src}/tests/dem/pack_small.toml",
       .command = "pack"},
      {.name = "pack_exponent_range_reversed",
       .exe = "dem",
       .sets = {"dem.pack.n_min=6", "dem.pack.n_max=4"},
       .code = kBad,
       .fragments = {"dem.pack.n_min = 6.0: above dem.pack.n_max = 4"},
       .case_path = "{src}/tests/dem/pack_small.toml",
       .command = "pack"},
      {.name = "pack_unknown_material",
       .exe = "dem",
       .sets = {"dem.pack.material=granite"},
       .code = kBad,
       .fragments = {"dem.pack.material = \"granite\": unknown material (defined: rubble, caisson, wall)"},
       .case_path = "{src}/tests/dem/pack_small.toml",
       .command = "pack"},
      // -- dem run --replay FILE.h5 and the caisson's panels
      {.name = "replay_missing_file",
       .exe = "dem",
       .base = kSliding,
       .code = kBad,
       .fragments = {"dem run --replay: {dir}/none.h5: cannot open as an HDF5 file: no such file"},
       .replay = "{dir}/none.h5"},
      {.name = "replay_no_interface",
       .exe = "dem",
       .base = kSliding,
       .code = kBad,
       .fragments = {"dem run --replay: {dir}/flume.h5: no /interface/panels: not a flume.h5 or run.h5 with the "
                     "caisson's panels"},
       .prepare = flume_like_h5,
       .replay = "{dir}/flume.h5"},
      {.name = "replay_pressure_nan",
       .exe = "dem",
       .base = kSliding,
       .code = kBad,
       .fragments = {"dem run --replay: {dir}/flume.h5: /interface/pressure row 1, panel 7: nan is not finite"},
       .prepare = [](const fs::path& d) { interface_h5(d, std::nan("")); },
       .replay = "{dir}/flume.h5"},
      {.name = "replay_panels_not_the_caissons",
       .exe = "dem",
       .base = kSliding,
       .sets = {"dem.panels.dx=0.04"},
       .code = kBad,
       .fragments = {"dem run --replay {dir}/flume.h5: its panels are not the case's caisson panels (from the caisson "
                     "rectangle (",
                     "the file has 80 panels, the case's caisson 60"},
       .prepare = [](const fs::path& d) { interface_h5(d, 100.0); },
       .replay = "{dir}/flume.h5"},
      {.name = "replay_outside_the_record",
       .exe = "dem",
       .base = kSliding,
       .sets = {"run.end_time=3.0"},
       .code = kBad,
       .fragments = {"dem.replay.outside = \"refuse\": the run spans 0 .. 3 s (run.end_time) and the record of "
                     "{dir}/flume.h5 0 .. 2 s"},
       .prepare = [](const fs::path& d) { interface_h5(d, 100.0); },
       .replay = "{dir}/flume.h5"},
      {.name = "replay_outside_option",
       .exe = "dem",
       .base = kSliding,
       .sets = {"dem.replay.outside=zero"},
       .code = kBad,
       .fragments = {"dem.replay.outside = \"zero\": not one of refuse, hold"}},
      {.name = "panels_edge_not_in_outline",
       .exe = "dem",
       .base = kSliding,
       .sets = {"dem.panels.edges=[0, 7]"},
       .code = kBad,
       .fragments = {"dem.panels.edges = [0.0, 7.0]: edge 7 is not one of the outline's edges 0 .. 3"}},
      {.name = "panels_outline_clockwise",
       .exe = "dem",
       .base = kSliding,
       .sets = {"dem.panels.outline=[[0, 0], [0, 0.4], [0.4, 0.4], [0.4, 0]]"},
       .code = kBad,
       .fragments = {"the outline must be counter-clockwise (positive area)"}},
      // -- [dem.model_wave]
      {.name = "model_wave_without_water",
       .exe = "dem",
       .text = "[run]\nend_time = 0.001\n[dem]\n[dem.model_wave]\nheight = 0.25\nperiod = 2.0\n[[dem.body]]\n"
               "role = \"caisson\"\nmass = 280.0\n",
       .code = kBad,
       .fragments = {"case.toml:4: dem.model_wave: needs [dem.water] (the still-water level)"}},
      {.name = "model_wave_and_force_history",
       .exe = "dem",
       .base = "model_wave.toml",
       .sets = {"dem.body[0].force_history=[[0.0, 1.0, 0.0, 0.0]]"},
       .code = kBad,
       .fragments = {"dem.body[0].force_history = [[0.0, 1.0, 0.0, 0.0]]: give a force history or [dem.model_wave], "
                     "not both"}},
      {.name = "model_wave_swl_below_crest",
       .exe = "dem",
       .base = "model_wave.toml",
       .sets = {"dem.water.level=0.35"},
       .code = kBad,
       .fragments = {"dem.model_wave: the still-water level is not above the mound's crest (the caisson, [dem.mound] "
                     "and dem.water.level)"}},
      {.name = "model_wave_and_replay",
       .exe = "dem",
       .base = "model_wave.toml",
       .code = kBad,
       .fragments = {"dem.model_wave: --replay {dir}/flume.h5 gives the caisson its fluid force: leave out "
                     "[dem.model_wave]"},
       .prepare = [](const fs::path& d) { interface_h5(d, 100.0); },
       .replay = "{dir}/flume.h5"},
      {.name = "model_wave_impulse_too_long",
       .exe = "dem",
       .base = "model_wave.toml",
       .sets = {"dem.model_wave.impulse_duration=0.8"},
       .code = kBad,
       .fragments = {"dem.model_wave.impulse_duration = 0.8: out of range, allowed [0, 0.5]"}},
      {.name = "force_history_descending",
       .exe = "dem",
       .base = kSliding,
       .sets = {"dem.body[0].force_history=[[0.5, 0, 0, 0], [0.4, 1, 0, 0]]"},
       .code = kBad,
       .fragments = {"dem.body[0].force_history = [[0.5, 0.0, 0.0, 0.0], [0.4, 1.0, 0.0, 0.0]]: times must increase"}},
      // -- where the output goes
      {.name = "out_under_a_file",
       .exe = "flume",
       .base = kDamBreak,
       .code = kBad,
       .fragments = {"--out {dir}/plain/flume.h5: {dir}/plain is not a folder"},
       .files = {{"plain", "a file\n"}},
       .out = "{dir}/plain/flume.h5"},
      {.name = "out_under_etc_hostname",
       .exe = "dem",
       .base = kRestitution,
       .code = kBad,
       .fragments = {"--out /etc/hostname/x.h5: /etc/hostname is not a folder"},
       .out = "/etc/hostname/x.h5"},
      {.name = "out_in_proc",
       .exe = "dem",
       .base = kRestitution,
       .code = kBad,
       .fragments = {"--out /proc/cosim/dem.h5: cannot create a file in /proc"},
       .out = "/proc/cosim/dem.h5"},
      {.name = "out_is_a_folder",
       .exe = "flume",
       .base = kDamBreak,
       .code = kBad,
       .fragments = {"--out {dir}: is a folder; give a file name, e.g. {dir}/flume.h5"},
       .out = "{dir}"},
      {.name = "coupler_out_is_a_file",
       .exe = "coupler",
       .base = kPaper,
       .code = kBad,
       .fragments = {"--out {dir}/plain: exists and is not a folder"},
       .files = {{"plain", "a file\n"}},
       .out = "{dir}/plain"},
      // -- the coupler
      {.name = "coupler_nothing_to_run",
       .exe = "coupler",
       .text = "[run]\nend_time = 0.001\n",
       .code = kBad,
       .fragments = {"run: the case has neither a [flume] nor a [dem] section: nothing to run"}},
      {.name = "coupler_side_refuses",
       .exe = "coupler",
       .base = kPaper,
       .sets = {"flume.probe[0].x=-3"},
       .code = kBad,
       .fragments = {"flume.probe[0].x = -3.0: the gauge is outside the domain, x = 0 to 42 m (flume.grid.x)",
                     "coupler: error: flume refused the case"}},
      {.name = "coupler_tolerance_out_of_range",
       .exe = "coupler",
       .base = kPaper,
       .sets = {"coupling.scheme=implicit", "coupling.tolerance=0"},
       .code = kBad,
       .fragments = {"coupling.tolerance = 0.0: out of range, allowed (0, 1)"}},
      {.name = "coupler_heartbeat_out_of_range",
       .exe = "coupler",
       .base = kPaper,
       .sets = {"coupling.heartbeat_timeout=0"},
       .code = kBad,
       .fragments = {"coupling.heartbeat_timeout = 0.0: out of range, allowed [0.1, 3600] s"}},
      {.name = "coupler_added_mass_negative",
       .exe = "coupler",
       .base = kPaper,
       .sets = {"coupling.added_mass=[0.0, -1.0, 0.0]"},
       .code = kBad,
       .fragments = {"coupling.added_mass"}},
      {.name = "coupler_dt_hold",
       .exe = "coupler",
       .base = kPaper,
       .sets = {"flume.time.dt_hold=1"},
       .code = kBad,
       .fragments = {"--set flume.time.dt_hold=1: flume.time.dt_hold = 1.0: holds the step of a flume run alone",
                     "coupler: error: flume refused the case"}},
      {.name = "flume_dt_hold_negative",
       .exe = "flume",
       .base = kDamBreak,
       .sets = {"flume.time.dt_hold=-1"},
       .code = kBad,
       .fragments = {"flume.time.dt_hold = -1.0: out of range"}},
      {.name = "coupler_prescribed_caisson_motion",
       .exe = "coupler",
       .base = kPaper,
       .sets = {"flume.caisson.motion=sine", "flume.caisson.period=2.0", "flume.caisson.u_max=0.1"},
       .code = kBad,
       .fragments = {"flume.caisson.motion", "in a coupled run: the DEM moves the caisson",
                     "coupler: error: flume refused the case"}},
      {.name = "coupler_missing_case",
       .exe = "coupler",
       .code = kBad,
       .fragments = {"{dir}/nothere.toml: cannot open the case file"},
       .case_path = "{dir}/nothere.toml"},
  };
}

/// gtest names a failing class by this.
void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name << " (" << b.exe << ")"; }

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, ExitsWithItsCodeAndMessage) {
  const BadInput& b = GetParam();
  const fs::path dir = kScratch / b.name;
  fs::create_directories(dir);
  for (const auto& [name, content] : b.files) write(dir / name, expand(content, dir));
  if (b.prepare) b.prepare(dir);
  std::string case_file = b.case_path.empty() ? "" : expand(b.case_path, dir);
  if (case_file.empty() && !b.base.empty()) case_file = kSrc + "/cases/" + b.base;
  if (case_file.empty()) {
    case_file = (dir / "case.toml").string();
    write(case_file, expand(b.text, dir));
  }
  const std::string out = b.out.empty() ? (dir / (b.exe == "coupler" ? "run" : "out.h5")).string() : expand(b.out, dir);
  std::string cmd =
      kBin + "/" + b.exe + " " + b.command + " " + shell_quoted(case_file) + " --quiet --out " + shell_quoted(out);
  if (!b.base.empty()) cmd += " --set run.end_time=0.001";  // written cases set their own
  for (const auto& s : b.sets) cmd += " --set " + shell_quoted(expand(s, dir));
  if (!b.replay.empty()) cmd += " --replay " + shell_quoted(expand(b.replay, dir));
  const auto r = cosim::test::run_command(cmd);
  EXPECT_EQ(r.code, b.code) << cmd << "\n" << r.output;
  for (const auto& f : b.fragments)
    EXPECT_NE(r.output.find(expand(f, dir)), std::string::npos) << "missing: " << expand(f, dir) << "\n" << r.output;
  EXPECT_EQ(r.output.find("HDF5-DIAG"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("internal"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(Classes, BadInputTest, ::testing::ValuesIn(classes()),
                         [](const ::testing::TestParamInfo<BadInput>& i) { return i.param.name; });

TEST(BadInputSuite, CoversEveryExecutableWithDistinctNames) {
  std::map<std::string, int> per_exe;
  std::set<std::string> names;
  for (const auto& b : classes()) {
    ++per_exe[b.exe];
    EXPECT_TRUE(names.insert(b.name).second) << b.name;
  }
  EXPECT_GE(names.size(), 30u);
  for (const char* exe : {"flume", "dem", "coupler"}) EXPECT_GE(per_exe[exe], 5) << exe;
}

/// The scratch folders stay for inspection when a class failed.
struct CleanUp : ::testing::Environment {
  void TearDown() override {
    if (::testing::UnitTest::GetInstance()->Passed()) fs::remove_all(kScratch);
  }
};
const auto* const kCleanUp = ::testing::AddGlobalTestEnvironment(new CleanUp);

}  // namespace
