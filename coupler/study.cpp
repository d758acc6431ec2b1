// `coupler study`: a sweep of runs of one case, each run's error against its wall time.
//
// C++ here: reading and checking the study file (the project's schema, file:line errors, every
// swept value checked against its case key), the jobs, running them, the skip of finished ones,
// the errors against the reference, the Pareto front and the tables. Python (tools/): the metric
// of one run (h5py reads the run's files; the dam-break front is tools/flume_dambreak.py's) and
// the picture (matplotlib).
#include "study.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <thread>
#include <toml.hpp>

#include "cosim/errors.hpp"
#include "supervisor.hpp"

namespace coupler::study {

namespace fs = std::filesystem;

namespace {

/// Metric kinds of tools/study_metric.py and what their quantity is.
struct MetricKind {
  const char* name;
  bool is_error;  // the quantity is an error already (data or none as reference)
  const char* program;
};
constexpr MetricKind kMetrics[] = {
    {"dambreak_front", true, "flume"},      // front RMS against Martin & Moyce at the best shift
    {"volume", true, "flume"},              // largest |V - V0| / V0 of /diagnostics/volume
    {"wave_height", false, "flume"},        // mean zero-up-crossing height at a gauge over a window
    {"caisson_slide", false, "dem"},        // the caisson's horizontal displacement at the end
    {"caisson_settlement", false, "dem"},   // the caisson's vertical displacement at the end (down > 0)
    {"caisson_force_range", false, "dem"},  // max - min of the caisson's vertical force over a window
};

const MetricKind& metric_kind(const std::string& name) {
  for (const auto& m : kMetrics)
    if (name == m.name) return m;
  throw cosim::RunError("unknown metric " + name);  // the schema's options keep this out
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

/// A value as --set writes it: integers without a decimal point, reals in their shortest form.
std::string value_text(double v, cosim::KeyType type) {
  if (type == cosim::KeyType::Int) return fmt::format("{}", static_cast<long long>(v));
  return fmt::format("{}", v);
}

/// The folder-name part of a key: its last component, "dem.pair[0].stiffen" -> "stiffen".
std::string leaf(const std::string& key) {
  auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

std::string folder_safe(std::string s) {
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '-' && ch != '+') ch = '_';
  return s;
}

/// The tools/ folder: $COSIM_TOOLS, else beside the build's bin/ (build/bin -> tools), else the
/// source tree the coupler was built from.
std::string tools_dir() {
  if (const char* env = std::getenv("COSIM_TOOLS")) return env;
  const fs::path near = fs::path(own_bin_dir()) / ".." / ".." / "tools" / "study_metric.py";
  if (fs::exists(near)) return fs::weakly_canonical(near.parent_path()).string();
  return COSIM_TOOLS_DIR;
}

}  // namespace

const cosim::Schema& study_schema() {
  static const cosim::Schema s = [] {
    using cosim::Range;
    cosim::Schema s;
    s.section("study", "A sweep of runs of one case and the error of each against its wall time.", false);
    s.text("study.title", "", "Title of the tables and the picture.");
    s.text("study.doc", "", "What the study shows and which default it supports (printed above the table).");
    s.text("study.case", std::nullopt, "The case file, relative to the study file.");
    s.option("study.program", "flume", {"flume", "dem", "coupler"},
             "The executable that runs the case: `PROGRAM run CASE --out RUN/...`.");
    s.boolean("study.pack", false,
              "dem or coupler: each run first packs its mound with its own overrides (`dem pack CASE --out "
              "RUN/mound.h5`) and starts from it (dem.particles.file), so that a swept key of the stones (their "
              "springs, their shapes, the pack's seed) holds from the deposit on; the wall time is the pack's and the "
              "run's.");
    s.text("study.set", "",
           "Overrides of every run, KEY=VALUE separated by spaces, as --set takes them (e.g. \"run.end_time=1\").");
    s.text("study.quick_set", "", "Overrides added with --quick (e.g. a shorter run), as study.set.");
    s.option("study.combine", "product", {"product", "zip"},
             "product: every combination of the sweeps' values; zip: the i-th values of all sweeps together "
             "(equal lengths).");
    s.table_array("study.sweep", "A case key and the values it takes.");
    s.text("study.sweep[].key", std::nullopt, "The case key, as --set names it (flume.grid.refine).");
    s.reals("study.sweep[].values", std::nullopt, "-", Range::any(),
            "The values of a numeric key, coarse to fine (the last is the finest run).")
        .optional();
    s.text("study.sweep[].words", std::nullopt, "The values of a text key, separated by spaces.").optional();
    s.reals("study.sweep[].quick", std::nullopt, "-", Range::any(), "The values with --quick (default: values).")
        .optional();
    s.text("study.sweep[].quick_words", std::nullopt, "The words with --quick (default: words).").optional();
    s.section("study.metric", "What is measured of each run (tools/study_metric.py).", false);
    std::vector<std::string> kinds;
    for (const auto& m : kMetrics) kinds.push_back(m.name);
    s.option("study.metric.kind", "dambreak_front", kinds,
             "dambreak_front: front RMS against Martin & Moyce at the best shift (an error); volume: largest "
             "|V - V0| / V0 (an error); wave_height: mean zero-up-crossing height at a gauge (m); caisson_slide, "
             "caisson_settlement: the caisson's displacement at the end (m); caisson_force_range: max - min of its "
             "vertical non-contact force over a window (N; a coupled run's limit cycle).");
    s.integer("study.metric.gauge", 0, "-", Range::non_negative(), "wave_height: the gauge's index in /probes/x.");
    s.reals("study.metric.window", std::nullopt, "s", Range::non_negative(),
            "wave_height, caisson_force_range: the time window [t0, t1] (default: the record's second half).")
        .optional();
    s.section("study.reference", "What the quantity is compared with.", false);
    s.option("study.reference.kind", "finest", {"data", "value", "finest", "mean", "none"},
             "data: a measured series (study.reference.file), the metric's quantity is the error; value: a theory "
             "value; finest: the sweep's last run; mean: the mean of the sweep's runs (an ensemble, e.g. of "
             "dem.pack.seed: each run's deviation from it, the table's caption its mean, spread and range); none: the "
             "quantity is an error itself.");
    s.text("study.reference.file", std::nullopt, "data: the data file, relative to the study file.").optional();
    s.real("study.reference.value", std::nullopt, "-", Range::any(), "value: the theory value of the quantity.")
        .optional();
    s.text("study.reference.source", "", "Where the reference comes from (REFERENCES.md), for the caption.");
    return s;
  }();
  return s;
}

Study load_study(const std::string& file, const std::vector<std::string>& overrides, bool quick) {
  const cosim::Case c = cosim::load_case(file, overrides, study_schema());
  Study s;
  s.file = file;
  s.file_stem = fs::path(file).stem().string();
  s.name = s.file_stem + (quick ? "-quick" : "");
  s.title = c.text("study.title").empty() ? s.name : c.text("study.title");
  s.doc = c.text("study.doc");
  s.case_file = fs::weakly_canonical(c.path_of("study.case")).string();
  if (!fs::is_regular_file(s.case_file)) c.fail("study.case", "no such file: " + s.case_file);
  s.program = c.text("study.program");
  s.pack = c.flag("study.pack");
  if (s.pack && s.program == "flume")
    c.fail("study.pack", "packs a DEM mound: needs study.program = \"dem\" or \"coupler\"");
  s.metric = c.text("study.metric.kind");

  // The metric and its reference must fit together.
  const MetricKind& m = metric_kind(s.metric);
  if (s.program != m.program && s.program != "coupler")
    c.fail("study.program",
           fmt::format("metric {} reads the {} file; allowed {} or coupler", s.metric, m.program, m.program));
  const std::string ref = c.text("study.reference.kind");
  if (m.is_error && ref != "data" && ref != "none")
    c.fail("study.reference.kind", fmt::format("metric {} is an error itself; allowed data or none", s.metric));
  if (!m.is_error && ref != "value" && ref != "finest" && ref != "mean")
    c.fail("study.reference.kind", fmt::format("metric {} is a quantity; allowed value, finest or mean", s.metric));
  if (s.metric == "dambreak_front" && ref != "data")
    c.fail("study.reference.kind", "dambreak_front compares with measured fronts; allowed data");
  s.reference = ref == "data"    ? Reference::Data
                : ref == "none"  ? Reference::None
                : ref == "value" ? Reference::Value
                : ref == "mean"  ? Reference::Mean
                                 : Reference::Finest;
  if (s.reference == Reference::Data) {
    if (!c.has("study.reference.file")) c.fail("study.reference", "kind data needs study.reference.file");
    const std::string data = c.path_of("study.reference.file");
    if (!fs::is_regular_file(data)) c.fail("study.reference.file", "no such file: " + data);
    s.metric_args = {"--data", fs::weakly_canonical(data).string()};
    s.reference_text = "data " + fs::path(data).filename().string();
  }
  if (s.reference == Reference::Value) {
    if (!c.has("study.reference.value")) c.fail("study.reference", "kind value needs study.reference.value");
    s.reference_value = c.real("study.reference.value");
    if (s.reference_value == 0) c.fail("study.reference.value", "a relative error needs a non-zero value");
    s.reference_text = fmt::format("value {}", s.reference_value);
  }
  if (s.reference == Reference::Finest) s.reference_text = "the finest run (the last of the sweep)";
  if (s.reference == Reference::None) s.reference_text = "none (the quantity is an error)";
  if (s.reference == Reference::Mean) s.reference_text = "the mean of the sweep's finished runs";
  if (!c.text("study.reference.source").empty()) s.reference_text += ", " + c.text("study.reference.source");
  if (s.metric == "wave_height") s.metric_args = {"--gauge", std::to_string(c.integer("study.metric.gauge"))};
  if (s.metric == "wave_height" || s.metric == "caisson_force_range") {
    if (c.has("study.metric.window")) {
      const auto& w = c.reals("study.metric.window");
      if (w.size() != 2 || !(w[1] > w[0])) c.fail("study.metric.window", "expected [t0, t1] with t1 > t0");
      s.metric_args.insert(s.metric_args.end(), {"--window", fmt::format("{}", w[0]), fmt::format("{}", w[1])});
    }
  }

  // The sweeps: each value checked against its case key, at the study's line.
  const cosim::Schema& keys = cosim::full_schema();
  const std::size_t n_sweeps = c.count("study.sweep");
  if (n_sweeps == 0) c.fail("study", "no [[study.sweep]]: a study sweeps at least one key");
  std::vector<std::vector<std::string>> values(n_sweeps);
  for (std::size_t i = 0; i < n_sweeps; ++i) {
    const cosim::Case w = c.item("study.sweep", i);
    const std::string key = w.text("key");
    const cosim::KeyDef* k = keys.find_key(cosim::schema_form(key));
    if (!k) {
      const std::string near = keys.nearest(cosim::schema_form(key));
      w.fail("key", "not a case key" + (near.empty() ? std::string() : fmt::format(" (did you mean '{}'?)", near)));
    }
    const bool text_key = k->type == cosim::KeyType::String || k->type == cosim::KeyType::Bool;
    const bool numeric_key = k->type == cosim::KeyType::Int || k->type == cosim::KeyType::Real;
    if (!text_key && !numeric_key) w.fail("key", "an array or a table; a study sweeps numbers and words");
    const char* list = text_key ? (quick && w.has("quick_words") ? "quick_words" : "words")
                                : (quick && w.has("quick") ? "quick" : "values");
    if (!w.has(list))
      w.fail("key", fmt::format("give its {} (a {} key)", text_key ? "words" : "values", text_key ? "text" : "number"));
    if (text_key) {
      for (const auto& v : words(w.text(list))) {
        if (k->type == cosim::KeyType::Bool && v != "true" && v != "false")
          w.fail(list, fmt::format("\"{}\" is not true or false ({}: {})", v, key, k->doc));
        if (!k->options.empty() && std::find(k->options.begin(), k->options.end(), v) == k->options.end()) {
          std::string all;
          for (const auto& o : k->options) all += (all.empty() ? "" : ", ") + o;
          w.fail(list, fmt::format("\"{}\" is not one of {} ({})", v, all, key));
        }
        values[i].push_back(v);
      }
    } else {
      const auto& vs = w.reals(list);
      for (std::size_t j = 0; j < vs.size(); ++j) {
        const double v = vs[j];
        const std::string unit = k->unit.empty() || k->unit == "-" ? "" : " " + k->unit;
        if (k->type == cosim::KeyType::Int && v != std::floor(v))
          w.fail(list, fmt::format("value {} = {} is not an integer ({} is one: {})", j + 1, v, key, k->doc));
        if (!k->range.contains(v))
          w.fail(list, fmt::format("value {} = {} is out of range for {}, allowed {}{} ({})", j + 1, v, key,
                                   k->range.describe(), unit, k->doc));
        values[i].push_back(value_text(v, k->type));
      }
    }
    if (values[i].empty()) w.fail(list, "no values");
    s.keys.push_back(key);
  }

  // The jobs: product or zip of the sweeps.
  const std::vector<std::string> fixed = [&] {
    auto f = words(c.text("study.set"));
    if (quick)
      for (auto& q : words(c.text("study.quick_set"))) f.push_back(q);
    return f;
  }();
  std::vector<std::vector<std::size_t>> combos;
  if (c.text("study.combine") == "zip") {
    for (std::size_t i = 1; i < n_sweeps; ++i)
      if (values[i].size() != values[0].size())
        c.item("study.sweep", i)
            .fail("key", fmt::format("zip needs sweeps of equal length: {} values here, {} in the first",
                                     values[i].size(), values[0].size()));
    for (std::size_t j = 0; j < values[0].size(); ++j) combos.push_back(std::vector<std::size_t>(n_sweeps, j));
  } else {
    combos.push_back({});
    for (std::size_t i = 0; i < n_sweeps; ++i) {
      std::vector<std::vector<std::size_t>> next;
      for (const auto& partial : combos)
        for (std::size_t j = 0; j < values[i].size(); ++j) {
          next.push_back(partial);
          next.back().push_back(j);
        }
      combos = std::move(next);
    }
  }
  std::set<std::string> leaves;
  for (const auto& k : s.keys) leaves.insert(leaf(k));
  const bool short_names = leaves.size() == s.keys.size();
  std::set<std::string> names;
  for (const auto& combo : combos) {
    Job j;
    j.overrides = fixed;
    for (std::size_t i = 0; i < n_sweeps; ++i) {
      const std::string& v = values[i][combo[i]];
      j.values.push_back(v);
      j.overrides.push_back(s.keys[i] + "=" + v);
      j.name += (j.name.empty() ? "" : "_") + folder_safe((short_names ? leaf(s.keys[i]) : s.keys[i]) + "-" + v);
    }
    if (!names.insert(j.name).second) c.fail("study.sweep", "the run " + j.name + " comes twice: repeated values");
    // The case with these overrides must load: its schema checks every key.
    try {
      cosim::load_case(s.case_file, j.overrides);
    } catch (const cosim::InputError& e) {
      throw cosim::InputError(fmt::format("{}: run {}: {}", c.where("study.sweep"), j.name, e.what()));
    }
    s.jobs.push_back(std::move(j));
  }
  return s;
}

std::vector<bool> pareto_front(const std::vector<double>& wall, const std::vector<double>& error,
                               const std::vector<bool>& has) {
  std::vector<bool> front(wall.size(), false);
  for (std::size_t i = 0; i < wall.size(); ++i) {
    if (!has[i]) continue;
    bool dominated = false;
    for (std::size_t j = 0; j < wall.size() && !dominated; ++j)
      dominated =
          j != i && has[j] && wall[j] <= wall[i] && error[j] <= error[i] && (wall[j] < wall[i] || error[j] < error[i]);
    front[i] = !dominated;
  }
  return front;
}

/// Mean, standard deviation (n - 1), least and largest of the finished runs' quantities; n.
struct Spread {
  double mean = std::numeric_limits<double>::quiet_NaN(), sd = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  int n = 0;
};
Spread spread(const std::vector<Outcome>& out) {
  Spread r;
  double sum = 0, sum2 = 0;
  for (const auto& o : out)
    if (o.status == "ok" && std::isfinite(o.quantity)) {
      r.lo = std::min(r.lo, o.quantity), r.hi = std::max(r.hi, o.quantity);
      sum += o.quantity, ++r.n;
    }
  if (r.n == 0) return r;
  r.mean = sum / r.n;
  for (const auto& o : out)
    if (o.status == "ok" && std::isfinite(o.quantity)) sum2 += (o.quantity - r.mean) * (o.quantity - r.mean);
  r.sd = r.n > 1 ? std::sqrt(sum2 / (r.n - 1)) : 0.0;
  return r;
}

void score(const Study& s, std::vector<Outcome>& out) {
  const std::size_t ref = out.size() - 1;  // Finest: the last job
  const Spread ensemble = spread(out);     // Mean
  for (std::size_t i = 0; i < out.size(); ++i) {
    Outcome& o = out[i];
    o.has_error = false;
    if (o.status != "ok" || !std::isfinite(o.quantity)) continue;
    switch (s.reference) {
      case Reference::Data:
      case Reference::None:
        o.error = std::abs(o.quantity);
        break;
      case Reference::Value:
        o.error = std::abs(o.quantity - s.reference_value) / std::abs(s.reference_value);
        break;
      case Reference::Finest:
        if (i == ref || out[ref].status != "ok" || !std::isfinite(out[ref].quantity) || out[ref].quantity == 0)
          continue;
        o.error = std::abs(o.quantity - out[ref].quantity) / std::abs(out[ref].quantity);
        break;
      case Reference::Mean:
        if (ensemble.n < 2 || ensemble.mean == 0) continue;
        o.error = std::abs(o.quantity - ensemble.mean) / std::abs(ensemble.mean);
        break;
    }
    o.has_error = std::isfinite(o.error);
  }
  std::vector<double> wall, error;
  std::vector<bool> has;
  for (const auto& o : out) wall.push_back(o.wall_seconds), error.push_back(o.error), has.push_back(o.has_error);
  const auto front = pareto_front(wall, error, has);
  // an ensemble's runs are realisations, not settings to choose from: no front
  for (std::size_t i = 0; i < out.size(); ++i) out[i].pareto = s.reference != Reference::Mean && front[i];
}

namespace {

/// The job's script: the solver's command line with its case, overrides and folder, timed, then
/// the metric, which writes done.toml. The text is the job's identity: a changed study rewrites it
/// and reruns the job.
std::string job_script(const Study& s, const Job& j, const std::string& bin, const std::string& tools) {
  const std::string out = s.program == "coupler" ? "." : s.program + ".h5";
  std::string set;
  for (const auto& o : j.overrides) set += " --set " + shell_quote(o);
  std::string metric;
  for (const auto& a : s.metric_args) metric += " " + shell_quote(a);
  // with a pack: the pack, then the run from it, timed together as one group (a failed pack skips
  // the run; `time a && b` would time a alone)
  std::string solve = fmt::format("{} run {} --out {} --quiet{} > log.txt 2>&1", shell_quote(bin + "/" + s.program),
                                  shell_quote(s.case_file), out, set);
  if (s.pack)
    solve = fmt::format(
        "{{ {0} pack {1} --out mound.h5 --quiet{2} > log.txt 2>&1 && {4} run {1} --out {3} --quiet{2} --set "
        "\"dem.particles.file=$PWD/mound.h5\" >> log.txt 2>&1; }}",
        shell_quote(bin + "/dem"), shell_quote(s.case_file), set, out, shell_quote(bin + "/" + s.program));
  return fmt::format(
      "#!/bin/bash\n"
      "# Study {}, run {}: one job (its case, overrides and folder). It leaves done.toml when the\n"
      "# solver has finished (any exit status but a signal); `coupler study` skips it then.\n"
      "cd \"$(dirname \"$0\")\" || exit 1\n"
      "rm -f done.toml\n"
      "TIMEFORMAT='%R %U %S'  # wall, user and system seconds of the solver\n"
      "{{ time {}; }} 2> time.txt\n"
      "rc=$?\n"
      "exec /usr/bin/python3 {} {} . --exit $rc --time time.txt{} > metric.txt 2>&1\n",
      s.file_stem, j.name, solve, shell_quote(tools + "/study_metric.py"), s.metric, metric);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Outcome read_outcome(const fs::path& run) {
  Outcome o;
  o.status = "pending";
  const fs::path done = run / "done.toml";
  if (!fs::exists(done)) return o;
  try {
    const auto v = toml::parse(done.string());
    o.exit_code = static_cast<int>(toml::find<std::int64_t>(v, "exit"));
    o.wall_seconds = toml::find<double>(v, "wall_seconds");
    o.cpu_seconds = toml::find<double>(v, "cpu_seconds");
    o.quantity = toml::find<double>(v, "quantity");
    o.message = toml::find_or<std::string>(v, "message", "");
  } catch (const std::exception& e) {
    throw cosim::RunError(fmt::format("{}: unreadable ({}); delete it to rerun the job", done.string(), e.what()));
  }
  o.status = o.exit_code == 0                      ? (std::isfinite(o.quantity) ? "ok" : "no metric")
             : o.exit_code == cosim::kExitBadInput ? "refused"
                                                   : "failed";
  return o;
}

struct Running {
  pid_t pid;
  std::size_t job;
};

pid_t start_job(const fs::path& script) {
  const pid_t pid = fork();
  if (pid < 0) throw cosim::RunError(fmt::format("cannot start {}: fork failed", script.string()));
  if (pid == 0) {
    setpgid(0, 0);  // its own group: an interrupt stops the job and its solver together
    execl("/bin/bash", "bash", script.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);
  return pid;
}

void write_tables(const Study& s, const std::vector<Outcome>& out, const fs::path& dir, bool quick) {
  auto num = [](double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string("nan"); };
  {
    std::ofstream csv(dir / "study.csv");
    csv << "run";
    for (const auto& k : s.keys) csv << "," << k;
    csv << ",status,wall_s,cpu_s,quantity,error,pareto\n";
    for (std::size_t i = 0; i < out.size(); ++i) {
      const Outcome& o = out[i];
      csv << s.jobs[i].name;
      for (const auto& v : s.jobs[i].values) csv << "," << v;
      csv << "," << o.status << "," << num(o.wall_seconds) << "," << num(o.cpu_seconds) << "," << num(o.quantity) << ","
          << (o.has_error ? num(o.error) : "") << "," << (o.pareto ? 1 : 0) << "\n";
    }
  }
  std::ofstream md(dir / "study.md");
  md << "### " << s.title << "\n\n";
  if (!s.doc.empty()) md << s.doc << "\n\n";
  md << "| run |";
  for (const auto& k : s.keys) md << " `" << k << "` |";
  md << " status | wall s | " << s.metric << " | error | front |\n|---|";
  for (std::size_t i = 0; i < s.keys.size(); ++i) md << "---|";
  md << "---|---|---|---|---|\n";
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Outcome& o = out[i];
    md << "| " << s.jobs[i].name << " |";
    for (const auto& v : s.jobs[i].values) md << " " << v << " |";
    std::string status = o.status;
    if (!o.message.empty()) status += ": " + o.message;
    for (std::size_t at = 0; (at = status.find('|', at)) != std::string::npos; at += 2) status.replace(at, 1, "\\|");
    md << " " << status << " | " << (o.status == "pending" ? "" : fmt::format("{:.2f}", o.wall_seconds)) << " | "
       << (o.status == "ok" ? num(o.quantity) : "") << " | "
       << (o.has_error ? fmt::format("{:.3g}", o.error)
                       : (s.reference == Reference::Finest && i + 1 == out.size() ? "reference" : ""))
       << " | " << (o.pareto ? "yes" : "") << " |\n";
  }
  md << "\nReference: " << s.reference_text;
  if (s.reference == Reference::Mean) {
    const Spread e = spread(out);
    md << fmt::format(" ({} runs): {} {:.6g}, standard deviation {:.3g} ({:.3g} of the mean), range {:.6g} to {:.6g}",
                      e.n, s.metric, e.mean, e.sd, e.mean != 0 ? e.sd / std::abs(e.mean) : 0.0, e.lo, e.hi);
  }
  md << ". Made by `coupler study " << s.file << (quick ? " --quick" : "")
     << "`; wall seconds of the whole solver process (start-up and output included).\n";
}

}  // namespace

int run_study(const cosim::RunOptions& o, bool quick, int jobs) {
  const Study s = load_study(o.case_file, o.overrides, quick);
  const fs::path dir = o.out.empty() ? fs::path("runs") / "studies" / s.name : fs::path(o.out);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw cosim::InputError(fmt::format("--out {}: {}", dir.string(), ec.message()));
  const std::string bin = own_bin_dir(), tools = tools_dir();
  auto log = [&](const std::string& m) { cosim::log_line("study", o.quiet, m); };

  // Plan: a job is done when its script is unchanged and its done.toml is there.
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < s.jobs.size(); ++i) {
    const fs::path run = dir / s.jobs[i].name;
    const std::string script = job_script(s, s.jobs[i], bin, tools);
    fs::create_directories(run);
    const bool same = fs::exists(run / "job.sh") && slurp(run / "job.sh") == script;
    if (same && fs::exists(run / "done.toml")) continue;
    fs::remove(run / "done.toml");
    std::ofstream(run / "job.sh") << script;
    pending.push_back(i);
  }
  // coupled jobs side by side must not pin their solvers to the same cores (coupling.pin_cores)
  if (jobs > 1) setenv("COSIM_NO_PIN", "1", 1);
  log(fmt::format("{}: {} runs in {}, {} done, {} to run ({} at a time)", s.name, s.jobs.size(), dir.string(),
                  s.jobs.size() - pending.size(), pending.size(), jobs));

  std::vector<Running> running;
  std::size_t next = 0, finished = 0;
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && static_cast<int>(running.size()) < jobs) {
      const std::size_t j = pending[next++];
      running.push_back({start_job(dir / s.jobs[j].name / "job.sh"), j});
    }
    if (const int sig = cosim::interrupt_signal()) {
      for (const auto& r : running) kill(-r.pid, SIGTERM);
      for (const auto& r : running) waitpid(r.pid, nullptr, 0);
      log("stopped: the finished runs are kept; run the study again to go on");
      throw cosim::Interrupted{sig};
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    for (std::size_t r = 0; r < running.size(); ++r) {
      if (running[r].pid != pid) continue;
      const Job& j = s.jobs[running[r].job];
      const Outcome out = read_outcome(dir / j.name);
      ++finished;
      if (out.status == "pending")
        log(fmt::format("{} ({}/{}): the job ended ({}) without done.toml; see {}", j.name, finished, pending.size(),
                        describe_status(status), (dir / j.name / "metric.txt").string()));
      else
        log(fmt::format("{} ({}/{}): {} in {:.2f} s, {} = {:.6g}{}", j.name, finished, pending.size(), out.status,
                        out.wall_seconds, s.metric, out.quantity, out.message.empty() ? "" : "  " + out.message));
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(r));
      break;
    }
  }

  std::vector<Outcome> outcomes;
  for (const auto& j : s.jobs) outcomes.push_back(read_outcome(dir / j.name));
  score(s, outcomes);
  write_tables(s, outcomes, dir, quick);
  const std::string plot = fmt::format(
      "/usr/bin/python3 {} {} --title {} --out {}{}", shell_quote(tools + "/study_plot.py"),
      shell_quote((dir / "study.csv").string()), shell_quote(s.title), shell_quote((dir / "study.png").string()),
      s.reference == Reference::Mean ? " --ensemble " + shell_quote(s.metric) : std::string());
  if (std::system(plot.c_str()) != 0) log("the picture failed: " + plot);
  std::size_t pending_left = 0;
  for (const auto& out : outcomes) pending_left += out.status == "pending";
  log(fmt::format("wrote {}, study.md, study.png", (dir / "study.csv").string()));
  if (pending_left)
    throw cosim::RunError(
        fmt::format("{} of {} runs did not finish: see their log.txt and metric.txt", pending_left, outcomes.size()));
  return cosim::kExitOk;
}

}  // namespace coupler::study
