// HDF5 output: a round trip of fixed datasets, time series and attributes; and a writer killed
// with SIGKILL mid-run leaves a file that opens (with our reader and with h5py) and holds every
// row up to its last flush.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include "../common/scratch.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "cosim/h5.hpp"
#include "cosim/xdmf.hpp"

namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  fs::path dir = cosim::test::scratch_dir("cosim_test_h5");
  fs::create_directories(dir);
  return dir / name;
}
}  // namespace

TEST(H5, RoundTripOfFixedDataAndSeries) {
  const std::string path = scratch("round.h5").string();
  {
    cosim::h5::File f(path, "[run]\nend_time = 1.0\n");
    std::vector<double> xf{0.0, 0.5, 1.0};
    f.write("/grid/xf", xf, {}, "m");
    std::vector<std::int64_t> ids{3, -1, 7, 2};
    f.write("/particles/body", ids, {2, 2});
    auto& s = f.series("/probes", {{"eta", {3}}, {"count", {}, cosim::h5::ColumnType::Int}});
    for (int i = 0; i < 1000; ++i) {
      double eta[3] = {0.1 * i, -0.1 * i, std::sin(i)};
      double n = i * 2;
      s.append(0.01 * i, {eta, std::span<const double>(&n, 1)});
      if (i == 500) f.flush();
    }
  }
  std::vector<std::uint64_t> shape;
  auto xf = cosim::h5::read(path, "/grid/xf", &shape);
  EXPECT_EQ(shape, (std::vector<std::uint64_t>{3}));
  EXPECT_DOUBLE_EQ(xf[1], 0.5);
  auto body = cosim::h5::read(path, "/particles/body", &shape);
  EXPECT_EQ(shape, (std::vector<std::uint64_t>{2, 2}));
  EXPECT_DOUBLE_EQ(body[1], -1.0);
  auto t = cosim::h5::read(path, "/probes/time", &shape);
  ASSERT_EQ(shape, (std::vector<std::uint64_t>{1000}));
  auto eta = cosim::h5::read(path, "/probes/eta", &shape);
  ASSERT_EQ(shape, (std::vector<std::uint64_t>{1000, 3}));
  auto count = cosim::h5::read(path, "/probes/count", &shape);
  for (int i = 0; i < 1000; ++i) {
    EXPECT_DOUBLE_EQ(t[static_cast<std::size_t>(i)], 0.01 * i);
    EXPECT_DOUBLE_EQ(eta[3 * static_cast<std::size_t>(i) + 2], std::sin(i));
    EXPECT_DOUBLE_EQ(count[static_cast<std::size_t>(i)], 2.0 * i);
  }
  EXPECT_EQ(cosim::h5::read_attribute(path, "/", "case"), "[run]\nend_time = 1.0\n");
  EXPECT_FALSE(cosim::h5::read_attribute(path, "/", "version").empty());
  EXPECT_EQ(cosim::h5::read_attribute(path, "/", "created").size(), 20u);  // 2026-12-14T03:00:00Z
  EXPECT_EQ(cosim::h5::read_attribute(path, "/grid/xf", "unit"), "m");
  EXPECT_TRUE(cosim::h5::exists(path, "/probes/eta"));
  EXPECT_FALSE(cosim::h5::exists(path, "/nothing/here"));
}

TEST(H5, KilledWriterLeavesAReadableFile) {
  const std::string path = scratch("killed.h5").string();
  // The writer tells the test after each completed flush; the test kills it right after its 20th,
  // while it is appending rows between flushes: the state the guarantee is about. (A kill inside
  // a flush, a few milliseconds every flush interval, may lose that flush: README.)
  int pipefd[2];
  ASSERT_EQ(pipe(pipefd), 0);
  pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    close(pipefd[0]);
    // The writer: rows every 100 us, a flush every 20 ms of wall time, forever.
    cosim::h5::File f(path, "[run]\nend_time = 1e9\n", 0.02);
    std::vector<double> field(64 * 32);
    auto& diag = f.series("/diagnostics", {{"volume", {}}});
    auto& snaps = f.series("/fields", {{"F", {32, 64}}});
    for (long i = 0;; ++i) {
      double v = static_cast<double>(i);
      diag.append(1e-3 * static_cast<double>(i), {std::span<const double>(&v, 1)});
      if (i % 50 == 0) {
        std::fill(field.begin(), field.end(), v);
        snaps.append(1e-3 * static_cast<double>(i), {field});
      }
      if (f.maybe_flush()) {
        char b = 1;
        if (write(pipefd[1], &b, 1) != 1) _exit(3);
      }
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
  }
  close(pipefd[1]);
  char b;
  for (int flushes = 0; flushes < 20; ++flushes) ASSERT_EQ(read(pipefd[0], &b, 1), 1);
  kill(pid, SIGKILL);
  close(pipefd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));

  std::vector<std::uint64_t> shape;
  auto t = cosim::h5::read(path, "/diagnostics/time", &shape);
  ASSERT_GT(t.size(), 100u) << "the flushes should have written rows";
  auto v = cosim::h5::read(path, "/diagnostics/volume", &shape);
  ASSERT_EQ(v.size(), t.size());
  for (std::size_t i = 0; i < v.size(); ++i) ASSERT_DOUBLE_EQ(v[i], static_cast<double>(i));
  auto ft = cosim::h5::read(path, "/fields/time", &shape);
  auto F = cosim::h5::read(path, "/fields/F", &shape);
  ASSERT_EQ(shape[0], ft.size());
  EXPECT_DOUBLE_EQ(F.back(), 50.0 * static_cast<double>(ft.size() - 1));

  // And h5py (what users and the post-processing scripts read with) opens it too.
  std::string cmd =
      "/usr/bin/python3 -c \"import h5py,sys; f=h5py.File(sys.argv[1],'r'); "
      "assert f['/diagnostics/time'].shape[0]==f['/diagnostics/volume'].shape[0]>100\" " +
      path;
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

TEST(H5, XdmfSidecarsPointIntoTheFile) {
  const std::string xmf = scratch("f.xmf").string();
  cosim::xdmf::write_rect_fields(xmf, "flume.h5", 4, 3, {0.0, 0.5}, {"F", "p"});
  std::ifstream in(xmf);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("2DRectMesh\" Dimensions=\"4 5\""), std::string::npos);
  EXPECT_NE(text.find("flume.h5:/fields/F"), std::string::npos);
  EXPECT_NE(text.find("<Time Value=\"0.5\"/>"), std::string::npos);
}
