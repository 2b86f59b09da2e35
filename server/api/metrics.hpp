#pragma once
// In-process counters for GET /metrics (Prometheus text exposition format 0.0.4). Gauges that
// live in the database (jobs by state, queue length) are read at scrape time by the caller.
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <tuple>

namespace scree::server {

class Metrics {
 public:
  void count_request(const std::string& route, const std::string& method, int status);
  // A job left the running state: outcome is its new status, duration_s its wall time (s).
  void job_finished(const std::string& outcome, double duration_s);
  // The latest throughput of a running job (particle-steps per wall second); erase with < 0.
  void job_throughput(std::int64_t job_id, double particle_steps_per_s);

  // The exposition text; jobs_by_state and calibrations_by_state from the database.
  std::string render(const std::map<std::string, std::int64_t>& jobs_by_state,
                     const std::map<std::string, std::int64_t>& calibrations_by_state, int workers_busy,
                     int workers) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::tuple<std::string, std::string, int>, std::uint64_t> requests_;
  struct Durations {
    std::uint64_t count = 0;
    double sum_s = 0.0;
    std::map<double, std::uint64_t> buckets;  // upper bound (s) -> count (non-cumulative)
  };
  std::map<std::string, Durations> durations_;
  std::map<std::int64_t, double> throughput_;
};

}  // namespace scree::server
