#pragma once
// The clocks the benchmarks read: wall time, and the CPU time of this process or thread (the
// machines are shared: a CPU time does not count other programs' turns).
#include <time.h>

namespace fe2dem::bench
{
  /// Seconds on `clock`: CLOCK_MONOTONIC (wall), CLOCK_PROCESS_CPUTIME_ID, CLOCK_THREAD_CPUTIME_ID.
  inline double seconds(clockid_t clock = CLOCK_MONOTONIC)
  {
    timespec t;
    clock_gettime(clock, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
  }
} // namespace fe2dem::bench
