// Transport layer of the coupling (DESIGN.md section 2): one shared-memory segment per run.
//
// The segment holds one plain struct, the Header, followed by fixed arrays sized by `capacity`
// (the most panels the run may have):
//   panels      capacity x 5   x, y, nx, ny, length of each wet-surface panel (written by the flume)
//   pressure    2 x capacity   Pa, gauge, double buffer: the flume writes one, the DEM reads the other
//   velocity    2 x capacity x 2  u, v (m/s) of each panel, double buffer: the DEM writes, the flume reads
//   caisson     2 x 9          the caisson's rigid state beside the velocity buffer of the same index:
//                              x, y, theta (m, m, rad: displacement of its centre of gravity and
//                              rotation since the start), u, v, omega (m/s, rad/s), du/dt, dv/dt,
//                              domega/dt over the window
// The coordinator swaps buffer indices between windows; nothing is copied.
//
// Synchronisation: per side, a `go` semaphore (the window is open) and a `done` semaphore (the
// side finished it). Waits spin briefly (bounded) and then block in slices of a few milliseconds,
// beating the side's heartbeat and looking at the run state, so that a dead partner is noticed.
//
// Security: the segment is created owner-only (0600) under a name unique to the run
// ("cosim-<pid>-<random>"); whoever attaches checks the magic number, the protocol version and
// the segment's real size against the header before it reads anything else, and every panel
// count read from the header is checked against the capacity.
#pragma once
#include <atomic>
#include <boost/interprocess/mapped_region.hpp>
#include <boost/interprocess/shared_memory_object.hpp>
#include <boost/interprocess/sync/interprocess_semaphore.hpp>
#include <cstdint>
#include <span>
#include <string>

namespace coupler {

inline constexpr std::uint64_t kMagic = 0x47455350494d534fULL;  // "OSMIPSEG": cosim segment
inline constexpr std::uint32_t kProtocolVersion = 3;
/// Values in a caisson buffer (see the layout above).
inline constexpr std::size_t kCaissonValues = 9;

enum class Side : int { Flume = 0, Dem = 1 };
inline const char* side_name(Side s) { return s == Side::Flume ? "flume" : "dem"; }

/// Lifecycle of a run, as every process sees it (STYLE.md 7).
enum class RunState : std::uint32_t {
  Created = 0,   // the coordinator made the segment
  Ready = 1,     // the flume published its panels; the DEM may read them
  Running = 2,   // windows are being exchanged
  Finished = 3,  // the coordinator closed the last window: solvers finalise and exit 0
  Failed = 4,    // a side failed or the run was stopped: solvers flush and exit
};

/// One side's block: its heartbeat, progress, error and semaphores. 64-byte aligned so the two
/// sides' hot counters never share a cache line.
struct alignas(64) SideBlock {
  std::atomic<std::int64_t> heartbeat_ns{0};  // CLOCK_MONOTONIC, system-wide
  std::atomic<std::uint32_t> attached{0};
  std::atomic<std::int32_t> error_code{0};
  std::atomic<std::uint64_t> done_seq{0};  // the last window this side completed
  double proposed_dt = 0;                  // flume: its stable step for the next window (s)
  double window_seconds = 0;               // wall seconds this side spent in the last window
  std::uint32_t substeps = 0;              // dem: sub-steps taken in the last window
  double power = 0;  // W per metre: the fluid's work rate on the caisson at the window's end, as this side sees it
  char error_message[512] = {};
  boost::interprocess::interprocess_semaphore go{0};
  boost::interprocess::interprocess_semaphore done{0};
};

struct Header {
  std::uint64_t magic = kMagic;
  std::uint32_t version = kProtocolVersion;
  std::uint32_t capacity = 0;  // panels the arrays can hold
  std::uint64_t segment_bytes = 0;
  std::atomic<std::uint32_t> state{static_cast<std::uint32_t>(RunState::Created)};
  std::atomic<std::uint32_t> panel_count{0};
  std::uint64_t panel_hash = 0;
  // The run's coupling settings, written by the coordinator before the solvers start; each solver
  // checks them against its own reading of the case (the handshake).
  double max_window = 0;                     // coupling.max_window (s)
  std::uint32_t mode = 0;                    // 0 two-way, 1 one-way
  std::uint32_t scheme = 0;                  // 0 parallel, 1 serial, 2 implicit
  double window_start = 0, window_end = 0;   // s: the open window [start, end]
  std::atomic<std::uint64_t> window_seq{0};  // 1, 2, ...: the window being worked on
  // implicit: the pass over the window being worked on, 0 the first; above 0 the window is
  // repeated (each side restores its window-start state first and drops what the last pass would
  // have written). A new window (window_seq) accepts the last pass of the one before.
  std::atomic<std::uint32_t> iteration{0};
  std::atomic<std::uint32_t> pressure_read{0};  // buffer the DEM reads (the flume writes the other)
  std::atomic<std::uint32_t> velocity_read{0};  // buffer the flume reads (the DEM writes the other)
  SideBlock side[2];
};

/// Bytes of a segment of `capacity` panels.
std::size_t segment_size(std::uint32_t capacity);
/// A name unique to this run: "cosim-<pid>-<16 hex digits>".
std::string unique_segment_name();
/// Remove segments "cosim-<pid>-*" whose creating process is gone (left by a killed run).
int remove_stale_segments();
/// Hash of panel geometry (rows x, y, nx, ny, length), every value rounded to 1e-9 (m, or of the
/// unit normal) first: each side hashes the panels it computed from its own reading of the case,
/// and equal geometry gives equal hashes whatever the last bits of the arithmetic.
std::uint64_t panel_hash(std::span<const double> panels);
std::int64_t monotonic_ns();

/// A mapped segment. The coordinator creates it (and removes it when destroyed); a solver attaches.
class Segment {
 public:
  static Segment create(const std::string& name, std::uint32_t capacity);
  static Segment attach(const std::string& name);
  Segment(Segment&&) noexcept;
  Segment& operator=(Segment&&) = delete;
  ~Segment();

  Header& header() { return *header_; }
  const Header& header() const { return *header_; }
  const std::string& name() const { return name_; }
  /// The capacity checked when the segment was made or attached (never re-read from the header).
  std::uint32_t capacity() const { return capacity_; }
  /// Panel count from the header, checked against the capacity (throws RunError if corrupt).
  std::uint32_t panel_count() const;

  std::span<double> panels();                        // capacity x 5
  std::span<double> pressure(std::uint32_t buffer);  // capacity
  std::span<double> velocity(std::uint32_t buffer);  // capacity x 2
  std::span<double> caisson(std::uint32_t buffer);   // kCaissonValues

 private:
  Segment() = default;
  std::string name_;
  bool owner_ = false;
  boost::interprocess::shared_memory_object shm_;
  boost::interprocess::mapped_region region_;
  Header* header_ = nullptr;
  double* data_ = nullptr;
  std::uint32_t capacity_ = 0;
};

/// Wait on a semaphore: a bounded spin (a few microseconds), then blocking waits of `slice_ms`
/// between which `keep_waiting()` is asked (heartbeats, partner checks). False if it said stop.
template <class KeepWaiting>
bool wait_on(boost::interprocess::interprocess_semaphore& sem, KeepWaiting&& keep_waiting, int slice_ms = 5);

}  // namespace coupler

#include "segment_wait.hpp"
