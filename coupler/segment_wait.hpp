// The waiting policy of the transport: spin a little, then block in slices (segment.hpp).
#pragma once
#include <boost/date_time/posix_time/posix_time_types.hpp>
#include <boost/interprocess/exceptions.hpp>

namespace coupler {

template <class KeepWaiting>
bool wait_on(boost::interprocess::interprocess_semaphore& sem, KeepWaiting&& keep_waiting, int slice_ms) {
  // The partner often answers within microseconds (a short window, or the other core idle):
  // a spin bounded by time (20 us, whatever the speed of the machine) saves the futex round trip
  // without burning a core.
  constexpr std::int64_t kSpinNs = 20000;
  const std::int64_t spin_until = monotonic_ns() + kSpinNs;
  do {
    if (sem.try_wait()) return true;
  } while (monotonic_ns() < spin_until);
  for (;;) {
    auto until = boost::posix_time::microsec_clock::universal_time() + boost::posix_time::milliseconds(slice_ms);
    try {
      if (sem.timed_wait(until)) return true;
    } catch (const boost::interprocess::interprocess_exception&) {
      // EINTR: a signal arrived (Ctrl-C, SIGTERM); keep_waiting() decides whether to go on.
    }
    if (!keep_waiting()) return false;
  }
}

}  // namespace coupler
