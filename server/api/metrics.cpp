#include "api/metrics.hpp"

#include <array>
#include <sstream>

namespace scree::server {

namespace {
constexpr std::array<double, 10> kBucketsS = {1, 2, 5, 10, 30, 60, 120, 300, 900, 3600};

std::string escape_label(const std::string& v) {
  std::string out;
  for (char c : v) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}
}  // namespace

void Metrics::count_request(const std::string& route, const std::string& method, int status) {
  std::lock_guard lock(mutex_);
  ++requests_[{route, method, status}];
}

void Metrics::job_finished(const std::string& outcome, double duration_s) {
  std::lock_guard lock(mutex_);
  Durations& d = durations_[outcome];
  ++d.count;
  d.sum_s += duration_s;
  for (double b : kBucketsS)
    if (duration_s <= b) {
      ++d.buckets[b];
      break;
    }
}

void Metrics::job_throughput(std::int64_t job_id, double particle_steps_per_s) {
  std::lock_guard lock(mutex_);
  if (particle_steps_per_s < 0)
    throughput_.erase(job_id);
  else
    throughput_[job_id] = particle_steps_per_s;
}

std::string Metrics::render(const std::map<std::string, std::int64_t>& jobs_by_state,
                            const std::map<std::string, std::int64_t>& calibrations_by_state, int workers_busy,
                            int workers) const {
  std::ostringstream o;
  o.precision(12);
  o << "# HELP scree_jobs Jobs in the database by state.\n# TYPE scree_jobs gauge\n";
  for (const auto& [state, n] : jobs_by_state) o << "scree_jobs{state=\"" << state << "\"} " << n << "\n";
  o << "# HELP scree_calibrations Calibrations (discrepancy workflow) in the database by state.\n"
    << "# TYPE scree_calibrations gauge\n";
  for (const auto& [state, n] : calibrations_by_state)
    o << "scree_calibrations{state=\"" << state << "\"} " << n << "\n";
  const auto queued = jobs_by_state.find("queued");
  o << "# HELP scree_queue_length Jobs waiting for a worker.\n# TYPE scree_queue_length gauge\n"
    << "scree_queue_length " << (queued == jobs_by_state.end() ? 0 : queued->second) << "\n";
  o << "# HELP scree_workers Worker slots.\n# TYPE scree_workers gauge\nscree_workers " << workers << "\n";
  o << "# HELP scree_workers_busy Workers running a job.\n# TYPE scree_workers_busy gauge\nscree_workers_busy "
    << workers_busy << "\n";
  std::lock_guard lock(mutex_);
  double total = 0;
  for (const auto& [id, v] : throughput_) total += v;
  o << "# HELP scree_particle_steps_per_second Particle-steps per wall second summed over running jobs.\n"
    << "# TYPE scree_particle_steps_per_second gauge\nscree_particle_steps_per_second " << total << "\n";
  o << "# HELP scree_job_duration_seconds Wall time of finished runs by outcome.\n"
    << "# TYPE scree_job_duration_seconds histogram\n";
  for (const auto& [outcome, d] : durations_) {
    std::uint64_t cumulative = 0;
    for (double b : kBucketsS) {
      const auto it = d.buckets.find(b);
      if (it != d.buckets.end()) cumulative += it->second;
      o << "scree_job_duration_seconds_bucket{outcome=\"" << outcome << "\",le=\"" << b << "\"} " << cumulative << "\n";
    }
    o << "scree_job_duration_seconds_bucket{outcome=\"" << outcome << "\",le=\"+Inf\"} " << d.count << "\n";
    o << "scree_job_duration_seconds_sum{outcome=\"" << outcome << "\"} " << d.sum_s << "\n";
    o << "scree_job_duration_seconds_count{outcome=\"" << outcome << "\"} " << d.count << "\n";
  }
  o << "# HELP scree_http_requests_total HTTP requests by route, method and status code.\n"
    << "# TYPE scree_http_requests_total counter\n";
  for (const auto& [key, n] : requests_) {
    const auto& [route, method, status] = key;
    o << "scree_http_requests_total{route=\"" << escape_label(route) << "\",method=\"" << method << "\",code=\""
      << status << "\"} " << n << "\n";
  }
  return o.str();
}

}  // namespace scree::server
