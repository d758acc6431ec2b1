// `coupler study STUDY.toml [--out DIR] [--quick] [--jobs N]`: error against run time.
//
// A study file (cases/studies/) names a case, the program that runs it (flume, dem or coupler),
// a sweep of settings (one or more case keys with their values, as a product or zipped), a metric
// and its reference. Each run of the sweep is an independent job: DIR/<run>/job.sh holds its
// command line (case, overrides, output folder), runs the solver, times it (wall and CPU
// seconds of the whole process) and calls the metric
// (tools/study_metric.py), which leaves DIR/<run>/done.toml (exit status, wall seconds, the
// metric's quantity). A rerun skips every run whose job.sh is unchanged and whose done.toml is
// there, so a study resumes after an interruption; the same job.sh files could go to a cluster
// scheduler. When all are done the study writes DIR/study.csv, DIR/study.md and DIR/study.png
// (error against wall seconds, log-log, the Pareto front marked; tools/study_plot.py).
#pragma once
#include <string>
#include <vector>

#include "cosim/case.hpp"
#include "cosim/cli.hpp"

namespace coupler::study {

/// The keys of a study file (docs/studies.md lists them).
const cosim::Schema& study_schema();

/// One job of a study: its folder name and the case overrides that make it.
struct Job {
  std::string name;                    // "refine-2", "stiffen-10_dt-2e-05"
  std::vector<std::string> values;     // one per sweep key, as passed to --set
  std::vector<std::string> overrides;  // KEY=VALUE, the study's fixed ones first
};

/// How a run's error follows from its quantity.
enum class Reference {
  Data,    // the metric compares with a data file itself: the error is the quantity
  None,    // the quantity is an error already (volume change)
  Value,   // |q - value| / |value|: a theory or an analytic value
  Finest,  // |q - q_ref| / |q_ref|, q_ref the last run of the sweep (its finest setting)
  Mean,    // |q - q_mean| / |q_mean| over the sweep's finished runs: an ensemble (seeds) and its scatter
};

struct Study {
  std::string file, file_stem, name, title, doc;  // name: the stem, "-quick" with --quick
  std::string case_file;                          // absolute
  std::string program;                            // flume, dem, coupler
  bool pack = false;                              // dem: each run packs its mound first (dem pack)
  std::string metric;                             // a kind of tools/study_metric.py
  std::vector<std::string> metric_args;
  Reference reference = Reference::None;
  double reference_value = 0;
  std::string reference_text;     // for the table's caption
  std::vector<std::string> keys;  // the swept keys
  std::vector<Job> jobs;
};

/// Read and check a study file; `quick` takes each sweep's quick values and study.quick_set.
/// Every swept value is checked against its case key's type and range (file:line of the study),
/// and every job's overrides against the case's schema.
Study load_study(const std::string& file, const std::vector<std::string>& overrides, bool quick);

/// What a finished job left in its done.toml.
struct Outcome {
  std::string status;  // "ok", "refused" (exit 2), "failed" (exit 1), "pending"
  int exit_code = -1;
  double wall_seconds = 0, cpu_seconds = 0, quantity = 0, error = 0;
  bool has_error = false;  // a finite error against the reference (false for the reference run)
  bool pareto = false;
  std::string message;  // the solver's message for a refused or failed run
};

/// For points (wall, error): true where no other point is at most as slow and as wrong and
/// better in one of them. Points with has == false take no part.
std::vector<bool> pareto_front(const std::vector<double>& wall, const std::vector<double>& error,
                               const std::vector<bool>& has);

/// The errors of the outcomes from their quantities and the study's reference; the Pareto front.
void score(const Study& s, std::vector<Outcome>& outcomes);

/// `coupler study`: plan, run the pending jobs `jobs` at a time, write the tables and the plot.
int run_study(const cosim::RunOptions& o, bool quick, int jobs);

}  // namespace coupler::study
