// Checkpoint files through the HDF5 C API (cosim/checkpoint.hpp).
#include "cosim/checkpoint.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "cosim/errors.hpp"

namespace cosim {

namespace {

/// fsync a file or a folder by path (a rename is durable once its folder is synced).
void sync_path(const std::string& path, bool folder) {
  const int fd = ::open(path.c_str(), folder ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) throw RunError(fmt::format("{}: cannot open to sync it", path));
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw RunError(fmt::format("{}: fsync failed", path));
}

}  // namespace

Archive::Archive(const std::string& path, Mode mode) : path_(path), mode_(mode) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (mode == Mode::Write) {
    if (auto dir = std::filesystem::path(path).parent_path(); !dir.empty()) std::filesystem::create_directories(dir);
    id_ = H5Fcreate((path + ".tmp").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (id_ < 0) throw RunError(fmt::format("{}.tmp: cannot create the checkpoint file", path));
  } else {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw InputError(fmt::format("{}: no such checkpoint file", path));
    id_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id_ < 0) throw InputError(fmt::format("{}: not a readable checkpoint (not HDF5, or damaged)", path));
  }
}

Archive::~Archive() {
  if (id_ >= 0) H5Fclose(id_);
  if (mode_ == Mode::Write && id_ >= 0) std::remove((path_ + ".tmp").c_str());  // never committed
}

Archive::Scope Archive::scope(const std::string& name) {
  const std::size_t keep = prefix_.size();
  prefix_ += name + "/";
  return Scope{*this, keep};
}

bool Archive::has(const std::string& name) const {
  const std::string full = "/" + prefix_ + name;
  std::size_t pos = 1;
  while (true) {
    const std::size_t next = full.find('/', pos);
    if (H5Lexists(id_, full.substr(0, next).c_str(), H5P_DEFAULT) <= 0) return false;
    if (next == std::string::npos) return true;
    pos = next + 1;
  }
}

void Archive::put(const std::string& name, const void* data, std::size_t n, bool integer) {
  const std::string full = "/" + prefix_ + name;
  const hsize_t dims[1] = {n};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hid_t ds =
      H5Dcreate2(id_, full.c_str(), integer ? H5T_STD_I64LE : H5T_IEEE_F64LE, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Pclose(lcpl);
  H5Sclose(space);
  if (ds < 0) throw RunError(fmt::format("{}.tmp: cannot create {}", path_, full));
  const herr_t rc =
      n > 0 ? H5Dwrite(ds, integer ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : 0;
  H5Dclose(ds);
  if (rc < 0) throw RunError(fmt::format("{}.tmp: cannot write {} (disk full?)", path_, full));
}

namespace {
template <class T>
std::vector<T> read_all(hid_t file, const std::string& path, const std::string& full, hid_t mtype) {
  const hid_t ds = H5Dopen2(file, full.c_str(), H5P_DEFAULT);
  if (ds < 0)
    throw InputError(fmt::format("{}: the checkpoint has no {} (incomplete, or of another case?)", path, full));
  const hid_t space = H5Dget_space(ds);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  H5Sclose(space);
  std::vector<T> v(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
  const herr_t rc = v.empty() ? 0 : H5Dread(ds, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(ds);
  if (rc < 0) throw InputError(fmt::format("{}: cannot read {} (damaged checkpoint)", path, full));
  return v;
}
}  // namespace

std::vector<double> Archive::get_real(const std::string& name) const {
  return read_all<double>(id_, path_, "/" + prefix_ + name, H5T_NATIVE_DOUBLE);
}
std::vector<std::int64_t> Archive::get_int(const std::string& name) const {
  return read_all<std::int64_t>(id_, path_, "/" + prefix_ + name, H5T_NATIVE_INT64);
}

void Archive::check_size(const std::string& name, std::size_t got, std::size_t want) const {
  if (got != want)
    throw InputError(fmt::format("{}: /{}{} holds {} values, this case needs {} (a checkpoint of another case?)", path_,
                                 prefix_, name, got, want));
}

void Archive::io(const std::string& name, std::vector<double>& v) {
  if (writing()) return put(name, v.data(), v.size(), false);
  v = get_real(name);
}

template <class T>
void Archive::io_ints(const std::string& name, std::vector<T>& v) {
  if (writing()) {
    const std::vector<std::int64_t> w(v.begin(), v.end());
    return put(name, w.data(), w.size(), true);
  }
  const std::vector<std::int64_t> r = get_int(name);
  v.assign(r.begin(), r.end());
}

void Archive::io(const std::string& name, std::vector<int>& v) { io_ints(name, v); }
void Archive::io(const std::string& name, std::vector<long>& v) { io_ints(name, v); }
void Archive::io(const std::string& name, std::vector<std::uint8_t>& v) { io_ints(name, v); }

void Archive::io(const std::string& name, double& x) {
  std::vector<double> v{x};
  io(name, v);
  if (!writing()) check_size(name, v.size(), 1), x = v[0];
}

namespace {
template <class T>
void io_int_scalar(Archive& a, const std::string& name, T& x) {
  std::vector<long> v{static_cast<long>(x)};
  a.io(name, v);
  if (!a.writing()) {
    if (v.size() != 1) throw InputError(fmt::format("{}: {} is not one value", a.path(), name));
    x = static_cast<T>(v[0]);
  }
}
}  // namespace

void Archive::io(const std::string& name, long& x) { io_int_scalar(*this, name, x); }
void Archive::io(const std::string& name, int& x) { io_int_scalar(*this, name, x); }
void Archive::io(const std::string& name, bool& x) { io_int_scalar(*this, name, x); }
void Archive::io(const std::string& name, std::uint32_t& x) { io_int_scalar(*this, name, x); }

void Archive::io(const std::string& name, h5::File::Rows& rows) {
  auto in = scope(name);
  if (writing()) {
    for (auto& [group, n] : rows) {
      long count = static_cast<long>(n);
      io(group.substr(1), count);  // "/fields" -> NAME/fields
    }
    return;
  }
  rows.clear();
  const std::string full = "/" + prefix_;
  const hid_t g = H5Gopen2(id_, full.c_str(), H5P_DEFAULT);
  if (g < 0) throw InputError(fmt::format("{}: the checkpoint has no {}", path_, full));
  H5G_info_t info{};
  H5Gget_info(g, &info);
  std::vector<std::string> names;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char buf[256] = {};
    H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, buf, sizeof buf - 1, H5P_DEFAULT);
    names.emplace_back(buf);
  }
  H5Gclose(g);
  for (const std::string& group : names) {
    long count = 0;
    io(group, count);
    rows["/" + group] = static_cast<std::uint64_t>(count);
  }
}

void Archive::output(h5::File& file) {
  if (!writing()) return;
  file.flush();
  h5::File::Rows rows = file.rows();
  io("output/rows", rows);
}

h5::File::Rows Archive::output_rows() {
  h5::File::Rows rows;
  io("output/rows", rows);
  return rows;
}

void Archive::text(const std::string& name, std::string& value) {
  if (writing()) {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(id_, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
    const char* p = value.c_str();
    const herr_t rc = attr >= 0 ? H5Awrite(attr, type, &p) : -1;
    if (attr >= 0) H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
    if (rc < 0) throw RunError(fmt::format("{}.tmp: cannot write the attribute {}", path_, name));
    return;
  }
  const hid_t attr = H5Aopen(id_, name.c_str(), H5P_DEFAULT);
  if (attr < 0) throw InputError(fmt::format("{}: the checkpoint has no attribute {}", path_, name));
  const hid_t type = H5Aget_type(attr);
  const hid_t mtype = H5Tcopy(H5T_C_S1);
  H5Tset_size(mtype, H5T_VARIABLE);
  H5Tset_cset(mtype, H5Tget_cset(type));
  char* p = nullptr;
  const herr_t rc = H5Tis_variable_str(type) > 0 ? H5Aread(attr, mtype, &p) : -1;
  if (rc >= 0 && p) value = p;
  if (p) H5free_memory(p);
  H5Tclose(mtype);
  H5Tclose(type);
  H5Aclose(attr);
  if (rc < 0) throw InputError(fmt::format("{}: the attribute {} is not a string", path_, name));
}

void Archive::commit() {
  if (!writing() || id_ < 0) return;
  const herr_t rc = H5Fclose(id_);
  id_ = -1;
  const std::string tmp = path_ + ".tmp";
  if (rc < 0) throw RunError(fmt::format("{}: cannot close (disk full?)", tmp));
  sync_path(tmp, false);
  std::error_code ec;
  std::filesystem::rename(tmp, path_, ec);
  if (ec) throw RunError(fmt::format("{}: cannot rename to {}: {}", tmp, path_, ec.message()));
  const auto dir = std::filesystem::path(path_).parent_path();
  sync_path(dir.empty() ? "." : dir.string(), true);
}

std::unique_ptr<Archive> open_restart(const std::string& program, const std::string& file, const std::string& attach,
                                      h5::File::Rows& keep) {
  if (file.empty()) return nullptr;
  if (attach.empty())
    throw InputError(fmt::format("{} run --restart {}: continues a coupled run (with --attach)", program, file));
  auto a = std::make_unique<Archive>(file, Archive::Mode::Read);
  keep = a->output_rows();
  return a;
}

std::string checkpoint_path(const std::string& folder, const std::string& side, std::uint64_t window) {
  return (std::filesystem::path(folder) / fmt::format("{}-{:09d}.h5", side, window)).string();
}

std::vector<std::uint64_t> checkpoint_windows(const std::string& folder, const std::string& side) {
  std::vector<std::uint64_t> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return out;
  const std::string head = side + "-";
  for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() != head.size() + 12 || name.compare(0, head.size(), head) != 0 ||
        name.compare(name.size() - 3, 3, ".h5") != 0)
      continue;
    const std::string digits = name.substr(head.size(), 9);
    if (digits.find_first_not_of("0123456789") != std::string::npos) continue;
    out.push_back(std::stoull(digits));
  }
  std::sort(out.begin(), out.end());
  return out;
}

void remove_checkpoints_before(const std::string& folder, const std::string& side, std::uint64_t window) {
  for (std::uint64_t w : checkpoint_windows(folder, side))
    if (w < window) std::filesystem::remove(checkpoint_path(folder, side, w));
}

}  // namespace cosim
