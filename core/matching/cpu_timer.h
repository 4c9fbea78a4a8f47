#pragma once
// Stage timings of the matchers are CPU seconds of the calling thread (CLOCK_THREAD_CPUTIME_ID),
// summed over pairs: they measure the work of each method independently of how many threads
// ran and of other processes competing for the cores. Wall-clock totals are reported separately.

#include <time.h>

namespace aerotri::matching {

inline double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace aerotri::matching
