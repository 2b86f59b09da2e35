// What the engine benchmarks share: wall and CPU clocks, and the --threads list.
#pragma once

#include <chrono>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

namespace scree::bench {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// CPU time of the whole process, all threads (s): on a shared machine a one-thread run's CPU time
// is a steadier figure than its wall time.
inline double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// "1,2,4" -> {1, 2, 4}.
inline std::vector<int> parse_thread_counts(const std::string& list) {
  std::vector<int> threads;
  std::stringstream ss(list);
  for (std::string t; std::getline(ss, t, ',');) threads.push_back(std::stoi(t));
  return threads;
}

}  // namespace scree::bench
