// HDF5 output in the layout of DESIGN.md section 4.
//
// A File holds fixed datasets (written once) and time series. A Series is one group with its own
// `time` dataset and any number of columns, each an extendible chunked dataset of shape
// (nt, row shape...) that grows with `time` row by row, so every series matches its time by
// construction. Rows are buffered in memory and written at flush(); flush() also flushes the
// HDF5 metadata. maybe_flush() flushes when `interval` wall seconds have passed since the last
// one, so a run killed at any moment leaves a file that opens and holds every row up to the last
// flush (the metadata cache is kept from evicting between flushes, so nothing half-written is
// reachable from the flushed metadata).
#pragma once
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace cosim::h5 {

enum class ColumnType { Real, Int };

struct Column {
  Column(std::string name_, std::vector<std::uint64_t> row_shape_ = {}, ColumnType type_ = ColumnType::Real,
         std::string unit_ = "")
      : name(std::move(name_)), row_shape(std::move(row_shape_)), type(type_), unit(std::move(unit_)) {}
  std::string name;
  std::vector<std::uint64_t> row_shape;  // {} scalar per time, {n} a vector, {ny, nx} a field
  ColumnType type = ColumnType::Real;
  std::string unit;  // stored as the dataset's `unit` attribute when not empty
};

class File;

class Series {
 public:
  /// Append one row: time and one span per column, each of the column's row size.
  void append(double t, std::initializer_list<std::span<const double>> columns);
  std::size_t rows() const { return written_ + pending_time_.size(); }
  /// Rows from here on may be taken back (File::hold).
  void mark() { mark_ = pending_time_.size(); }
  /// Drop the rows appended since the mark (unwritten: File::hold keeps them from a flush).
  void take_back();
  const std::string& group() const { return group_; }

 private:
  friend class File;
  Series(File* file, std::string group, std::vector<Column> columns);
  void write_pending();
  struct Dataset;
  File* file_;
  std::string group_;
  std::vector<Column> columns_;
  std::vector<std::size_t> row_size_;
  std::vector<double> pending_time_;
  std::vector<std::vector<double>> pending_;  // per column, rows concatenated
  std::size_t written_ = 0;
  std::size_t mark_ = 0;           // pending rows before the mark
  std::vector<std::int64_t> ids_;  // dataset ids: time first, then columns
  bool broken_ = false;            // a write failed: nothing more is written (see write_pending)
 public:
  ~Series();
  Series(const Series&) = delete;
  Series& operator=(const Series&) = delete;
};

class File {
 public:
  /// Create (truncate) `path` and write the root attributes `case`, `version`, `created`.
  File(const std::string& path, const std::string& case_text, double flush_interval_s = 5.0);
  /// Rows of each series group ("/fields" -> rows), as a checkpoint records them.
  using Rows = std::map<std::string, std::uint64_t>;
  /// Continue `path`, written by an earlier run (a restart from a checkpoint): each series() keeps
  /// the first `keep[group]` rows of its group, dropping the rows written after the checkpoint,
  /// and appends after them; fixed datasets and attributes are written over. A series with fewer
  /// rows on disk than `keep` says (the file lost rows the checkpoint counts) is an input error.
  /// keep == nullptr: create, as the constructor above.
  File(const std::string& path, const std::string& case_text, double flush_interval_s, const Rows* keep);
  /// Rows of every series, written or pending (flush() first for a checkpoint).
  Rows rows() const;
  ~File();
  File(const File&) = delete;
  File& operator=(const File&) = delete;

  /// A fixed dataset; intermediate groups are created. Shape empty: a 1-D array of data.size().
  void write(const std::string& path, std::span<const double> data, std::vector<std::uint64_t> shape = {},
             const std::string& unit = "");
  void write(const std::string& path, std::span<const std::int64_t> data, std::vector<std::uint64_t> shape = {});
  /// A string or number attribute on a group or dataset ("/" for the root).
  void attribute(const std::string& object, const std::string& name, const std::string& value);
  void attribute(const std::string& object, const std::string& name, double value);

  /// A time series group; the File owns it. Call once per group.
  Series& series(const std::string& group, std::vector<Column> columns);

  void flush();
  /// Flush when the interval has passed since the last flush; cheap to call every step.
  bool maybe_flush();
  /// Rows of a computation that may be repeated (a coupling window the implicit scheme runs
  /// again): hold() marks every series and keeps maybe_flush() from writing until release();
  /// take_back() drops the rows appended since the last hold(). An explicit flush() writes all.
  void hold();
  void take_back();
  void release() { held_ = false; }
  const std::string& path() const { return path_; }

  // for Series
  std::int64_t id() const { return id_; }
  bool resuming() const { return resuming_; }
  std::uint64_t keep(const std::string& group) const {
    auto it = keep_.find(group);
    return it == keep_.end() ? 0 : it->second;
  }
  std::int64_t ensure_group(const std::string& path);

 private:
  std::string path_;
  std::int64_t id_ = -1;
  std::map<std::string, std::int64_t> groups_;
  std::vector<std::unique_ptr<Series>> series_;
  double interval_;
  bool held_ = false;
  std::chrono::steady_clock::time_point last_flush_;
  bool resuming_ = false;
  Rows keep_;
};

/// The rows of a computation that may be repeated (File::hold) and the snapshot times a writer
/// keeps for its XDMF sidecar beside them, held, taken back and released together.
class HeldRows {
 public:
  HeldRows(File& file, std::vector<double>& times) : file_(file), times_(times) {}
  void hold() {
    file_.hold();
    kept_ = times_.size();
  }
  void take_back() {
    file_.take_back();
    times_.resize(kept_);
  }
  void release() { file_.release(); }

 private:
  File& file_;
  std::vector<double>& times_;
  std::size_t kept_ = 0;
};
/// Read a whole dataset as doubles (any numeric type); `shape` receives its dimensions.
std::vector<double> read(const std::string& file, const std::string& dataset, std::vector<std::uint64_t>* shape);
/// Read a string attribute ("/" for the root).
std::string read_attribute(const std::string& file, const std::string& object, const std::string& name);
bool exists(const std::string& file, const std::string& object);

/// run.h5: root attributes and external links (DESIGN.md section 4). `links` maps a link name to
/// (target file relative to run.h5, object path in it).
void write_links(const std::string& path, const std::string& case_text,
                 const std::vector<std::pair<std::string, std::pair<std::string, std::string>>>& links);

/// Version string (git describe) and an ISO-8601 UTC timestamp, as written into every file.
std::string version();
std::string now_iso8601();

}  // namespace cosim::h5
