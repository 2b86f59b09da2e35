#pragma once
// The hard limits each run gets from its cost estimate (spec/job_cost_estimate.hpp), so that a
// run that outgrows its estimate fails with a clear message instead of exhausting the machine:
//   address space  max(memory_floor_bytes, memory_factor x estimated memory)   (RLIMIT_AS)
//   wall clock     wall_floor_s + wall_factor x estimated CPU-seconds / threads
// The factors are generous: the estimate is an order of magnitude, not a promise.
#include <cstdint>
#include <string>

#include "spec/job_cost_estimate.hpp"

namespace scree::server {

struct RunLimitOptions {
  double memory_factor = 4.0;                      // x estimated memory
  double memory_floor_bytes = 1024.0 * (1 << 20);  // B; threads, libraries and arenas need room
  double wall_factor = 10.0;                       // x estimated CPU-seconds / threads
  double wall_floor_s = 600.0;                     // s
  JobCostModel model;
};

// ThreadSanitizer and AddressSanitizer reserve terabytes of virtual address space at start-up: a
// sanitizer build's scree-sim dies at once (SIGSEGV) under any address-space limit. Such a build
// (deploy/sanitize.sh) runs without that limit; the wall-clock limit stays.
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSpaceLimitUsable = false;
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer) || __has_feature(address_sanitizer)
inline constexpr bool kAddressSpaceLimitUsable = false;
#else
inline constexpr bool kAddressSpaceLimitUsable = true;
#endif
#else
inline constexpr bool kAddressSpaceLimitUsable = true;
#endif

struct RunLimits {
  std::uint64_t address_space_bytes = 0;  // 0: none
  double wall_s = 0.0;                    // 0: none
  double estimated_memory_bytes = 0.0;    // what they were derived from, for the messages
  double estimated_cpu_s = 0.0;
};

// The limits of a run of `spec_json` on `threads` threads; none when the spec cannot be read
// (the run then fails on its own with the engine's message).
RunLimits run_limits_for(const std::string& spec_json, int threads, const RunLimitOptions& options);

}  // namespace scree::server
