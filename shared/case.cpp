// Case files: parse (toml11), apply --set overrides, validate against the schema, fill defaults.
#include "cosim/case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <toml.hpp>

#include "cosim/errors.hpp"

namespace cosim {

namespace {

using Value = toml::value;

std::string trim(std::string s) {
  auto ws = [](unsigned char c) { return std::isspace(c) != 0; };
  while (!s.empty() && ws(s.back())) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && ws(s[i])) ++i;
  return s.substr(i);
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string parent_of(const std::string& path) {
  auto dot = path.rfind('.');
  return dot == std::string::npos ? std::string() : path.substr(0, dot);
}

std::string type_name(KeyType t) {
  switch (t) {
    case KeyType::Bool:
      return "bool";
    case KeyType::Int:
      return "integer";
    case KeyType::Real:
      return "number";
    case KeyType::String:
      return "string";
    case KeyType::RealArray:
      return "array of numbers";
    case KeyType::RealTable:
      return "array of rows of numbers";
  }
  return "?";
}

/// Shortest text that reads back as the same double, always with a '.' or an exponent, so that
/// TOML keeps it a float.
std::string format_real(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string format_value(const KeyValue& v) {
  struct V {
    std::string operator()(std::monostate) const { return "(none)"; }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return format_real(d); }
    std::string operator()(const std::string& s) const { return "\"" + s + "\""; }
    std::string operator()(const std::vector<double>& a) const {
      std::string out = "[";
      for (std::size_t i = 0; i < a.size(); ++i) out += (i ? ", " : "") + format_real(a[i]);
      return out + "]";
    }
    std::string operator()(const std::vector<std::vector<double>>& t) const {
      std::string out = "[";
      for (std::size_t i = 0; i < t.size(); ++i) out += (i ? ", " : "") + (*this)(t[i]);
      return out + "]";
    }
  };
  return std::visit(V{}, v);
}

// ---- TOML text of a parsed tree (used when overrides changed the file's content) ----------

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        else
          out += c;
    }
  }
  return out + "\"";
}

std::string bare_or_quoted(const std::string& key) {
  bool bare = !key.empty() && std::all_of(key.begin(), key.end(),
                                          [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-'; });
  return bare ? key : quote(key);
}

bool is_table_array(const Value& v) {
  return v.is_array() && !v.as_array().empty() &&
         std::all_of(v.as_array().begin(), v.as_array().end(), [](const Value& e) { return e.is_table(); });
}

std::string inline_text(const Value& v) {
  switch (v.type()) {
    case toml::value_t::boolean:
      return v.as_boolean() ? "true" : "false";
    case toml::value_t::integer:
      return std::to_string(v.as_integer());
    case toml::value_t::floating:
      return format_real(v.as_floating());
    case toml::value_t::string:
      return quote(v.as_string().str);
    case toml::value_t::array: {
      std::string out = "[";
      bool first = true;
      for (const auto& e : v.as_array()) {
        out += (first ? "" : ", ") + inline_text(e);
        first = false;
      }
      return out + "]";
    }
    case toml::value_t::table: {
      std::string out = "{";
      bool first = true;
      for (const auto& [k, e] : v.as_table()) {
        out += (first ? " " : ", ") + bare_or_quoted(k) + " = " + inline_text(e);
        first = false;
      }
      return out + (first ? "}" : " }");
    }
    default: {
      std::ostringstream os;
      os << v;
      return os.str();
    }
  }
}

/// Keys of a table in the order they were written (by source line), new keys last.
std::vector<std::pair<std::string, const Value*>> ordered(const toml::table& t) {
  std::vector<std::pair<std::string, const Value*>> out;
  for (const auto& [k, v] : t) out.emplace_back(k, &v);
  auto line = [](const Value* v) {
    auto loc = v->location();
    bool from_file = loc.file_name().rfind("--set", 0) != 0;
    return from_file ? static_cast<std::uint64_t>(loc.line()) : std::uint64_t(1) << 40;
  };
  std::stable_sort(out.begin(), out.end(), [&](const auto& a, const auto& b) {
    auto la = line(a.second), lb = line(b.second);
    return la != lb ? la < lb : a.first < b.first;
  });
  return out;
}

void write_table(std::ostringstream& os, const toml::table& t, const std::string& path, bool header) {
  auto items = ordered(t);
  bool any_scalar = false;
  for (const auto& [k, v] : items)
    if (!v->is_table() && !is_table_array(*v)) any_scalar = true;
  if (header && (any_scalar || t.empty())) os << "\n[" << path << "]\n";
  for (const auto& [k, v] : items)
    if (!v->is_table() && !is_table_array(*v)) os << bare_or_quoted(k) << " = " << inline_text(*v) << "\n";
  for (const auto& [k, v] : items) {
    std::string sub = path.empty() ? bare_or_quoted(k) : path + "." + bare_or_quoted(k);
    if (v->is_table()) {
      write_table(os, v->as_table(), sub, true);
    } else if (is_table_array(*v)) {
      for (const auto& e : v->as_array()) {
        os << "\n[[" << sub << "]]\n";
        const auto& et = e.as_table();
        // Scalars of an array item first, then its sub-tables as inline tables (valid TOML).
        for (const auto& [ek, ev] : ordered(et))
          if (!ev->is_table() && !is_table_array(*ev)) os << bare_or_quoted(ek) << " = " << inline_text(*ev) << "\n";
        for (const auto& [ek, ev] : ordered(et))
          if (ev->is_table() || is_table_array(*ev)) os << bare_or_quoted(ek) << " = " << inline_text(*ev) << "\n";
      }
    }
  }
}

}  // namespace

std::string schema_form(const std::string& path) {
  std::string out;
  out.reserve(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] == '[') {
      out += "[]";
      while (i < path.size() && path[i] != ']') ++i;
    } else {
      out += path[i];
    }
  }
  return out;
}

// ---- Range -----------------------------------------------------------------------------------

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  if (min_open ? !(v > min) : !(v >= min)) return false;
  if (max_open ? !(v < max) : !(v <= max)) return false;
  return true;
}

std::string Range::describe() const {
  bool has_min = min > -1e299, has_max = max < 1e299;
  auto num = [](double d) { return fmt::format("{}", d); };
  if (has_min && has_max)
    return fmt::format("{}{}, {}{}", min_open ? "(" : "[", num(min), num(max), max_open ? ")" : "]");
  if (has_min) return fmt::format("{} {}", min_open ? ">" : ">=", num(min));
  if (has_max) return fmt::format("{} {}", max_open ? "<" : "<=", num(max));
  return "any";
}

// ---- Schema ----------------------------------------------------------------------------------

void Schema::sine_motion(const std::string& prefix) {
  real(prefix + "u_max", 0.0, "m/s", Range::any(), "sine: amplitude of the horizontal velocity.");
  real(prefix + "v_max", 0.0, "m/s", Range::any(), "sine: amplitude of the vertical velocity.");
  real(prefix + "period", std::nullopt, "s", Range::positive(), "sine: period of the motion.").optional();
}

void Schema::section(std::string path, std::string doc, bool optional) {
  sections_.push_back({std::move(path), optional, std::move(doc)});
}

void Schema::table_array(std::string path, std::string doc) {
  sections_.push_back({path + "[]", true, std::move(doc)});
}

KeyDef& Schema::add(KeyDef k) {
  if (find_key(k.path)) throw std::logic_error("schema: key declared twice: " + k.path);
  if (!find_section(parent_of(k.path)) && !parent_of(k.path).empty())
    throw std::logic_error("schema: key " + k.path + " has no declared section");
  keys_.push_back(std::move(k));
  return keys_.back();
}

KeyDef& Schema::boolean(std::string path, std::optional<bool> fallback, std::string doc) {
  KeyDef k{std::move(path), KeyType::Bool, {}, "-", Range::any(), {}, std::move(doc)};
  if (fallback) k.fallback = *fallback;
  return add(std::move(k));
}

KeyDef& Schema::integer(std::string path, std::optional<std::int64_t> fallback, std::string unit, Range range,
                        std::string doc) {
  KeyDef k{std::move(path), KeyType::Int, {}, std::move(unit), range, {}, std::move(doc)};
  if (fallback) k.fallback = *fallback;
  return add(std::move(k));
}

KeyDef& Schema::real(std::string path, std::optional<double> fallback, std::string unit, Range range, std::string doc) {
  KeyDef k{std::move(path), KeyType::Real, {}, std::move(unit), range, {}, std::move(doc)};
  if (fallback) k.fallback = *fallback;
  return add(std::move(k));
}

KeyDef& Schema::text(std::string path, std::optional<std::string> fallback, std::string doc) {
  KeyDef k{std::move(path), KeyType::String, {}, "-", Range::any(), {}, std::move(doc)};
  if (fallback) k.fallback = *fallback;
  return add(std::move(k));
}

KeyDef& Schema::option(std::string path, std::string fallback, std::vector<std::string> options, std::string doc) {
  KeyDef k{std::move(path), KeyType::String,    std::move(fallback), "-",
           Range::any(),    std::move(options), std::move(doc)};
  return add(std::move(k));
}

KeyDef& Schema::reals(std::string path, std::optional<std::vector<double>> fallback, std::string unit, Range range,
                      std::string doc) {
  KeyDef k{std::move(path), KeyType::RealArray, {}, std::move(unit), range, {}, std::move(doc)};
  if (fallback) k.fallback = *fallback;
  return add(std::move(k));
}

KeyDef& Schema::table(std::string path, std::size_t row_length, std::string unit, Range range, std::string doc) {
  KeyDef k{std::move(path), KeyType::RealTable, {}, std::move(unit), range, {}, std::move(doc)};
  k.row_length = row_length;
  return add(std::move(k));
}

const KeyDef* Schema::find_key(const std::string& path) const {
  for (const auto& k : keys_)
    if (k.path == path) return &k;
  return nullptr;
}

const SectionDef* Schema::find_section(const std::string& path) const {
  for (const auto& s : sections_)
    if (s.path == path) return &s;
  return nullptr;
}

std::string Schema::nearest(const std::string& path) const {
  std::string best;
  std::size_t best_d = std::string::npos;
  auto consider = [&](const std::string& cand) {
    std::size_t d = edit_distance(path, cand);
    // Same last component in another section is a strong hint too.
    auto last = [](const std::string& p) { return p.substr(p.rfind('.') + 1); };
    if (last(cand) == last(path) && d > 1) d = std::min(d, std::size_t(2));
    if (d < best_d) best_d = d, best = cand;
  };
  for (const auto& k : keys_) consider(k.path);
  for (const auto& s : sections_) consider(s.path);
  return best;
}

std::string Schema::describe(bool markdown) const {
  std::ostringstream os;
  auto default_text = [](const KeyDef& k) {
    if (std::holds_alternative<std::monostate>(k.fallback)) return std::string(k.required ? "required" : "(unset)");
    return format_value(k.fallback);
  };
  auto allowed = [](const KeyDef& k) {
    if (!k.options.empty()) {
      std::string s;
      for (const auto& o : k.options) s += (s.empty() ? "" : " | ") + o;
      return s;
    }
    if (k.type == KeyType::Bool || k.type == KeyType::String) return std::string("");
    return k.range.describe();
  };
  if (markdown) os << "| key | type | default | unit | allowed | description |\n|---|---|---|---|---|---|\n";
  for (const auto& s : sections_) {
    if (markdown)
      os << fmt::format("| **[{}]** | section{} | | | | {} |\n", s.path, s.optional ? ", optional" : "", s.doc);
    else
      os << fmt::format("\n[{}]{}  {}\n", s.path, s.optional ? " (optional)" : "", s.doc);
    for (const auto& k : keys_) {
      if (parent_of(k.path) != s.path) continue;
      if (markdown)
        os << fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", k.path, type_name(k.type), default_text(k), k.unit,
                          allowed(k), k.doc);
      else
        os << fmt::format("  {:<34} {:<8} default {:<12} unit {:<8} {:<16} {}\n", k.path, type_name(k.type),
                          default_text(k), k.unit, allowed(k), k.doc);
    }
  }
  return os.str();
}

// ---- Case ------------------------------------------------------------------------------------

struct Case::Shared {
  struct Entry {
    KeyValue value;
    std::string where;
    std::string dir;  // folder of the file the value was written in (relative paths)
  };
  std::map<std::string, Entry> values;         // instance path -> value
  std::map<std::string, std::string> present;  // sections present -> where
  std::map<std::string, std::size_t> counts;   // arrays of tables -> count
  std::string text, file, dir;
};

namespace {

struct Loader {
  const Schema& schema;
  std::string file;
  Case::Shared& out;

  std::string where_of(const Value& v) const {
    const auto& loc = v.location();
    if (loc.file_name().rfind("--set", 0) == 0) return loc.file_name();
    return fmt::format("{}:{}", loc.file_name(), loc.line());
  }

  [[noreturn]] void fail(const std::string& where, const std::string& message) const {
    throw InputError(fmt::format("{}: {}", where, message));
  }

  [[noreturn]] void wrong_type(const KeyDef& k, const Value& v, const std::string& path) const {
    fail(where_of(v), fmt::format("{} = {}: expected {} ({})", path, inline_text(v), type_name(k.type), k.doc));
  }

  KeyValue convert(const KeyDef& k, const Value& v, const std::string& path) const {
    auto bad_type = [&]() { wrong_type(k, v, path); };
    // `at`: which element of an array or table ("value 2", "row 1, value 3"), empty for a number.
    auto check_range = [&](double d, const std::string& at = "") {
      if (k.range.contains(d)) return;
      const std::string unit = k.unit.empty() || k.unit == "-" ? "" : " " + k.unit;
      const std::string value = at.empty() ? format_real(d) : inline_text(v);
      const std::string element = at.empty() ? "" : fmt::format("{} = {} ", at, format_real(d));
      if (!std::isfinite(d))
        fail(where_of(v), fmt::format("{} = {}: {}, allowed {}{} ({})", path, value,
                                      at.empty() ? "not a finite number" : element + "is not a finite number",
                                      k.range.describe(), unit, k.doc));
      fail(where_of(v), fmt::format("{} = {}: {}out of range, allowed {}{} ({})", path, value, element,
                                    k.range.describe(), unit, k.doc));
    };
    auto number = [&](const Value& e) -> double {
      if (e.is_integer()) return static_cast<double>(e.as_integer());
      if (e.is_floating()) return e.as_floating();
      wrong_type(k, v, path);
    };
    switch (k.type) {
      case KeyType::Bool:
        if (!v.is_boolean()) bad_type();
        return v.as_boolean();
      case KeyType::Int: {
        if (!v.is_integer()) bad_type();
        auto i = static_cast<std::int64_t>(v.as_integer());
        if (!k.range.contains(static_cast<double>(i)))
          fail(where_of(v), fmt::format("{} = {}: out of range, allowed {} ({})", path, i, k.range.describe(), k.doc));
        return i;
      }
      case KeyType::Real: {
        double d = number(v);
        check_range(d);
        return d;
      }
      case KeyType::String: {
        if (!v.is_string()) bad_type();
        std::string s = v.as_string().str;
        if (!k.options.empty() && std::find(k.options.begin(), k.options.end(), s) == k.options.end()) {
          std::string all, best;
          std::size_t best_d = std::string::npos;
          for (const auto& o : k.options) {
            all += (all.empty() ? "" : ", ") + o;
            if (auto d = edit_distance(s, o); d < best_d) best_d = d, best = o;
          }
          fail(where_of(v), fmt::format("{} = \"{}\": not one of {} (did you mean \"{}\"?)", path, s, all, best));
        }
        return s;
      }
      case KeyType::RealArray: {
        if (!v.is_array()) bad_type();
        std::vector<double> a;
        for (const auto& e : v.as_array()) {
          double d = number(e);
          check_range(d, fmt::format("value {}", a.size() + 1));
          a.push_back(d);
        }
        return a;
      }
      case KeyType::RealTable: {
        if (!v.is_array()) bad_type();
        std::vector<std::vector<double>> t;
        for (const auto& row : v.as_array()) {
          if (!row.is_array()) bad_type();
          std::vector<double> r;
          for (const auto& e : row.as_array()) {
            double d = number(e);
            check_range(d, fmt::format("row {}, value {}", t.size() + 1, r.size() + 1));
            r.push_back(d);
          }
          if (!k.row_lengths.empty()) {
            if (std::find(k.row_lengths.begin(), k.row_lengths.end(), r.size()) == k.row_lengths.end()) {
              std::string lengths;
              for (std::size_t n : k.row_lengths) lengths += (lengths.empty() ? "" : " or ") + std::to_string(n);
              fail(where_of(row), fmt::format("{}: row {} has {} values, expected {} ({})", path, t.size() + 1,
                                              r.size(), lengths, k.doc));
            }
            t.push_back(std::move(r));
            continue;
          }
          std::size_t want = k.row_length ? k.row_length : (t.empty() ? r.size() : t.front().size());
          if (r.size() != want)
            fail(where_of(row),
                 fmt::format("{}: row {} has {} values, expected {} ({})", path, t.size() + 1, r.size(), want, k.doc));
          t.push_back(std::move(r));
        }
        return t;
      }
    }
    wrong_type(k, v, path);
  }

  void unknown(const std::string& path, const Value& v) const {
    std::string near = schema.nearest(schema_form(path));
    fail(where_of(v), fmt::format("unknown key '{}'{}", path,
                                  near.empty() ? std::string() : fmt::format(" (did you mean '{}'?)", near)));
  }

  void walk(const toml::table& t, const std::string& path) {
    for (const auto& [key, v] : t) {
      std::string full = path.empty() ? key : path + "." + key;
      std::string form = schema_form(full);
      if (v.is_table()) {
        if (!schema.find_section(form)) unknown(full, v);
        out.present[full] = where_of(v);
        walk(v.as_table(), full);
      } else if (schema.find_section(form + "[]")) {
        if (!v.is_array() || (!v.as_array().empty() && !is_table_array(v)))
          fail(where_of(v), fmt::format("{}: expected an array of tables, [[{}]]", full, full));
        out.present[full] = where_of(v);
        std::size_t i = 0;
        for (const auto& item : v.as_array()) {
          std::string ipath = fmt::format("{}[{}]", full, i++);
          out.present[ipath] = where_of(item);
          walk(item.as_table(), ipath);
        }
        out.counts[full] = i;
      } else if (const KeyDef* k = schema.find_key(form)) {
        const std::string src = v.location().file_name();
        const bool from_file = src.rfind("--set", 0) != 0 && src != "unknown file";
        out.values[full] = {convert(*k, v, full), where_of(v),
                            from_file ? std::filesystem::path(src).parent_path().string() : out.dir};
      } else {
        if (schema.find_section(form) && !v.is_table())
          fail(where_of(v), fmt::format("{} is a section: write [{}] and its keys below it", full, full));
        unknown(full, v);
      }
    }
  }

  /// Sections present, plus the non-optional ones whose parent is present; defaults; required.
  void complete() {
    // Materialise required sections top-down (declaration order puts parents first).
    for (const auto& s : schema.sections()) {
      if (s.optional || s.path.find("[]") != std::string::npos) continue;
      std::string parent = parent_of(s.path);
      if ((parent.empty() || out.present.count(parent)) && !out.present.count(s.path)) out.present[s.path] = "default";
    }
    // Instance sections: top-level ones and every item of arrays of tables.
    std::vector<std::pair<std::string, std::string>> instances;  // (instance path, schema form)
    for (const auto& [p, w] : out.present) instances.emplace_back(p, schema_form(p));
    for (const auto& [inst, form] : instances) {
      // Items of an array of tables have the form "x[]"; the array's own entry has no section.
      const SectionDef* sec = schema.find_section(form);
      if (!sec) continue;
      for (const auto& k : schema.keys()) {
        if (parent_of(k.path) != form) continue;
        std::string ipath = inst + k.path.substr(form.size());
        if (out.values.count(ipath)) continue;
        if (!std::holds_alternative<std::monostate>(k.fallback)) {
          out.values[ipath] = {k.fallback, "default", out.dir};
        } else if (k.required) {
          const std::string& w = out.present[inst];
          fail(w == "default" ? file : w,
               fmt::format("required key '{}' is missing ({}{}{})", ipath, k.doc,
                           k.unit.empty() || k.unit == "-" ? "" : "; unit " + k.unit,
                           k.type == KeyType::Real || k.type == KeyType::Int ? "; allowed " + k.range.describe() : ""));
        }
      }
    }
  }
};

/// Split "a.b[2].c" into ("a", -1), ("b", 2), ("c", -1).
std::vector<std::pair<std::string, long>> split_path(const std::string& key, const std::string& arg) {
  std::vector<std::pair<std::string, long>> parts;
  std::string seg;
  std::istringstream is(key);
  while (std::getline(is, seg, '.')) {
    long index = -1;
    if (auto b = seg.find('['); b != std::string::npos) {
      if (seg.back() != ']') throw InputError(fmt::format("{}: bad index in key '{}'", arg, key));
      try {
        index = std::stol(seg.substr(b + 1, seg.size() - b - 2));
      } catch (...) {
        throw InputError(fmt::format("{}: bad index in key '{}'", arg, key));
      }
      if (index < 0) throw InputError(fmt::format("{}: index below 0 in key '{}'", arg, key));
      seg = seg.substr(0, b);
    }
    if (seg.empty()) throw InputError(fmt::format("{}: empty part in key '{}'", arg, key));
    parts.emplace_back(seg, index);
  }
  if (parts.empty()) throw InputError(fmt::format("{}: no key before '='", arg));
  return parts;
}

Value parse_override_value(const std::string& text, const std::string& arg) {
  std::istringstream is("v = " + text);
  try {
    auto doc = toml::parse(is, arg);
    return doc.at("v");
  } catch (const std::exception&) {
    // A bare word is taken as a string: --set coupling.scheme=serial.
    std::istringstream is2("v = " + quote(text));
    auto doc = toml::parse(is2, arg);
    return doc.at("v");
  }
}

void apply_override(Value& root, const std::string& arg) {
  auto eq = arg.find('=');
  if (eq == std::string::npos) throw InputError(fmt::format("--set {}: expected KEY=VALUE", arg));
  std::string key = trim(arg.substr(0, eq)), text = trim(arg.substr(eq + 1));
  std::string label = "--set " + key + "=" + text;
  auto parts = split_path(key, label);
  Value* node = &root;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto& [name, index] = parts[i];
    bool last = i + 1 == parts.size();
    if (!node->is_table())
      throw InputError(fmt::format("{}: '{}' is a value, not a section that could hold '{}'", label,
                                   i > 0 ? parts[i - 1].first : name, name));
    auto& table = node->as_table();
    if (last && index < 0) {
      table[name] = parse_override_value(text, label);
      return;
    }
    if (index >= 0) {
      auto it = table.find(name);
      if (it == table.end() || !it->second.is_array() || index >= static_cast<long>(it->second.as_array().size()))
        throw InputError(fmt::format("{}: there is no [[{}]] number {} in the case", label, name, index));
      node = &it->second.as_array()[static_cast<std::size_t>(index)];
      if (last) throw InputError(fmt::format("{}: give a key inside {}[{}]", label, name, index));
    } else {
      auto it = table.find(name);
      if (it == table.end()) {
        // A new section: parsed from text, so that it carries the override as its location.
        std::istringstream is("[" + bare_or_quoted(name) + "]\n");
        it = table.emplace(name, toml::parse(is, label).at(name)).first;
      }
      node = &it->second;
    }
  }
}

/// A case file is UTF-8 text: a NUL byte (a binary file) or a byte sequence that is not UTF-8 is
/// reported with its line and column, before the TOML parser sees it (its message would be about
/// an invalid key, whatever the byte's place).
void check_text(const std::string& text, const std::string& name) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == 0)
      throw InputError(
          fmt::format("{}:{}:{}: a NUL byte: this is not a text file (a case file is UTF-8 TOML)", name, line, column));
    std::size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    bool ok = len > 0 && i + len <= text.size();
    for (std::size_t k = 1; ok && k < len; ++k) ok = (static_cast<unsigned char>(text[i + k]) >> 6) == 0x2;
    if (ok && len == 2) ok = c >= 0xc2;  // no overlong forms
    if (ok && len == 3) {
      const auto c1 = static_cast<unsigned char>(text[i + 1]);
      ok = !(c == 0xe0 && c1 < 0xa0) && !(c == 0xed && c1 >= 0xa0);  // overlong, surrogates
    }
    if (ok && len == 4) {
      const auto c1 = static_cast<unsigned char>(text[i + 1]);
      ok = c <= 0xf4 && !(c == 0xf0 && c1 < 0x90) && !(c == 0xf4 && c1 >= 0x90);
    }
    if (!ok)
      throw InputError(
          fmt::format("{}:{}:{}: byte 0x{:02x} is not UTF-8 (a case file is UTF-8 TOML; a binary file, "
                      "or text saved in another encoding?)",
                      name, line, column, c));
    if (c == '\n')
      ++line, column = 1;
    else
      ++column;
    i += len;
  }
}

Value parse_toml(std::istream& is, const std::string& name) {
  std::string text{std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>()};
  check_text(text, name);
  std::istringstream in(text);
  try {
    return toml::parse(in, name);
  } catch (const toml::syntax_error& e) {
    std::string what = e.what();
    std::string first = what.substr(0, what.find('\n'));
    if (first.rfind("[error] ", 0) == 0) first = first.substr(8);
    throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}\n{}", name, e.location().line(),
                                 e.location().column(), first, what));
  }
}

/// Tables merge key by key; anything else (numbers, arrays, arrays of tables) is replaced whole.
void merge_into(Value& base, const Value& over) {
  for (const auto& [k, v] : over.as_table()) {
    auto& t = base.as_table();
    auto it = t.find(k);
    if (it != t.end() && it->second.is_table() && v.is_table())
      merge_into(it->second, v);
    else
      t[k] = v;
  }
}

/// A case may start from another: `base = "takayama2004.toml"` (relative to the case file) at the
/// top; its own keys then override the base's. Returns the merged tree and the files it read.
Value parse_with_base(std::istream& is, const std::string& name, std::vector<std::string>& chain) {
  Value root = parse_toml(is, name);
  chain.push_back(name);
  if (!root.is_table() || !root.contains("base")) return root;
  const Value& b = root.at("base");
  const std::string where = fmt::format("{}:{}", name, b.location().line());
  if (!b.is_string()) throw InputError(where + ": base: expected a string, the case file to start from");
  std::filesystem::path dir = std::filesystem::path(name).parent_path();
  std::string path = (dir / b.as_string().str).string();
  std::error_code ec;
  const auto same = [&](const std::string& a) {
    return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(path, ec);
  };
  if (std::any_of(chain.begin(), chain.end(), same)) {
    std::string cycle;
    for (const auto& f : chain) cycle += f + " -> ";
    throw InputError(
        fmt::format("{}: base = \"{}\": a cycle of base cases: {}{}", where, b.as_string().str, cycle, path));
  }
  if (chain.size() > 8) throw InputError(where + ": base: more than 8 files deep");
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path, ec))
    throw InputError(fmt::format("{}: base = \"{}\": cannot open {}{}", where, b.as_string().str, path,
                                 std::filesystem::is_directory(path, ec) ? " (a folder)" : ""));
  Value merged = parse_with_base(in, path, chain);
  root.as_table().erase("base");
  merge_into(merged, root);
  return merged;
}

Case load_from_stream(std::istream& is, const std::string& text, const std::string& name,
                      const std::vector<std::string>& overrides, const Schema& schema) {
  std::vector<std::string> chain;
  Value root = parse_with_base(is, name, chain);
  for (const auto& o : overrides) apply_override(root, o);

  auto shared = std::make_shared<Case::Shared>();
  shared->file = name;
  shared->dir = std::filesystem::path(name).parent_path().string();
  if (overrides.empty() && chain.size() == 1) {
    shared->text = text;
  } else {
    // The stored text must stand alone: the merged tree, written out.
    std::ostringstream os;
    os << "# " << name;
    for (std::size_t i = 1; i < chain.size(); ++i) os << (i == 1 ? " on top of " : ", on top of ") << chain[i];
    if (!overrides.empty()) os << ", with overrides:";
    for (const auto& o : overrides) os << " --set " << o;
    os << "\n";
    write_table(os, root.as_table(), "", false);
    shared->text = os.str();
  }
  Loader loader{schema, name, *shared};
  loader.walk(root.as_table(), "");
  loader.complete();
  Case c;
  c.shared_ = std::move(shared);
  return c;
}

}  // namespace

Case load_case(const std::string& file, const std::vector<std::string>& overrides, const Schema& schema) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw InputError(fmt::format("{}: a folder, not a case file", file));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the case file", file));
  std::stringstream buf;
  buf << in.rdbuf();
  std::string text = buf.str();
  std::istringstream is(text);
  return load_from_stream(is, text, file, overrides, schema);
}

Case load_case_text(const std::string& text, const std::string& name, const std::vector<std::string>& overrides,
                    const Schema& schema) {
  std::istringstream is(text);
  return load_from_stream(is, text, name, overrides, schema);
}

namespace {
const Case::Shared::Entry& entry(const Case& c, const std::string& path) {
  auto it = c.shared_->values.find(c.prefix_ + path);
  if (it == c.shared_->values.end())
    throw RunError(
        fmt::format("internal: case key '{}' has no value (not in the schema, or optional and unset: "
                    "check has() first)",
                    c.prefix_ + path));
  return it->second;
}
template <class T>
const T& get(const Case& c, const std::string& path) {
  const auto& e = entry(c, path);
  if (const T* v = std::get_if<T>(&e.value)) return *v;
  throw RunError(fmt::format("internal: case key '{}' read with the wrong type", c.prefix_ + path));
}
}  // namespace

bool Case::has(const std::string& path) const {
  std::string p = prefix_ + path;
  if (shared_->present.count(p)) return true;
  auto it = shared_->values.find(p);
  return it != shared_->values.end() && !std::holds_alternative<std::monostate>(it->second.value);
}

bool Case::given(const std::string& path) const {
  auto it = shared_->values.find(prefix_ + path);
  return it != shared_->values.end() && it->second.where != "default" &&
         !std::holds_alternative<std::monostate>(it->second.value);
}

bool Case::flag(const std::string& path) const { return get<bool>(*this, path); }
std::int64_t Case::integer(const std::string& path) const { return get<std::int64_t>(*this, path); }
double Case::real(const std::string& path) const { return get<double>(*this, path); }
const std::string& Case::text(const std::string& path) const { return get<std::string>(*this, path); }
const std::vector<double>& Case::reals(const std::string& path) const { return get<std::vector<double>>(*this, path); }
const std::vector<std::vector<double>>& Case::table(const std::string& path) const {
  return get<std::vector<std::vector<double>>>(*this, path);
}

std::size_t Case::count(const std::string& path) const {
  auto it = shared_->counts.find(prefix_ + path);
  return it == shared_->counts.end() ? 0 : it->second;
}

Case Case::item(const std::string& path, std::size_t i) const {
  if (i >= count(path)) throw RunError(fmt::format("internal: {}{}[{}] does not exist", prefix_, path, i));
  Case c = *this;
  c.prefix_ = fmt::format("{}{}[{}].", prefix_, path, i);
  return c;
}

Case Case::section(const std::string& path) const {
  Case c = *this;
  c.prefix_ = prefix_ + path + ".";
  return c;
}

std::string Case::where(const std::string& path) const {
  std::string p = prefix_ + path;
  if (auto it = shared_->values.find(p); it != shared_->values.end())
    return it->second.where == "default" ? shared_->file + " (default of " + p + ")" : it->second.where;
  if (auto it = shared_->present.find(p); it != shared_->present.end())
    return it->second == "default" ? shared_->file : it->second;
  return shared_->file;
}

void Case::fail(const std::string& path, const std::string& message) const {
  std::string p = prefix_ + path;
  auto it = shared_->values.find(p);
  if (it != shared_->values.end() && !std::holds_alternative<std::monostate>(it->second.value))
    throw InputError(fmt::format("{}: {} = {}: {}", where(path), p, format_value(it->second.value), message));
  throw InputError(fmt::format("{}: {}: {}", where(path), p, message));
}

const std::string& Case::text_after_overrides() const { return shared_->text; }
const std::string& Case::file() const { return shared_->file; }

std::map<std::string, std::string> Case::values_text() const {
  std::map<std::string, std::string> out;
  for (const auto& [path, e] : shared_->values)
    if (!std::holds_alternative<std::monostate>(e.value)) out[path] = format_value(e.value);
  for (const auto& [path, n] : shared_->counts) out[path + "[]"] = std::to_string(n);
  return out;
}

std::string Case::path_of(const std::string& key) const {
  const auto& e = entry(*this, key);
  std::filesystem::path p(text(key));
  const std::string& dir = e.where == "default" ? shared_->dir : e.dir;
  if (p.is_absolute() || dir.empty()) return p.string();
  return (std::filesystem::path(dir) / p).lexically_normal().string();
}

}  // namespace cosim
