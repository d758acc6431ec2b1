// `coupler study` on a tiny sweep of a fast case (the dam break at a/10, 0.2 s a run): the rows of
// study.csv, the metric against Martin & Moyce, the Pareto marking, the skip of finished runs on a
// rerun (and the rerun of an interrupted one), a refused run in the table, bad study files.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <chrono>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dem_cli.hpp"
#include "study.hpp"

namespace {

using namespace dem_cli;
namespace fs = std::filesystem;

const std::string kStudyDir = kOut + "/studies";

/// A study file of the dam break (cases/verification/dambreak.toml) at a/10, written beside the
/// outputs; `sweep` is its [[study.sweep]] part.
std::string write_study(const std::string& name, const std::string& sweep, const std::string& more = "") {
  fs::create_directories(kStudyDir);
  const std::string file = kStudyDir + "/" + name + ".toml";
  std::ofstream(file) << "[study]\n"
                      << "case = \"" << kSrc << "/cases/verification/dambreak.toml\"\n"
                      << "program = \"flume\"\n"
                      << "set = \"flume.grid.refine=1 flume.solver.threads=1\"\n"
                      << more << sweep << "\n[study.metric]\nkind = \"dambreak_front\"\n"
                      << "[study.reference]\nkind = \"data\"\n"
                      << "file = \"" << kSrc << "/cases/verification/data/martin_moyce_1952_n2_2.csv\"\n";
  return file;
}

std::string study(const std::string& file, const std::string& out, const std::string& flags = "") {
  return kBin + "/coupler study " + file + " --out " + kOut + "/" + out + " " + flags;
}

std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) head.push_back(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> r;
    std::stringstream ss(line);
    std::string cell;
    for (const auto& h : head) {
      std::getline(ss, cell, ',');
      r[h] = cell;
    }
    rows.push_back(r);
  }
  return rows;
}

long mtime(const std::string& path) {
  struct stat st {};
  stat(path.c_str(), &st);
  return st.st_mtim.tv_sec * 1000000000L + st.st_mtim.tv_nsec;
}

const std::string kCflSweep = "[[study.sweep]]\nkey = \"flume.time.cfl\"\nvalues = [0.2, 0.35, 0.5]\n";

// Non-dominated points of (wall, error): a point is on the front unless another is at most as slow
// and as wrong and better in one.
TEST(Pareto, MarksTheNonDominatedPoints) {
  using coupler::study::pareto_front;
  //                 A    B    C    D    E (no error)   F (equal to A)
  const std::vector<double> wall{1.0, 2.0, 3.0, 2.5, 0.5, 1.0}, err{0.10, 0.05, 0.01, 0.06, 0.0, 0.10};
  const std::vector<bool> has{true, true, true, true, false, true};
  const auto f = pareto_front(wall, err, has);
  EXPECT_EQ(f, (std::vector<bool>{true, true, true, false, false, true}));  // D is dominated by B
}

// An ensemble (reference kind mean): each finished run's deviation from the mean of the finished
// runs, no Pareto front (realisations are not settings), a failed run outside the mean.
TEST(Score, AnEnsembleIsScoredAgainstItsMean) {
  using coupler::study::Outcome;
  coupler::study::Study s;
  s.reference = coupler::study::Reference::Mean;
  std::vector<Outcome> out(4);
  const double q[] = {0.1, 0.2, 0.3, 99.0};
  for (int i = 0; i < 4; ++i) out[i].status = i < 3 ? "ok" : "failed", out[i].quantity = q[i], out[i].wall_seconds = i;
  coupler::study::score(s, out);
  EXPECT_NEAR(out[0].error, 0.5, 1e-12);  // |0.1 - 0.2| / 0.2
  EXPECT_NEAR(out[1].error, 0.0, 1e-12);
  EXPECT_NEAR(out[2].error, 0.5, 1e-12);
  EXPECT_FALSE(out[3].has_error);
  for (const auto& o : out) EXPECT_FALSE(o.pareto);
}

struct Sweep : ::testing::Test {
  static void SetUpTestSuite() {
    const Result r = sh(study(write_study("cfl", kCflSweep), "cfl"));
    ASSERT_EQ(r.code, 0) << r.output;
  }
};

// One row per run, in the sweep's order, with its value, a wall time, and the front error of the
// a/10 run against Martin & Moyce within the bound of flume_dambreak_a10 (5 %; 1.80 % at cfl 0.5).
TEST_F(Sweep, TableHasOneRowPerRunWithItsError) {
  const auto rows = read_csv(kOut + "/cfl/study.csv");
  ASSERT_EQ(rows.size(), 3u);
  const char* names[] = {"cfl-0.2", "cfl-0.35", "cfl-0.5"};
  const char* values[] = {"0.2", "0.35", "0.5"};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(rows[i].at("run"), names[i]);
    EXPECT_EQ(rows[i].at("flume.time.cfl"), values[i]);
    EXPECT_EQ(rows[i].at("status"), "ok");
    EXPECT_GT(std::stod(rows[i].at("wall_s")), 0.0);
    const double e = std::stod(rows[i].at("error"));
    EXPECT_GT(e, 0.0);
    EXPECT_LT(e, 0.05);
    EXPECT_EQ(rows[i].at("quantity"), rows[i].at("error"));  // a data reference: the metric is the error
  }
  // The same metric as tools/flume_dambreak.py on the same file (its printed RMS at the best shift).
  const Result r = sh("/usr/bin/python3 " + kSrc + "/tools/flume_dambreak.py " + kOut + "/cfl/cfl-0.5/flume.h5 --out " +
                      kOut + "/front.png");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto at = r.output.find("flume");
  ASSERT_NE(at, std::string::npos) << r.output;
  std::istringstream line(r.output.substr(at + 5));
  double n, raw, shift, best;
  line >> n >> raw >> shift >> best;
  EXPECT_NEAR(100 * std::stod(rows[2].at("error")), best, 0.006) << r.output;  // printed to 0.01 %
  for (const char* f : {"study.md", "study.png", "cfl-0.5/job.sh", "cfl-0.5/done.toml", "cfl-0.5/log.txt"})
    EXPECT_TRUE(fs::exists(kOut + "/cfl/" + f)) << f;
}

// The pareto column marks exactly the rows no other row dominates in (wall_s, error).
TEST_F(Sweep, ParetoColumnIsTheFrontOfTheTable) {
  const auto rows = read_csv(kOut + "/cfl/study.csv");
  int marked = 0;
  for (const auto& a : rows) {
    bool dominated = false;
    for (const auto& b : rows) {
      const double wa = std::stod(a.at("wall_s")), ea = std::stod(a.at("error"));
      const double wb = std::stod(b.at("wall_s")), eb = std::stod(b.at("error"));
      dominated |= wb <= wa && eb <= ea && (wb < wa || eb < ea);
    }
    EXPECT_EQ(a.at("pareto"), dominated ? "0" : "1") << a.at("run");
    marked += a.at("pareto") == "1";
  }
  EXPECT_GE(marked, 1);
  std::ifstream md(kOut + "/cfl/study.md");
  std::stringstream ss;
  ss << md.rdbuf();
  EXPECT_NE(ss.str().find("| cfl-0.5 | 0.5 | ok |"), std::string::npos) << ss.str();
}

// A rerun runs nothing; a run without its done.toml (interrupted) runs again, alone; a new value
// adds its run only; a changed fixed override reruns everything.
TEST_F(Sweep, RerunSkipsFinishedRuns) {
  const std::string done = kOut + "/cfl/cfl-0.2/done.toml";
  const long before = mtime(done);
  Result r = sh(study(write_study("cfl", kCflSweep), "cfl"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("3 runs in " + kOut + "/cfl, 3 done, 0 to run"), std::string::npos) << r.output;
  EXPECT_EQ(mtime(done), before);

  fs::remove(kOut + "/cfl/cfl-0.35/done.toml");
  r = sh(study(write_study("cfl", kCflSweep), "cfl"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("2 done, 1 to run"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cfl-0.35 (1/1): ok"), std::string::npos) << r.output;
  EXPECT_EQ(mtime(done), before);

  r = sh(
      study(write_study("cfl", "[[study.sweep]]\nkey = \"flume.time.cfl\"\nvalues = [0.2, 0.35, 0.45, 0.5]\n"), "cfl"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("4 runs in " + kOut + "/cfl, 3 done, 1 to run"), std::string::npos) << r.output;
  EXPECT_EQ(read_csv(kOut + "/cfl/study.csv").size(), 4u);
}

// A fixed step above the flume's limit is refused by the flume (exit 2): the study keeps the row
// with the solver's message and no error, and goes on. Two jobs at a time; zip of two keys.
TEST(Study, RefusedRunIsARowWithItsMessage) {
  const std::string file = write_study("dt",
                                       "[[study.sweep]]\nkey = \"flume.time.dt\"\nvalues = [0.0, 0.05]\n"
                                       "[[study.sweep]]\nkey = \"flume.time.cfl\"\nvalues = [0.5, 0.4]\n",
                                       "combine = \"zip\"\n");
  const Result r = sh(study(file, "dt", "--jobs 2"));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto rows = read_csv(kOut + "/dt/study.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("run"), "dt-0_cfl-0.5");
  EXPECT_EQ(rows[0].at("status"), "ok");
  EXPECT_EQ(rows[1].at("run"), "dt-0.05_cfl-0.4");
  EXPECT_EQ(rows[1].at("status"), "refused");
  EXPECT_EQ(rows[1].at("error"), "");
  EXPECT_EQ(rows[1].at("pareto"), "0");
  std::ifstream md(kOut + "/dt/study.md");
  std::stringstream ss;
  ss << md.rdbuf();
  EXPECT_NE(ss.str().find("refused: "), std::string::npos) << ss.str();
  EXPECT_NE(ss.str().find("flume.time.dt"), std::string::npos) << ss.str();
}

// study.pack: a run packs its mound, then runs from it, and its wall time is both. The small
// mound of tests/dem/pack_small.toml packs in about 1 s and its run of 3 s takes about 2 s: the
// recorded wall time must cover the span from the pack's file to the run's (it was the pack's
// alone while the job timed `pack && run` as `time pack`). The metric fails here (no caisson):
// the timing is what is checked.
TEST(Study, APackedRunIsTimedWithItsPack) {
  fs::create_directories(kStudyDir);
  const std::string file = kStudyDir + "/packed.toml";
  std::ofstream(file) << "[study]\ncase = \"" << kSrc << "/tests/dem/pack_small.toml\"\nprogram = \"dem\"\n"
                      << "pack = true\nset = \"run.end_time=3\"\n[[study.sweep]]\nkey = \"dem.pack.seed\"\n"
                      << "values = [1]\n[study.metric]\nkind = \"caisson_slide\"\n[study.reference]\nkind = \"mean\"\n";
  fs::remove_all(kOut + "/packed");
  sh(study(file, "packed"));
  const fs::path run = fs::path(kOut) / "packed" / "seed-1";
  ASSERT_TRUE(fs::exists(run / "mound.h5") && fs::exists(run / "dem.h5")) << run;
  std::ifstream t(run / "time.txt");
  double wall = 0;
  t >> wall;
  const auto span =
      std::chrono::duration<double>(fs::last_write_time(run / "dem.h5") - fs::last_write_time(run / "mound.h5"))
          .count();
  EXPECT_GT(span, 0.2) << "the run should take a while after its pack";
  EXPECT_GE(wall, span - 0.05) << "the wall time " << wall << " s misses the run after the pack (" << span << " s)";
}

// Every shipped study (cases/studies/) loads, full and quick: its keys, its swept values against
// their case keys, and every run's case with its overrides.
TEST(Study, EveryShippedStudyLoads) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kSrc + "/cases/studies")) {
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    if (e.path().extension() != ".toml" || text.str().find("\n[study]") == std::string::npos) continue;
    SCOPED_TRACE(e.path().string());
    const auto full = coupler::study::load_study(e.path().string(), {}, false);
    const auto quick = coupler::study::load_study(e.path().string(), {}, true);
    EXPECT_GE(full.jobs.size(), quick.jobs.size());
    EXPECT_GE(quick.jobs.size(), 2u);
    EXPECT_FALSE(full.doc.empty()) << "a shipped study says which default it supports";
    ++n;
  }
  EXPECT_GE(n, 6);
}

// Bad study files: exit 2, the file and line, the key, the value and what is allowed.
TEST(Study, BadStudyFilesAreRefusedWithFileLineAndRange) {
  struct Bad {
    std::string sweep, more, expect, flags = "";
  };
  const std::vector<Bad> bad = {
      {"[[study.sweep]]\nkey = \"flume.grid.refine\"\nvalues = [1, 0]\n", "",
       "bad0.toml:7: study.sweep[0].values = [1.0, 0.0]: value 2 = 0 is out of range for flume.grid.refine, "
       "allowed [1, 64]"},
      {"[[study.sweep]]\nkey = \"flume.grid.refine\"\nvalues = [1, 1.5]\n", "", "value 2 = 1.5 is not an integer"},
      {"[[study.sweep]]\nkey = \"flume.time.cfll\"\nvalues = [0.1]\n", "",
       "bad2.toml:6: study.sweep[0].key = \"flume.time.cfll\": not a case key (did you mean 'flume.time.cfl'?)"},
      {"[[study.sweep]]\nkey = \"flume.time.cfl\"\nvalues = [0.1, 0.6]\n", "",
       "value 2 = 0.6 is out of range for flume.time.cfl, allowed (0, 0.5]"},
      {"[[study.sweep]]\nkey = \"flume.time.cfl\"\nvalues = [0.1]\n[[study.sweep]]\nkey = \"flume.grid.refine\"\n"
       "values = [1, 2]\n",
       "combine = \"zip\"\n", "zip needs sweeps of equal length: 2 values here, 1 in the first"},
      {"[[study.sweep]]\nkey = \"flume.time.cfl\"\nvalues = [0.1]\n", "",
       "--set study.program=dem: study.program = \"dem\": metric dambreak_front reads the flume file; allowed flume or "
       "coupler",
       "--set study.program=dem"},
      {"[[study.sweep]]\nkey = \"flume.boundary.left\"\nwords = \"no-slip sticky\"\n", "", "\"sticky\" is not one of"},
      {"[[study.sweep]]\nkey = \"flume.time.cfl\"\nvalues = [0.1]\n", "combine = \"product \"\n",
       "study.combine = \"product \": not one of product, zip"},
      {"[[study.sweep]]\nkey = \"flume.time.cfl\"\nvalues = [0.1]\n", "pack = true\n",
       "study.pack = true: packs a DEM mound: needs study.program = \"dem\" or \"coupler\""},
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const std::string file = write_study("bad" + std::to_string(i), bad[i].sweep, bad[i].more);
    const Result r = sh(study(file, "bad", bad[i].flags));
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(bad[i].expect), std::string::npos) << "expected: " << bad[i].expect << "\n" << r.output;
  }
}

}  // namespace
