// Case files: TOML, validated against one schema declared in code (STYLE.md 9).
//
// A Schema lists every key once: dotted path, type, default, unit, allowed range or options and
// a doc line. Sections (TOML tables) may be optional: a scene leaves a section out, and then
// `Case::has(section)` is false and the code for it is not constructed. Arrays of tables
// (`[[flume.probe]]`) are declared with `[]` in the path: "flume.probe[].x".
//
// load_case() parses the file, applies `--set KEY=VALUE` overrides (type-checked as if they were
// written in the file), checks every key against the schema and fills in defaults. Errors are
// InputError with "file:line: key: what is wrong (allowed ...)" and, for an unknown key, the
// nearest valid key.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace cosim {

enum class KeyType {
  Bool,
  Int,
  Real,
  String,     // free text or, with options, one of a list
  RealArray,  // [1.0, 2.0, ...]
  RealTable,  // [[t, F], [t, F], ...]: rows of equal length
};

struct Range {
  double min = -1e300, max = 1e300;
  bool min_open = false, max_open = false;  // open: the bound itself is not allowed
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range positive() { return {0.0, 1e300, true, false}; }
  static Range non_negative() { return {0.0, 1e300, false, false}; }
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range any() { return {}; }
  bool contains(double v) const;
  std::string describe() const;  // "(0, 1)", "> 0", ">= 1", "[0.01, 1]"
};

using KeyValue = std::variant<std::monostate, bool, std::int64_t, double, std::string, std::vector<double>,
                              std::vector<std::vector<double>>>;

struct KeyDef {
  std::string path;  // "flume.grid.refine", "flume.probe[].x"
  KeyType type = KeyType::Real;
  KeyValue fallback;                 // default; monostate = required when its section is present
  std::string unit;                  // "m", "s", "kg/m^3", "-" (dimensionless)
  Range range;                       // for Int, Real and each element of RealArray / RealTable
  std::vector<std::string> options;  // for String: the allowed values (empty: free text)
  std::string doc;
  std::size_t row_length = 0;  // RealTable: fixed row length (0: any, but all rows equal)
  std::vector<std::size_t>
      row_lengths{};     // RealTable: rows may take any of these lengths, mixed (overrides row_length)
  bool required = true;  // with no default: must be given when its section is present

  /// A key without a default that may be left out (check Case::has before reading it).
  KeyDef& optional() {
    required = false;
    return *this;
  }
  /// A table whose rows may have any of these lengths, mixed in one table ([x0, x1, dx] and [x0, x1, dx0, dx1]).
  KeyDef& rows_of(std::vector<std::size_t> lengths) {
    row_lengths = std::move(lengths);
    return *this;
  }
};

struct SectionDef {
  std::string path;  // "flume.porous", "flume.probe[]" for an array of tables
  bool optional = true;
  std::string doc;
};

class Schema {
 public:
  /// Declare a section (TOML table). A key's parent sections must be declared.
  void section(std::string path, std::string doc, bool optional = true);
  /// Declare an array of tables, `[[path]]`; its keys are declared as "path[].key".
  void table_array(std::string path, std::string doc);

  KeyDef& boolean(std::string path, std::optional<bool> fallback, std::string doc);
  KeyDef& integer(std::string path, std::optional<std::int64_t> fallback, std::string unit, Range range,
                  std::string doc);
  KeyDef& real(std::string path, std::optional<double> fallback, std::string unit, Range range, std::string doc);
  KeyDef& text(std::string path, std::optional<std::string> fallback, std::string doc);
  KeyDef& option(std::string path, std::string fallback, std::vector<std::string> options, std::string doc);
  KeyDef& reals(std::string path, std::optional<std::vector<double>> fallback, std::string unit, Range range,
                std::string doc);
  KeyDef& table(std::string path, std::size_t row_length, std::string unit, Range range, std::string doc);

  /// The keys of a prescribed sine motion, `prefix` + u_max, v_max (m/s, default 0) and period (s,
  /// optional): u = u_max sin(2 pi t / period), v = v_max sin(2 pi t / period). The flume's caisson
  /// and a DEM body declare them alike.
  void sine_motion(const std::string& prefix);

  const KeyDef* find_key(const std::string& path) const;
  const SectionDef* find_section(const std::string& path) const;
  const std::vector<KeyDef>& keys() const { return keys_; }
  const std::vector<SectionDef>& sections() const { return sections_; }

  /// The nearest declared key or section to `path` (edit distance), for "did you mean".
  std::string nearest(const std::string& path) const;
  /// Every key with type, default, unit and doc, for `schema` / `--help-keys`; markdown if asked.
  std::string describe(bool markdown = false) const;

 private:
  KeyDef& add(KeyDef k);
  std::vector<KeyDef> keys_;
  std::vector<SectionDef> sections_;
};

/// The schema of every case key of the product: run, flume, dem, coupling (shared/schema_all.cpp).
const Schema& full_schema();

/// A validated case. Getters take the dotted path; inside an array of tables use item().
/// Asking for a key the schema does not declare is a programming error (assert / RunError).
class Case {
 public:
  struct Node;  // the parsed tree, private to case.cpp

  /// True when the section is in the file (or a key was given, in the file or by default).
  bool has(const std::string& path) const;
  /// True when the key was written (in the file, a base case or by --set), not taken by default.
  bool given(const std::string& path) const;

  bool flag(const std::string& path) const;
  std::int64_t integer(const std::string& path) const;
  double real(const std::string& path) const;
  const std::string& text(const std::string& path) const;
  const std::vector<double>& reals(const std::string& path) const;
  const std::vector<std::vector<double>>& table(const std::string& path) const;

  /// Number of entries of an array of tables ("flume.probe"); 0 when absent.
  std::size_t count(const std::string& path) const;
  /// The i-th table of an array of tables, as a Case rooted there: item("flume.probe", 0).real("x").
  Case item(const std::string& path, std::size_t i) const;

  /// A section as a Case rooted there: section("flume.caisson").real("u_max").
  Case section(const std::string& path) const;

  /// "file:line" where a key (or section) was written, or "--set KEY=VALUE", or "default".
  std::string where(const std::string& path) const;
  /// Throws InputError "where: key = value: message" for checks that need more than one key.
  [[noreturn]] void fail(const std::string& path, const std::string& message) const;

  /// The case text after overrides: what every output file stores as its `case` attribute.
  const std::string& text_after_overrides() const;
  const std::string& file() const;
  /// Every key's value (given or default) as text, by instance path ("dem.body[0].mass"), and the
  /// count of each array of tables ("dem.body[]" -> "3"): what two cases are compared by.
  std::map<std::string, std::string> values_text() const;
  /// The text of a key naming a file (dem.particles.file), resolved relative to the folder of the
  /// case file that wrote it (a base case's folder for a key from the base).
  std::string path_of(const std::string& key) const;

  // Implementation detail, public for case.cpp only.
  struct Shared;
  std::shared_ptr<const Shared> shared_;
  std::string prefix_;  // "flume.probe[3]." inside an item
};

/// "flume.probe[3].x" -> "flume.probe[].x": the schema's form of an instance path (Schema::find_key).
std::string schema_form(const std::string& path);

/// Parse and validate. `overrides` are "KEY=VALUE" strings from --set, applied in order.
Case load_case(const std::string& file, const std::vector<std::string>& overrides,
               const Schema& schema = full_schema());
/// The same from text (tests); `name` stands for the file name in messages.
Case load_case_text(const std::string& text, const std::string& name, const std::vector<std::string>& overrides,
                    const Schema& schema = full_schema());

}  // namespace cosim
