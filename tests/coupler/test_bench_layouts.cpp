// `coupler bench` with both layouts of the window logic (bench.hpp): the stand-in solvers check
// every value of every window against the window that made it (the lag of each scheme, DESIGN.md
// section 2), so a run that ends with exit 0 exchanged the right values; a corrupted velocity is
// caught by the flume's side. Faults, each layout: the DEM's side reports an error, dies, or hangs
// (no heartbeat for coupling's timeout): exit 1 naming the DEM and why, no segment left. Speed is
// the bench script's (tests/coupler/bench_exchange.sh), not this test's.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "dem_cli.hpp"

namespace {

using namespace dem_cli;

struct Bench {
  std::string output, pid;
};
Bench bench(const std::string& args) {
  const Result r = sh("(" + kBin + "/coupler bench " + args + " & pid=$!; wait $pid; echo exit=$? pid=$pid)");
  const std::size_t at = r.output.find("pid=");
  return {r.output, at == std::string::npos ? "" : r.output.substr(at + 4, r.output.find('\n', at) - at - 4)};
}

int leftover_segments(const std::string& pid) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator("/dev/shm"))
    n += e.path().filename().string().rfind("cosim-" + pid + "-", 0) == 0;
  return n;
}

TEST(BenchLayouts, EverySchemeExchangesTheRightValues) {
  for (const std::string layout : {"coordinator", "in-solver"})
    for (const std::string scheme : {"parallel", "serial"}) {
      const Bench b = bench("--panels 300 --windows 500 --layout " + layout + " --scheme " + scheme);
      EXPECT_NE(b.output.find("exit=0"), std::string::npos) << layout << " " << scheme << ": " << b.output;
      std::smatch m;
      ASSERT_TRUE(std::regex_search(b.output, m, std::regex("panels 300 median_us ([0-9.]+) p99_us ([0-9.]+)")))
          << b.output;
      EXPECT_GT(std::stod(m[1]), 0.0);
      EXPECT_GE(std::stod(m[2]), std::stod(m[1]));
      EXPECT_EQ(leftover_segments(b.pid), 0);
    }
}

TEST(BenchLayouts, FaultsStopTheRunNamingTheSide) {
  struct Fault {
    std::string kind, message;
  };
  for (const std::string layout : {"coordinator", "in-solver"})
    for (const Fault& f : {Fault{"fails", "dem: stand-in fault: a reported error"},
                           Fault{"dies", "dem: the process ended in the middle of a window"},
                           Fault{"hangs", "dem: no heartbeat for 1 s"},
                           Fault{"corrupts", "flume: stand-in flume: window 101: panel 0 has velocity"}}) {
      const Bench b =
          bench("--panels 64 --windows 500 --heartbeat-timeout 1 --layout " + layout + " --fault " + f.kind);
      EXPECT_NE(b.output.find("exit=1"), std::string::npos) << layout << " " << f.kind << ": " << b.output;
      EXPECT_NE(b.output.find(f.message), std::string::npos) << layout << " " << f.kind << ": " << b.output;
      EXPECT_EQ(leftover_segments(b.pid), 0) << layout << " " << f.kind;
    }
}

}  // namespace
