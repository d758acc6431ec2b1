// A checkpoint file: a solver's whole evolving state as named HDF5 datasets, bit-exact (doubles as
// IEEE 754 binary64, counts and indices as 64-bit integers), so that a run continued from it
// takes the same steps as the run that wrote it.
//
// One function describes a piece of state for both directions: `a.io("t", t_)` writes t_ when
// the archive writes and sets it when it reads, so what is saved and what is restored cannot drift
// apart. Writing is atomic: the datasets go to PATH.tmp, which is closed, fsync'ed and renamed
// to PATH (then the folder is fsync'ed), so PATH is either the old checkpoint or the new one,
// whole, whenever the process is killed. Reading names the file and the dataset that is missing
// or of the wrong size (a corrupt or foreign checkpoint is an input error, exit 2).
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cosim/h5.hpp"

namespace cosim {

class Archive {
 public:
  enum class Mode { Write, Read };
  /// Write: create PATH.tmp (renamed to PATH by commit()). Read: open PATH.
  Archive(const std::string& path, Mode mode);
  ~Archive();
  Archive(const Archive&) = delete;
  Archive& operator=(const Archive&) = delete;

  bool writing() const { return mode_ == Mode::Write; }
  const std::string& path() const { return path_; }
  /// Names below this prefix ("flume/", "sides/left/"), until the returned guard ends.
  struct Scope {
    Archive& a;
    std::size_t keep;
    ~Scope() { a.prefix_.resize(keep); }
  };
  [[nodiscard]] Scope scope(const std::string& name);

  void io(const std::string& name, std::vector<double>& v);
  void io(const std::string& name, std::vector<int>& v);
  void io(const std::string& name, std::vector<long>& v);
  void io(const std::string& name, std::vector<std::uint8_t>& v);
  void io(const std::string& name, double& x);
  void io(const std::string& name, long& x);
  void io(const std::string& name, int& x);
  void io(const std::string& name, bool& x);
  void io(const std::string& name, std::uint32_t& x);
  template <std::size_t N>
  void io(const std::string& name, std::array<double, N>& x) {
    std::vector<double> v(x.begin(), x.end());
    io(name, v);
    if (!writing()) check_size(name, v.size(), N), std::copy(v.begin(), v.end(), x.begin());
  }
  /// The rows of an output file's series at the checkpoint (h5::File::rows), one dataset a group.
  void io(const std::string& name, h5::File::Rows& rows);
  /// Writing: flush `file` (it then holds every row the checkpoint counts) and record its rows
  /// (output/rows). Reading: nothing; output_rows() gives them, to reopen the file with.
  void output(h5::File& file);
  h5::File::Rows output_rows();
  /// A string attribute on the root (the case text, what wrote the file).
  void text(const std::string& name, std::string& value);
  bool has(const std::string& name) const;

  /// Write: close, fsync and rename PATH.tmp to PATH. Read: nothing.
  void commit();

 private:
  void put(const std::string& name, const void* data, std::size_t n, bool integer);
  template <class T>
  void io_ints(const std::string& name, std::vector<T>& v);
  std::vector<double> get_real(const std::string& name) const;
  std::vector<std::int64_t> get_int(const std::string& name) const;
  void check_size(const std::string& name, std::size_t got, std::size_t want) const;
  std::string path_, prefix_;
  Mode mode_;
  std::int64_t id_ = -1;
};

/// A solver's restart (`PROGRAM run CASE --attach SEG --restart FILE`, which the coupler starts):
/// FILE opened for reading, and the rows its output file keeps; nullptr without --restart.
std::unique_ptr<Archive> open_restart(const std::string& program, const std::string& file, const std::string& attach,
                                      h5::File::Rows& keep);

/// When a solver writes its checkpoints: at the start of window `seq`'s first pass, when the
/// window before (now accepted) is a multiple of the interval and newer than the last one written
/// or restarted from. `write` writes it (FOLDER/SIDE-<window>.h5 with the case text, the window
/// and `state(a)`) and removes the side's older ones but the one before.
struct CheckpointClock {
  std::uint64_t interval = 0, last = 0;
  bool due(std::uint64_t seq, std::uint32_t iteration) const {
    return interval > 0 && iteration == 0 && seq - 1 > last && (seq - 1) % interval == 0;
  }
  template <class State>
  void write(const std::string& folder, const std::string& side, std::uint64_t window, std::string case_text,
             State&& state);
};

/// The checkpoint files of a run: FOLDER/SIDE-<window, 9 digits>.h5 (SIDE flume, dem, coupler),
/// each one written at the end of that window.
std::string checkpoint_path(const std::string& folder, const std::string& side, std::uint64_t window);
/// The windows of SIDE's checkpoints in FOLDER, ascending (none when the folder is missing).
std::vector<std::uint64_t> checkpoint_windows(const std::string& folder, const std::string& side);
/// Remove SIDE's checkpoints older than `window` (the one before the newest is kept, so that a
/// side that has written a newer one than its partners can still restart from a common one).
void remove_checkpoints_before(const std::string& folder, const std::string& side, std::uint64_t window);

template <class State>
void CheckpointClock::write(const std::string& folder, const std::string& side, std::uint64_t window,
                            std::string case_text, State&& state) {
  Archive a(checkpoint_path(folder, side, window), Archive::Mode::Write);
  long n = static_cast<long>(window);
  a.text("case", case_text), a.io("window", n);
  state(a);
  a.commit();
  remove_checkpoints_before(folder, side, last);
  last = window;
}

}  // namespace cosim
