// The floor of a window round trip on this machine: two processes and one shared mapping, nothing
// else (no segment header, no semaphores, no window logic). Side A writes n doubles and bumps its
// sequence word; side B waits for it, checks the n values, writes 2 n back (u, v per panel, as the
// coupler's velocities) and bumps its word; A waits and checks them. A wait spins on the word for
// a bounded time (by the monotonic clock, as coupler/segment_wait.hpp does), then sleeps on it
// with a futex; the writer wakes the futex only when the other side sleeps.
//
//   bench_shm_floor --panels N [--windows W] [--spin-us S]
// Both sides are children of a process that only waits, as the coupler's solvers are. Prints
// `panels N median_us M p99_us P` (A's view, per round trip; a tenth of the windows, at least 200,
// dropped first). Exit 3 on a payload mismatch.
#include <linux/futex.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <vector>

namespace {

std::int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return std::int64_t(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

/// One direction's sequence word and whether its reader sleeps on it; a cache line each.
struct alignas(64) Word {
  std::atomic<std::uint32_t> seq{0};
  std::atomic<std::uint32_t> sleeping{0};
};

struct Shared {
  Word to_b, to_a;
};

void publish(Word& w, std::uint32_t seq) {
  w.seq.store(seq);  // sequentially consistent: a reader that went to sleep before sees it, or we see it asleep
  if (w.sleeping.load() != 0)
    syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&w.seq), FUTEX_WAKE, 1, nullptr, nullptr, 0);
}

void await(Word& w, std::uint32_t seq, std::int64_t spin_ns) {
  const std::int64_t until = now_ns() + spin_ns;
  do {
    if (w.seq.load(std::memory_order_acquire) == seq) return;
  } while (now_ns() < until);
  for (;;) {
    w.sleeping.fetch_add(1);
    const std::uint32_t seen = w.seq.load();
    if (seen != seq) {
      timespec slice{0, 5000000};  // 5 ms, as the coupler's slices
      syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&w.seq), FUTEX_WAIT, seen, &slice, nullptr, 0);
    }
    w.sleeping.fetch_sub(1);
    if (w.seq.load(std::memory_order_acquire) == seq) return;
  }
}

double value(std::uint32_t seq, std::size_t i) { return double(seq) * 65536.0 + double(i); }

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 512;
  long windows = 20000;
  double spin_us = 20;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--panels"))
      n = std::strtoul(argv[i + 1], nullptr, 10);
    else if (!std::strcmp(argv[i], "--windows"))
      windows = std::strtol(argv[i + 1], nullptr, 10);
    else if (!std::strcmp(argv[i], "--spin-us"))
      spin_us = std::strtod(argv[i + 1], nullptr);
    else {
      std::fprintf(stderr, "bench_shm_floor: unknown option %s (--panels N --windows W --spin-us S)\n", argv[i]);
      return 2;
    }
  }
  if (n < 1 || n > 65536 || windows < 1) {
    std::fprintf(stderr, "bench_shm_floor: --panels 1..65536, --windows >= 1\n");
    return 2;
  }
  const long warmup = std::max(200L, windows / 10), total = windows + warmup;
  // the two sides' buffers, then A's timings (read by the parent once both sides have ended)
  const std::size_t bytes = sizeof(Shared) + (3 * n + std::size_t(total)) * sizeof(double);
  void* mem = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (mem == MAP_FAILED) return 1;
  auto* sh = new (mem) Shared();
  double* to_b = reinterpret_cast<double*>(static_cast<char*>(mem) + sizeof(Shared));
  double* to_a = to_b + n;
  double* timed = to_a + 2 * n;
  const auto spin_ns = static_cast<std::int64_t>(spin_us * 1e3);

  const pid_t b = fork();
  if (b == 0) {  // side B: answer every window
    for (std::uint32_t k = 1; k <= std::uint32_t(total); ++k) {
      await(sh->to_b, k, spin_ns);
      bool ok = true;
      for (std::size_t i = 0; i < n; ++i) {
        ok = ok && to_b[i] == value(k, i);
        to_a[2 * i] = to_b[i] + 0.5, to_a[2 * i + 1] = -to_b[i];
      }
      if (!ok) to_a[0] = -1;  // A sees the mismatch too
      publish(sh->to_a, k);
      if (!ok) _exit(3);
    }
    _exit(0);
  }
  // Side A is a child too, started as B was: the two sides are placed by the scheduler as the
  // coupler's two solvers are (started by a parent that only waits), not one beside its parent.
  const pid_t a = fork();
  if (a == 0) {
    for (std::uint32_t k = 1; k <= std::uint32_t(total); ++k) {
      const std::int64_t t0 = now_ns();
      for (std::size_t i = 0; i < n; ++i) to_b[i] = value(k, i);
      publish(sh->to_b, k);
      await(sh->to_a, k, spin_ns);
      for (std::size_t i = 0; i < n; ++i)
        if (to_a[2 * i] != value(k, i) + 0.5 || to_a[2 * i + 1] != -value(k, i)) _exit(3);
      timed[k - 1] = double(now_ns() - t0) * 1e-3;
    }
    _exit(0);
  }
  int sa = 0, sb = 0;
  waitpid(a, &sa, 0);
  waitpid(b, &sb, 0);
  if (!WIFEXITED(sa) || WEXITSTATUS(sa) != 0 || !WIFEXITED(sb) || WEXITSTATUS(sb) != 0) {
    std::fprintf(stderr, "bench_shm_floor: payload mismatch\n");
    return 3;
  }
  std::vector<double> us(timed + warmup, timed + total);
  std::sort(us.begin(), us.end());
  auto q = [&](double f) {
    return us[std::min(us.size() - 1, static_cast<std::size_t>(f * double(us.size() - 1) + 0.5))];
  };
  std::printf("panels %zu median_us %.2f p99_us %.2f\n", n, q(0.5), q(0.99));
  return 0;
}
