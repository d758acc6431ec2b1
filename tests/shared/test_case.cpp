// Case files: every error class names the file, line and key (and the nearest valid key or the
// allowed range); --set overrides are type-checked as if written in the file.
#include <gtest/gtest.h>

#include "../common/scratch.hpp"

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cosim/case.hpp"
#include "cosim/errors.hpp"

using cosim::Case;
using cosim::InputError;
using cosim::Range;
using cosim::Schema;

namespace {

Schema test_schema() {
  Schema s;
  s.section("run", "run", false);
  s.real("run.end_time", std::nullopt, "s", Range::positive(), "Simulated time at which the run stops.");
  s.section("flume", "flume");
  s.section("flume.grid", "grid", false);
  s.integer("flume.grid.refine", 1, "-", Range::closed(1, 64), "Integer factor dividing every grid spacing.");
  s.real("flume.grid.cfl", 0.5, "-", Range::open(0, 1), "Courant number.");
  s.table("flume.grid.x", 3, "m", Range::any(), "Blocks [x0, x1, dx].").optional();
  s.section("flume.porous", "porous mound");
  s.real("flume.porous.porosity", 0.44, "-", Range::open(0, 1), "Porosity.");
  s.option("flume.scheme", "thinc", {"plic", "thinc"}, "Interface scheme.");
  s.boolean("flume.verbose", false, "More log lines.");
  s.text("flume.note", std::nullopt, "A note.").optional();
  s.reals("flume.levels", std::vector<double>{0.0}, "m", Range::any(), "Levels.");
  s.table_array("flume.probe", "Wave gauges.");
  s.real("flume.probe[].x", std::nullopt, "m", Range::any(), "Gauge position.");
  s.text("flume.probe[].name", "", "Gauge name.");
  return s;
}

std::string error_of(const std::string& text, std::vector<std::string> overrides = {}) {
  try {
    cosim::load_case_text(text, "case.toml", overrides, test_schema());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kGood = R"(# a case
[run]
end_time = 40.0

[flume]
scheme = "plic"
levels = [0.5, 0.7]

[flume.grid]
refine = 2
x = [[0.0, 20.0, 0.05], [20.0, 30.0, 0.02]]

[[flume.probe]]
x = 1.5
name = "g1"

[[flume.probe]]
x = 3.0
)";

}  // namespace

TEST(CaseFile, ReadsTypedValuesAndDefaults) {
  Case c = cosim::load_case_text(kGood, "case.toml", {}, test_schema());
  EXPECT_DOUBLE_EQ(c.real("run.end_time"), 40.0);
  EXPECT_EQ(c.integer("flume.grid.refine"), 2);
  EXPECT_DOUBLE_EQ(c.real("flume.grid.cfl"), 0.5);  // default
  EXPECT_EQ(c.text("flume.scheme"), "plic");
  EXPECT_FALSE(c.flag("flume.verbose"));
  ASSERT_EQ(c.table("flume.grid.x").size(), 2u);
  EXPECT_DOUBLE_EQ(c.table("flume.grid.x")[1][2], 0.02);
  EXPECT_EQ(c.reals("flume.levels").size(), 2u);
  // Optional section absent: not constructed, no defaults materialised.
  EXPECT_FALSE(c.has("flume.porous"));
  EXPECT_FALSE(c.has("flume.porous.porosity"));
  EXPECT_FALSE(c.has("flume.note"));
  ASSERT_EQ(c.count("flume.probe"), 2u);
  EXPECT_DOUBLE_EQ(c.item("flume.probe", 1).real("x"), 3.0);
  EXPECT_EQ(c.item("flume.probe", 1).text("name"), "");  // default inside an array item
  EXPECT_EQ(c.where("flume.grid.refine"), "case.toml:10");
  EXPECT_EQ(c.item("flume.probe", 0).where("x"), "case.toml:14");
}

TEST(CaseFile, OptionalSectionGetsDefaultsWhenPresent) {
  Case c = cosim::load_case_text("[run]\nend_time = 1.0\n[flume.porous]\n", "case.toml", {}, test_schema());
  EXPECT_TRUE(c.has("flume.porous"));
  EXPECT_DOUBLE_EQ(c.real("flume.porous.porosity"), 0.44);
  // flume.grid is required inside [flume], which is present through [flume.porous].
  EXPECT_EQ(c.integer("flume.grid.refine"), 1);
}

TEST(CaseFile, UnknownKeyNamesLineAndNearestKey) {
  std::string e = error_of("[run]\nend_time = 1.0\n[flume.grid]\nrefin = 2\n");
  EXPECT_NE(e.find("case.toml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'flume.grid.refin'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'flume.grid.refine'"), std::string::npos) << e;
  std::string s = error_of("[run]\nend_time = 1.0\n[flume.porus]\nporosity = 0.4\n");
  EXPECT_NE(s.find("case.toml:3"), std::string::npos) << s;
  EXPECT_NE(s.find("did you mean 'flume.porous'"), std::string::npos) << s;
}

TEST(CaseFile, WrongTypeNamesKeyAndValue) {
  std::string e = error_of("[run]\nend_time = 1.0\n[flume.grid]\nrefine = \"two\"\n");
  EXPECT_NE(e.find("case.toml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("flume.grid.refine = \"two\": expected integer"), std::string::npos) << e;
  std::string f = error_of("[run]\nend_time = 1.0\n[flume.grid]\nrefine = 1.5\n");
  EXPECT_NE(f.find("expected integer"), std::string::npos) << f;
}

TEST(CaseFile, OutOfRangeNamesValueAndAllowedRange) {
  std::string e = error_of("[run]\nend_time = 1.0\n[flume.porous]\nporosity = 1.2\n");
  EXPECT_NE(e.find("case.toml:4: flume.porous.porosity = 1.2: out of range, allowed (0, 1)"), std::string::npos) << e;
  std::string r = error_of("[run]\nend_time = -2.0\n");
  EXPECT_NE(r.find("case.toml:2: run.end_time = -2.0: out of range, allowed > 0 s"), std::string::npos) << r;
  std::string o = error_of("[run]\nend_time = 1.0\n[flume]\nscheme = \"plc\"\n");
  EXPECT_NE(o.find("not one of plic, thinc (did you mean \"plic\"?)"), std::string::npos) << o;
}

TEST(CaseFile, MissingRequiredKey) {
  std::string e = error_of("[run]\ntitle = 1\n");
  EXPECT_NE(e.find("unknown key 'run.title'"), std::string::npos) << e;
  std::string m = error_of("[run]\n");
  EXPECT_NE(m.find("case.toml:1: required key 'run.end_time' is missing"), std::string::npos) << m;
  std::string p = error_of("[run]\nend_time = 1.0\n[[flume.probe]]\nname = \"g\"\n");
  EXPECT_NE(p.find("case.toml:3: required key 'flume.probe[0].x' is missing (Gauge position.; unit m"),
            std::string::npos)
      << p;
}

TEST(CaseFile, MalformedTomlGivesLineAndColumn) {
  std::string e = error_of("[run]\nend_time = 1.0\n[flume.grid]\nrefine = = 3\n");
  EXPECT_NE(e.find("case.toml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("TOML syntax error"), std::string::npos) << e;
}

TEST(CaseFile, RowLengthOfATableIsChecked) {
  std::string e = error_of("[run]\nend_time = 1.0\n[flume.grid]\nx = [[0.0, 1.0, 0.1], [1.0, 2.0]]\n");
  EXPECT_NE(e.find("row 2 has 2 values, expected 3"), std::string::npos) << e;
}

TEST(CaseOverrides, TakePrecedenceAndAreTypeChecked) {
  Case c = cosim::load_case_text(kGood, "case.toml",
                                 {"flume.grid.refine=4", "flume.scheme=thinc", "flume.grid.refine=3",
                                  "flume.porous.porosity=0.3", "flume.probe[1].x=4.5"},
                                 test_schema());
  EXPECT_EQ(c.integer("flume.grid.refine"), 3);  // the last --set wins
  EXPECT_EQ(c.text("flume.scheme"), "thinc");    // a bare word is a string
  EXPECT_TRUE(c.has("flume.porous"));
  EXPECT_DOUBLE_EQ(c.real("flume.porous.porosity"), 0.3);
  EXPECT_DOUBLE_EQ(c.item("flume.probe", 1).real("x"), 4.5);
  EXPECT_EQ(c.where("flume.grid.refine"), "--set flume.grid.refine=3");

  // The case text after overrides is valid TOML holding the overridden values.
  Case again = cosim::load_case_text(c.text_after_overrides(), "again.toml", {}, test_schema());
  EXPECT_EQ(again.integer("flume.grid.refine"), 3);
  EXPECT_DOUBLE_EQ(again.real("flume.porous.porosity"), 0.3);
  EXPECT_DOUBLE_EQ(again.item("flume.probe", 1).real("x"), 4.5);
  EXPECT_EQ(again.item("flume.probe", 0).text("name"), "g1");
  EXPECT_DOUBLE_EQ(again.table("flume.grid.x")[0][1], 20.0);
  EXPECT_EQ(again.reals("flume.levels").size(), 2u);
  // Without overrides the text is the file as written, comments included.
  EXPECT_EQ(cosim::load_case_text(kGood, "case.toml", {}, test_schema()).text_after_overrides(), kGood);
}

TEST(CaseOverrides, ErrorsNameTheOverride) {
  std::string t = error_of(kGood, {"flume.grid.refine=two"});
  EXPECT_NE(t.find("--set flume.grid.refine=two: flume.grid.refine = \"two\": expected integer"), std::string::npos)
      << t;
  std::string r = error_of(kGood, {"flume.grid.refine=0"});
  EXPECT_NE(r.find("--set flume.grid.refine=0: flume.grid.refine = 0: out of range, allowed [1, 64]"),
            std::string::npos)
      << r;
  std::string u = error_of(kGood, {"flume.grid.cfll=0.3"});
  EXPECT_NE(u.find("unknown key 'flume.grid.cfll' (did you mean 'flume.grid.cfl'?)"), std::string::npos) << u;
  std::string n = error_of(kGood, {"flume.grid.refine"});
  EXPECT_NE(n.find("expected KEY=VALUE"), std::string::npos) << n;
  std::string sec = error_of(kGood, {"flme.grid.refine=2"});
  EXPECT_NE(sec.find("--set flme.grid.refine=2: unknown key 'flme'"), std::string::npos) << sec;
  std::string neg = error_of(kGood, {"flume.probe[-1].x=1"});
  EXPECT_NE(neg.find("index below 0"), std::string::npos) << neg;
  std::string i = error_of(kGood, {"flume.probe[5].x=1"});
  EXPECT_NE(i.find("no [[probe]] number 5"), std::string::npos) << i;
}

TEST(CaseFile, CrossKeyFailureNamesWhere) {
  Case c = cosim::load_case_text(kGood, "case.toml", {}, test_schema());
  try {
    c.fail("flume.grid.refine", "leaves fewer than 4 cells in a block");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "case.toml:10: flume.grid.refine = 2: leaves fewer than 4 cells in a block");
  }
}

TEST(Schema, FullSchemaDescribesEveryKey) {
  const auto& s = cosim::full_schema();
  std::string text = s.describe(false);
  for (const auto& k : s.keys()) {
    EXPECT_NE(text.find(k.path), std::string::npos) << k.path;
    EXPECT_FALSE(k.doc.empty()) << k.path << " has no doc line";
    EXPECT_FALSE(k.unit.empty()) << k.path << " has no unit";
  }
  // The keys DESIGN.md section 3 fixes.
  EXPECT_NE(s.find_key("run.end_time"), nullptr);
  EXPECT_NE(s.find_key("coupling.mode"), nullptr);
  EXPECT_NE(s.find_key("coupling.scheme"), nullptr);
  EXPECT_NE(s.find_key("coupling.max_window"), nullptr);
}

TEST(CaseFile, StartsFromABaseCase) {
  namespace fs = std::filesystem;
  fs::path dir = cosim::test::scratch_dir("cosim_test_base");
  fs::create_directories(dir);
  std::ofstream(dir / "base.toml") << kGood;
  std::ofstream(dir / "derived.toml") << "base = \"base.toml\"\n[flume.grid]\nrefine = 3\n\n[[flume.probe]]\nx = 9.0\n";
  Case c = cosim::load_case((dir / "derived.toml").string(), {}, test_schema());
  EXPECT_EQ(c.integer("flume.grid.refine"), 3);    // the derived file's value
  EXPECT_EQ(c.table("flume.grid.x").size(), 2u);   // the base's, kept beside it in the table
  EXPECT_DOUBLE_EQ(c.real("run.end_time"), 40.0);  // from the base
  ASSERT_EQ(c.count("flume.probe"), 1u);           // an array of tables is replaced whole
  EXPECT_DOUBLE_EQ(c.item("flume.probe", 0).real("x"), 9.0);
  EXPECT_EQ(c.where("run.end_time"), (dir / "base.toml").string() + ":3");
  EXPECT_EQ(c.where("flume.grid.refine"), (dir / "derived.toml").string() + ":3");
  // A file named in the base is found beside the base, wherever the derived case lives.
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "sub" / "far.toml") << "base = \"../base.toml\"\n[flume]\nnote = \"x.csv\"\n";
  std::ofstream(dir / "noted.toml") << "[run]\nend_time = 1.0\n[flume]\nnote = \"data/x.csv\"\n";
  std::ofstream(dir / "sub" / "on_noted.toml") << "base = \"../noted.toml\"\n";
  EXPECT_EQ(cosim::load_case((dir / "sub" / "far.toml").string(), {}, test_schema()).path_of("flume.note"),
            (dir / "sub" / "x.csv").string());
  EXPECT_EQ(cosim::load_case((dir / "sub" / "on_noted.toml").string(), {}, test_schema()).path_of("flume.note"),
            (dir / "data" / "x.csv").string());
  // The stored text stands alone: it loads without the base file.
  Case again = cosim::load_case_text(c.text_after_overrides(), "again.toml", {}, test_schema());
  EXPECT_EQ(again.integer("flume.grid.refine"), 3);
  EXPECT_DOUBLE_EQ(again.real("run.end_time"), 40.0);
  // A bad value in the base is reported in the base, a missing base by the derived file's line.
  std::ofstream(dir / "bad_base.toml") << "[run]\nend_time = -1.0\n";
  std::ofstream(dir / "on_bad.toml") << "base = \"bad_base.toml\"\n";
  try {
    cosim::load_case((dir / "on_bad.toml").string(), {}, test_schema());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_base.toml:2: run.end_time = -1.0"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "on_none.toml") << "\nbase = \"nothing.toml\"\n";
  try {
    cosim::load_case((dir / "on_none.toml").string(), {}, test_schema());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("on_none.toml:2: base = \"nothing.toml\": cannot open"), std::string::npos)
        << e.what();
  }
}

// Every committed case loads against the full schema, and its text after an override loads again
// to the same text: no case drifts from the schema, and the written-out form is stable.
TEST(CaseFile, EveryCommittedCaseLoadsAndRoundTrips) {
  namespace fs = std::filesystem;
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(std::string(COSIM_SOURCE_DIR) + "/cases")) {
    if (e.path().extension() != ".toml") continue;
    {
      // a study file (cases/studies/, `coupler study`) is no case: test_study loads every one
      std::ifstream in(e.path());
      std::stringstream text;
      text << in.rdbuf();
      if (text.str().find("\n[study]") != std::string::npos) continue;
    }
    SCOPED_TRACE(e.path().string());
    ++n;
    Case c = cosim::load_case(e.path().string(), {});
    Case o = cosim::load_case(e.path().string(), {"run.end_time=0.5"});
    EXPECT_DOUBLE_EQ(o.real("run.end_time"), 0.5);
    auto body = [](const std::string& t) { return t.substr(t.find('\n') + 1); };  // past the header comment
    Case again = cosim::load_case_text(o.text_after_overrides(), e.path().string(), {"run.end_time=0.5"});
    EXPECT_EQ(body(again.text_after_overrides()), body(o.text_after_overrides()));
    for (const char* array : {"flume.probe", "flume.obstacle", "dem.body", "dem.pair", "dem.wall", "dem.disc"})
      EXPECT_EQ(again.count(array), c.count(array)) << array;
  }
  // The paper's two, hydrostatic, dam break, sloshing, restitution, incline, sliding block, packing;
  // forced oscillation, regular waves, piston and wall pressure come with the wave and caisson work.
  EXPECT_GE(n, 9);
}
