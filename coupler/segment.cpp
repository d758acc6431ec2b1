#include "segment.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <new>
#include <random>

#include "cosim/errors.hpp"

namespace bip = boost::interprocess;

namespace coupler {

namespace {
constexpr std::size_t kHeaderBytes = (sizeof(Header) + 63) / 64 * 64;
std::size_t doubles_for(std::uint32_t capacity) {
  return std::size_t(capacity) * 5 + 2 * std::size_t(capacity) + 4 * std::size_t(capacity) + 2 * kCaissonValues;
}
}  // namespace

std::size_t segment_size(std::uint32_t capacity) { return kHeaderBytes + doubles_for(capacity) * sizeof(double); }

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return std::int64_t(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

std::string unique_segment_name() {
  std::random_device rd;
  std::uint64_t r = (std::uint64_t(rd()) << 32) ^ rd() ^ std::uint64_t(monotonic_ns());
  return fmt::format("cosim-{}-{:016x}", getpid(), r);
}

int remove_stale_segments() {
  int removed = 0;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/dev/shm", ec)) {
    std::string n = e.path().filename().string();
    if (n.rfind("cosim-", 0) != 0) continue;
    auto dash = n.find('-', 6);
    if (dash == std::string::npos) continue;
    pid_t pid = 0;
    try {
      pid = static_cast<pid_t>(std::stol(n.substr(6, dash - 6)));
    } catch (...) {
      continue;
    }
    if (pid > 0 && kill(pid, 0) != 0 && errno == ESRCH && e.path().parent_path() == "/dev/shm") {
      if (bip::shared_memory_object::remove(n.c_str())) ++removed;
    }
  }
  return removed;
}

std::uint64_t panel_hash(std::span<const double> panels) {
  // FNV-1a over the bytes of the values in units of 1e-9 (little-endian 64-bit integers).
  std::uint64_t h = 1469598103934665603ULL;
  for (double v : panels) {
    const auto q = static_cast<std::uint64_t>(std::llround(v * 1e9));
    for (int b = 0; b < 8; ++b) h = (h ^ ((q >> (8 * b)) & 0xffu)) * 1099511628211ULL;
  }
  return h;
}

Segment Segment::create(const std::string& name, std::uint32_t capacity) {
  Segment s;
  s.name_ = name;
  bip::permissions owner_only(0600);
  try {
    s.shm_ = bip::shared_memory_object(bip::create_only, name.c_str(), bip::read_write, owner_only);
  } catch (const bip::interprocess_exception& e) {
    throw cosim::RunError(fmt::format("cannot create the shared-memory segment {}: {}", name, e.what()));
  }
  s.owner_ = true;
  // umask may have narrowed the mode; make sure it is exactly owner read/write.
  fchmod(static_cast<int>(s.shm_.get_mapping_handle().handle), 0600);
  const std::size_t bytes = segment_size(capacity);
  s.shm_.truncate(static_cast<bip::offset_t>(bytes));
  s.region_ = bip::mapped_region(s.shm_, bip::read_write);
  std::memset(s.region_.get_address(), 0, bytes);
  s.header_ = new (s.region_.get_address()) Header();
  s.header_->capacity = capacity;
  s.capacity_ = capacity;
  s.header_->segment_bytes = bytes;
  s.data_ = reinterpret_cast<double*>(static_cast<char*>(s.region_.get_address()) + kHeaderBytes);
  return s;
}

Segment Segment::attach(const std::string& name) {
  Segment s;
  s.name_ = name;
  try {
    s.shm_ = bip::shared_memory_object(bip::open_only, name.c_str(), bip::read_write);
    s.region_ = bip::mapped_region(s.shm_, bip::read_write);
  } catch (const bip::interprocess_exception& e) {
    throw cosim::RunError(fmt::format("cannot attach to the shared-memory segment {}: {}", name, e.what()));
  }
  const std::size_t real = s.region_.get_size();
  if (real < sizeof(Header))
    throw cosim::RunError(fmt::format("segment {}: {} bytes, smaller than its header", name, real));
  s.header_ = static_cast<Header*>(s.region_.get_address());
  const Header& h = *s.header_;
  if (h.magic != kMagic) throw cosim::RunError(fmt::format("segment {}: not a coupling segment (bad magic)", name));
  if (h.version != kProtocolVersion)
    throw cosim::RunError(
        fmt::format("segment {}: protocol version {}, this program speaks {}", name, h.version, kProtocolVersion));
  if (h.capacity > (1u << 24) || segment_size(h.capacity) > real || h.segment_bytes != segment_size(h.capacity))
    throw cosim::RunError(fmt::format("segment {}: capacity {} does not fit its {} bytes", name, h.capacity, real));
  s.capacity_ = h.capacity;
  s.data_ = reinterpret_cast<double*>(static_cast<char*>(s.region_.get_address()) + kHeaderBytes);
  return s;
}

Segment::Segment(Segment&& o) noexcept
    : name_(std::move(o.name_)),
      owner_(o.owner_),
      shm_(std::move(o.shm_)),
      region_(std::move(o.region_)),
      header_(o.header_),
      data_(o.data_),
      capacity_(o.capacity_) {
  o.owner_ = false;
  o.header_ = nullptr;
  o.data_ = nullptr;
}

Segment::~Segment() {
  if (owner_) bip::shared_memory_object::remove(name_.c_str());
}

std::uint32_t Segment::panel_count() const {
  std::uint32_t n = header_->panel_count.load(std::memory_order_acquire);
  if (n > capacity_)
    throw cosim::RunError(fmt::format("segment {}: panel count {} exceeds its capacity {}", name_, n, capacity_));
  return n;
}

namespace {
std::uint32_t checked_buffer(std::uint32_t b) {
  if (b > 1) throw cosim::RunError(fmt::format("coupling segment: buffer index {} is not 0 or 1", b));
  return b;
}
}  // namespace

std::span<double> Segment::panels() { return {data_, std::size_t(capacity()) * 5}; }
std::span<double> Segment::pressure(std::uint32_t b) {
  return {data_ + std::size_t(capacity()) * (5 + checked_buffer(b)), capacity()};
}
std::span<double> Segment::velocity(std::uint32_t b) {
  return {data_ + std::size_t(capacity()) * (7 + 2 * checked_buffer(b)), std::size_t(capacity()) * 2};
}
std::span<double> Segment::caisson(std::uint32_t b) {
  return {data_ + std::size_t(capacity()) * 11 + kCaissonValues * checked_buffer(b), kCaissonValues};
}

}  // namespace coupler
