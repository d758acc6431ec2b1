// HDF5 output through the C API.
//
// Crash safety by ordered flushes: every appended row is buffered in memory and the library is
// called only inside flush(), which writes the rows, then flushes metadata and data to disk. So
// between flushes the file on disk is exactly the file of the last flush, which opens and reads;
// a SIGKILL can tear only a flush in progress (milliseconds every few seconds). The metadata
// cache is kept from evicting entries on its own, so nothing reaches the disk half-updated while
// a flush is being prepared. SWMR (HDF5 1.10 "latest" format) was rejected: a writer killed in
// SWMR mode leaves the file flagged as open, and h5py then refuses it until `h5clear -s`.
#include "cosim/h5.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "cosim/errors.hpp"

namespace cosim {
const char* version_string();  // generated at build time from `git describe`
}

namespace cosim::h5 {

namespace {

[[noreturn]] void h5fail(const std::string& what) { throw RunError("HDF5: " + what); }
std::string why_not_hdf5(const std::string& path);  // below, with the readers

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) h5fail(what);
  return id;
}

void check(herr_t rc, const std::string& what) {
  if (rc < 0) h5fail(what);
}

/// An HDF5 identifier closed when it goes out of scope, also when an error is thrown.
struct Id {
  hid_t id = -1;
  explicit Id(hid_t i) : id(i) {}
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() {
    if (id >= 0) H5Idec_ref(id);
  }
  operator hid_t() const { return id; }
};

/// Quiet the library's own error stack printing; we report errors ourselves.
struct SilenceOnce {
  SilenceOnce() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
void silence() { static SilenceOnce once; }

void write_string_attribute(hid_t obj, const std::string& name, const std::string& value) {
  Id type(check(H5Tcopy(H5T_C_S1), "string type"));
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  Id space(H5Screate(H5S_SCALAR));
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  Id attr(check(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), "attribute " + name));
  const char* p = value.c_str();
  check(H5Awrite(attr, type, &p), "write attribute " + name);
}

hid_t mem_type(ColumnType t) { return t == ColumnType::Int ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE; }
hid_t file_type(ColumnType t) { return t == ColumnType::Int ? H5T_STD_I64LE : H5T_IEEE_F64LE; }

std::string group_of(const std::string& path) {
  auto slash = path.rfind('/');
  return slash == 0 || slash == std::string::npos ? "/" : path.substr(0, slash);
}

}  // namespace

std::string version() { return cosim::version_string(); }

std::string now_iso8601() {
  std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// ---- File ------------------------------------------------------------------------------------

namespace {
/// The file access list of every writer: metadata reaches the disk only at flush (see the top).
hid_t writer_access() {
  hid_t fapl = check(H5Pcreate(H5P_FILE_ACCESS), "file access list");
  H5AC_cache_config_t cfg;
  cfg.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  check(H5Pget_mdc_config(fapl, &cfg), "metadata cache config");
  cfg.evictions_enabled = false;  // entries reach the disk only at flush (see the top of this file)
  cfg.incr_mode = H5C_incr__off;
  cfg.flash_incr_mode = H5C_flash_incr__off;
  cfg.decr_mode = H5C_decr__off;
  cfg.set_initial_size = true;
  cfg.initial_size = 8 * 1024 * 1024;
  cfg.max_size = 64 * 1024 * 1024;
  cfg.min_size = 1024 * 1024;
  check(H5Pset_mdc_config(fapl, &cfg), "metadata cache config");
  // No lock held on the file while it is written: a running case can be looked at (h5py,
  // tools/plot_run.py) between flushes, which is when the file on disk is whole.
  H5Pset_file_locking(fapl, false, true);
  return fapl;
}
}  // namespace

File::File(const std::string& path, const std::string& case_text, double flush_interval_s)
    : File(path, case_text, flush_interval_s, nullptr) {}

File::File(const std::string& path, const std::string& case_text, double flush_interval_s, const Rows* keep)
    : path_(path),
      interval_(flush_interval_s),
      last_flush_(std::chrono::steady_clock::now()),
      resuming_(keep != nullptr),
      keep_(keep ? *keep : Rows{}) {
  silence();
  if (keep) {
    hid_t fapl = writer_access();
    id_ = H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl);
    H5Pclose(fapl);
    if (id_ < 0) throw InputError(fmt::format("{}: cannot reopen to continue the run: {}", path, why_not_hdf5(path)));
    groups_["/"] = id_;
    attribute("/", "case", case_text);
    attribute("/", "version", version());
    attribute("/", "restarted", now_iso8601());
    flush();
    return;
  }
  if (auto dir = std::filesystem::path(path).parent_path(); !dir.empty()) std::filesystem::create_directories(dir);
  hid_t fapl = writer_access();
  id_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (id_ < 0) throw RunError(fmt::format("{}: cannot create the HDF5 file (folder missing or not writable?)", path));
  groups_["/"] = id_;
  attribute("/", "case", case_text);
  attribute("/", "version", version());
  attribute("/", "created", now_iso8601());
  flush();
}

File::Rows File::rows() const {
  Rows r;
  for (const auto& s : series_) r[s->group()] = s->rows();
  return r;
}

File::~File() {
  try {
    flush();
  } catch (...) {}
  series_.clear();
  for (auto& [name, id] : groups_)
    if (name != "/") H5Gclose(id);
  if (id_ >= 0) H5Fclose(id_);
}

std::int64_t File::ensure_group(const std::string& path) {
  if (auto it = groups_.find(path); it != groups_.end()) return it->second;
  hid_t parent = ensure_group(group_of(path));
  std::string name = path.substr(path.rfind('/') + 1);
  hid_t g = H5Lexists(parent, name.c_str(), H5P_DEFAULT) > 0
                ? H5Gopen2(parent, name.c_str(), H5P_DEFAULT)
                : H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  check(g, "group " + path);
  groups_[path] = g;
  return g;
}

namespace {
void write_fixed(File& f, const std::string& path, const void* data, std::size_t n, std::vector<std::uint64_t> shape,
                 hid_t mtype, hid_t ftype, const std::string& unit) {
  if (shape.empty()) shape = {n};
  std::size_t total = 1;
  for (auto s : shape) total *= s;
  if (total != n) h5fail(fmt::format("{}: {} values for shape of {}", path, n, total));
  std::vector<hsize_t> dims(shape.begin(), shape.end());
  hid_t g = f.ensure_group(group_of(path));
  std::string name = path.substr(path.rfind('/') + 1);
  Id space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  if (H5Lexists(g, name.c_str(), H5P_DEFAULT) > 0) H5Ldelete(g, name.c_str(), H5P_DEFAULT);
  Id ds(check(H5Dcreate2(g, name.c_str(), ftype, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path));
  if (n > 0) check(H5Dwrite(ds, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + path);
  if (!unit.empty()) write_string_attribute(ds, "unit", unit);
}
}  // namespace

void File::write(const std::string& path, std::span<const double> data, std::vector<std::uint64_t> shape,
                 const std::string& unit) {
  write_fixed(*this, path, data.data(), data.size(), std::move(shape), H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, unit);
}

void File::write(const std::string& path, std::span<const std::int64_t> data, std::vector<std::uint64_t> shape) {
  write_fixed(*this, path, data.data(), data.size(), std::move(shape), H5T_NATIVE_INT64, H5T_STD_I64LE, "");
}

void File::attribute(const std::string& object, const std::string& name, const std::string& value) {
  Id obj(check(H5Oopen(id_, object.c_str(), H5P_DEFAULT), "open " + object));
  write_string_attribute(obj, name, value);
}

void File::attribute(const std::string& object, const std::string& name, double value) {
  Id obj(check(H5Oopen(id_, object.c_str(), H5P_DEFAULT), "open " + object));
  Id space(H5Screate(H5S_SCALAR));
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  Id attr(check(H5Acreate2(obj, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), name));
  check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), "write attribute " + name);
}

Series& File::series(const std::string& group, std::vector<Column> columns) {
  series_.emplace_back(new Series(this, group, std::move(columns)));
  return *series_.back();
}

void File::flush() {
  for (auto& s : series_) s->write_pending();
  check(H5Fflush(id_, H5F_SCOPE_GLOBAL), "flush " + path_);
  last_flush_ = std::chrono::steady_clock::now();
}

void File::hold() {
  held_ = true;
  for (auto& s : series_) s->mark();
}

void File::take_back() {
  for (auto& s : series_) s->take_back();
}

bool File::maybe_flush() {
  if (held_) return false;
  auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_flush_).count() < interval_) return false;
  flush();
  return true;
}

// ---- Series ----------------------------------------------------------------------------------

Series::Series(File* file, std::string group, std::vector<Column> columns)
    : file_(file), group_(std::move(group)), columns_(std::move(columns)) {
  hid_t g = file_->ensure_group(group_);
  auto create = [&](const std::string& name, const std::vector<std::uint64_t>& row_shape, ColumnType type,
                    const std::string& unit) {
    std::size_t row = 1;
    for (auto s : row_shape) row *= s;
    std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED},
        chunk{std::max<hsize_t>(1, 4096 / std::max<std::size_t>(row, 1))};
    // A zero-length dimension (no particles, no panels) cannot be chunked at its own size.
    for (auto s : row_shape)
      dims.push_back(s), maxdims.push_back(s == 0 ? H5S_UNLIMITED : s), chunk.push_back(std::max<hsize_t>(s, 1));
    Id space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data()));
    Id dcpl(H5Pcreate(H5P_DATASET_CREATE));
    H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
    // Field snapshots and particle states are large and compress well (F is mostly 0 or 1):
    // byte shuffle + deflate level 1, a few ms per snapshot. Chunks are written only at flush,
    // whole, so compression does not weaken the crash safety above.
    if (row >= 4096 && H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {
      H5Pset_shuffle(dcpl);
      H5Pset_deflate(dcpl, 1);
    }
    if (file_->resuming() && H5Lexists(g, name.c_str(), H5P_DEFAULT) > 0) {
      // a restart: keep the rows up to the checkpoint, drop the ones after it
      hid_t ds = check(H5Dopen2(g, name.c_str(), H5P_DEFAULT), group_ + "/" + name);
      ids_.push_back(ds);
      std::vector<hsize_t> have(dims.size());
      {
        Id old(check(H5Dget_space(ds), "space of " + group_ + "/" + name));
        if (H5Sget_simple_extent_ndims(old) != int(dims.size()))
          throw InputError(
              fmt::format("{}: {}/{} has another shape than this case writes", file_->path(), group_, name));
        H5Sget_simple_extent_dims(old, have.data(), nullptr);
      }
      const std::uint64_t keep = file_->keep(group_);
      if (have[0] < keep)
        throw InputError(
            fmt::format("{}: {}/{} has {} rows, the checkpoint counts {}: the file lost rows written "
                        "before the checkpoint",
                        file_->path(), group_, name, have[0], keep));
      have[0] = keep;
      check(H5Dset_extent(ds, have.data()), "cut " + group_ + "/" + name);
      written_ = keep;
      return row;
    }
    if (H5Lexists(g, name.c_str(), H5P_DEFAULT) > 0) h5fail(fmt::format("{}/{} written twice", group_, name));
    hid_t ds =
        check(H5Dcreate2(g, name.c_str(), file_type(type), space, H5P_DEFAULT, dcpl, H5P_DEFAULT), group_ + "/" + name);
    ids_.push_back(ds);  // closed by ~Series
    if (!unit.empty()) write_string_attribute(ds, "unit", unit);
    return row;
  };
  create("time", {}, ColumnType::Real, "s");
  for (const auto& c : columns_) row_size_.push_back(create(c.name, c.row_shape, c.type, c.unit));
  pending_.resize(columns_.size());
}

Series::~Series() {
  for (auto id : ids_) H5Dclose(id);
}

void Series::append(double t, std::initializer_list<std::span<const double>> columns) {
  if (columns.size() != columns_.size())
    throw RunError(
        fmt::format("internal: {} append with {} columns, expected {}", group_, columns.size(), columns_.size()));
  std::size_t i = 0;
  for (const auto& span : columns) {
    if (span.size() != row_size_[i])
      throw RunError(fmt::format("internal: {}/{} row of {} values, expected {}", group_, columns_[i].name, span.size(),
                                 row_size_[i]));
    pending_[i].insert(pending_[i].end(), span.begin(), span.end());
    ++i;
  }
  pending_time_.push_back(t);
}

void Series::take_back() {
  pending_time_.resize(std::min(mark_, pending_time_.size()));
  for (std::size_t c = 0; c < pending_.size(); ++c)
    pending_[c].resize(std::min(pending_[c].size(), pending_time_.size() * row_size_[c]));
}

void Series::write_pending() {
  std::size_t n = pending_time_.size();
  if (n == 0 || broken_) return;
  // All columns are written before any buffer is cleared; a failure (a full disk) marks the series
  // broken, so later flushes do not write columns out of step with `time`.
  struct Broken {
    bool& flag;
    bool done = false;
    ~Broken() {
      if (!done) flag = true;
    }
  } guard{broken_};
  auto extend_write = [&](hid_t ds, const void* data, hid_t mtype, const std::string& name) {
    std::vector<hsize_t> dims;
    {
      Id space(check(H5Dget_space(ds), "space of " + name));
      dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
      H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    }
    std::vector<hsize_t> grown = dims;
    grown[0] = written_ + n;
    check(H5Dset_extent(ds, grown.data()), "extend " + name);
    Id fspace(check(H5Dget_space(ds), "space of " + name));
    std::vector<hsize_t> start(dims.size(), 0), count = grown;
    start[0] = written_;
    count[0] = n;
    H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
    Id mspace(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr));
    check(H5Dwrite(ds, mtype, mspace, fspace, H5P_DEFAULT, data), "write " + name);
  };
  extend_write(ids_[0], pending_time_.data(), H5T_NATIVE_DOUBLE, group_ + "/time");
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    const std::string name = group_ + "/" + columns_[c].name;
    if (columns_[c].type == ColumnType::Int) {
      std::vector<std::int64_t> ints(pending_[c].size());
      for (std::size_t k = 0; k < ints.size(); ++k) ints[k] = std::llround(pending_[c][k]);
      extend_write(ids_[c + 1], ints.data(), mem_type(ColumnType::Int), name);
    } else {
      extend_write(ids_[c + 1], pending_[c].data(), mem_type(ColumnType::Real), name);
    }
  }
  for (auto& p : pending_) p.clear();
  written_ += n;
  pending_time_.clear();
  mark_ = 0;
  guard.done = true;
}

// ---- reading ---------------------------------------------------------------------------------

namespace {
/// Why a file does not open as HDF5: missing, empty, not HDF5 at all, or HDF5 but damaged.
std::string why_not_hdf5(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return "no such file";
  if (std::filesystem::is_directory(path, ec)) return "a folder, not a file";
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size == 0) return "an empty file (0 bytes)";
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot be read";
  char head[8] = {};
  in.read(head, sizeof head);
  static const char kSignature[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
  if (std::equal(head, head + 8, kSignature))
    return fmt::format("an HDF5 file that does not open ({} bytes: truncated or damaged?)", size);
  return "not an HDF5 file";
}

struct ReadFile {
  hid_t id;
  explicit ReadFile(const std::string& path) {
    silence();
    id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0) throw InputError(fmt::format("{}: cannot open as an HDF5 file: {}", path, why_not_hdf5(path)));
  }
  ~ReadFile() { H5Fclose(id); }
};
}  // namespace

bool exists(const std::string& file, const std::string& object) {
  ReadFile f(file);
  if (object == "/") return true;
  // Check every component, since H5Lexists fails on a missing intermediate group.
  std::string partial;
  std::size_t pos = 1;
  while (pos <= object.size()) {
    auto next = object.find('/', pos);
    partial = object.substr(0, next);
    if (H5Lexists(f.id, partial.c_str(), H5P_DEFAULT) <= 0) return false;
    if (next == std::string::npos) break;
    pos = next + 1;
  }
  return true;
}

std::vector<double> read(const std::string& file, const std::string& dataset, std::vector<std::uint64_t>* shape) {
  ReadFile f(file);
  hid_t ds = H5Dopen2(f.id, dataset.c_str(), H5P_DEFAULT);
  if (ds < 0) throw InputError(fmt::format("{}: no dataset {}", file, dataset));
  hid_t space = H5Dget_space(ds);
  int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  std::size_t n = 1;
  for (auto d : dims) n *= d;
  std::vector<double> data(n);
  if (n > 0 && H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0) {
    H5Sclose(space);
    H5Dclose(ds);
    throw InputError(fmt::format("{}: cannot read {} as numbers", file, dataset));
  }
  H5Sclose(space);
  H5Dclose(ds);
  if (shape) shape->assign(dims.begin(), dims.end());
  return data;
}

std::string read_attribute(const std::string& file, const std::string& object, const std::string& name) {
  ReadFile f(file);
  hid_t obj = H5Oopen(f.id, object.c_str(), H5P_DEFAULT);
  if (obj < 0) throw InputError(fmt::format("{}: no object {}", file, object));
  hid_t attr = H5Aopen(obj, name.c_str(), H5P_DEFAULT);
  if (attr < 0) {
    H5Oclose(obj);
    throw InputError(fmt::format("{}: {} has no attribute {}", file, object, name));
  }
  hid_t type = H5Aget_type(attr);
  std::string out;
  if (H5Tis_variable_str(type) > 0) {
    hid_t mtype = H5Tcopy(H5T_C_S1);
    H5Tset_size(mtype, H5T_VARIABLE);
    H5Tset_cset(mtype, H5Tget_cset(type));
    char* p = nullptr;
    if (H5Aread(attr, mtype, &p) >= 0 && p) {
      out = p;
      H5free_memory(p);
    }
    H5Tclose(mtype);
  } else {
    std::size_t size = H5Tget_size(type);
    std::string buf(size, '\0');
    hid_t mtype = H5Tcopy(H5T_C_S1);
    H5Tset_size(mtype, size);
    H5Aread(attr, mtype, buf.data());
    H5Tclose(mtype);
    out = buf.c_str();
  }
  H5Tclose(type);
  H5Aclose(attr);
  H5Oclose(obj);
  return out;
}

void write_links(const std::string& path, const std::string& case_text,
                 const std::vector<std::pair<std::string, std::pair<std::string, std::string>>>& links) {
  File f(path, case_text);
  for (const auto& [name, target] : links) {
    std::string link = name.front() == '/' ? name : "/" + name;
    check(
        H5Lcreate_external(target.first.c_str(), target.second.c_str(), f.id(), link.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        "external link " + link);
  }
  f.flush();
}

}  // namespace cosim::h5
