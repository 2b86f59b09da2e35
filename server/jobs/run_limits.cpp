#include "jobs/run_limits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "spec/job_spec_json.hpp"

namespace scree::server {

RunLimits run_limits_for(const std::string& spec_json, int threads, const RunLimitOptions& o) {
  const ParseResult parsed = parse_job_spec_text(spec_json);
  if (!parsed.spec) return {};
  const JobCostEstimate e = estimate_job_cost(*parsed.spec, o.model);
  RunLimits l;
  l.estimated_memory_bytes = e.memory_bytes;
  l.estimated_cpu_s = e.cpu_s;
  const double bytes = std::max(o.memory_floor_bytes, o.memory_factor * e.memory_bytes);
  const double max_bytes = static_cast<double>(std::numeric_limits<std::uint64_t>::max() / 2);
  if (bytes > 0.0 && kAddressSpaceLimitUsable)
    l.address_space_bytes = static_cast<std::uint64_t>(std::min(bytes, max_bytes));
  const double wall_s = o.wall_floor_s + o.wall_factor * e.cpu_s / std::max(threads, 1);
  if (std::isfinite(wall_s) && wall_s > 0.0) l.wall_s = wall_s;
  return l;
}

}  // namespace scree::server
