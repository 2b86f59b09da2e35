#pragma once
// Admission control: before a job is accepted, its cost estimate (spec/job_cost_estimate.hpp) is
// compared with the server's limits. A job over a limit is refused with 422: a problem document
// that states the estimate and the limit, with a JSON pointer to the field most responsible.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "http/message.hpp"
#include "spec/job_cost_estimate.hpp"
#include "store/job_store.hpp"

namespace scree::server {

struct AdmissionLimits {
  double max_grains = 5e6;                    // moving grains of one job
  double max_memory_bytes = 4.0 * (1 << 30);  // B of one job (options: half the machine's memory)
  double max_job_cpu_hours = 48.0;            // estimated CPU-hours of one job
  // Estimated CPU-hours of one API key's queued and running jobs together, this one included
  // (the jobs without an owner count as one key).
  double max_key_cpu_hours = 336.0;
  JobCostModel model;
};

// The estimate as resources and problem documents show it.
nlohmann::json estimate_json(const JobCostEstimate& e);
nlohmann::json estimate_json(const JobEstimate& e);
JobEstimate stored_estimate(const JobCostEstimate& e);

// The 422 when one job is over a per-job limit (every limit it exceeds is one error); nullopt
// when it is within them. `pointer_prefix` goes before the pointers (a calibration's "/base").
std::optional<Response> refuse_over_job_limits(const JobCostEstimate& e, const AdmissionLimits& limits,
                                               const std::string& pointer_prefix = "");

// The 422 when the key's jobs in flight plus this one exceed the per-key limit; nullopt when not.
std::optional<Response> refuse_over_key_limit(const JobCostEstimate& e, double key_cpu_s_in_flight,
                                              const AdmissionLimits& limits);

}  // namespace scree::server
