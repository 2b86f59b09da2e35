#include "api/admission.hpp"

#include "core/number_text.hpp"
#include "http/problem.hpp"

namespace scree::server {

namespace {

std::string g3(double v) { return number_text(v, 3); }

nlohmann::json limits_json(const AdmissionLimits& l) {
  return {{"max_grains", l.max_grains},
          {"max_memory_bytes", l.max_memory_bytes},
          {"max_job_cpu_hours", l.max_job_cpu_hours},
          {"max_key_cpu_hours", l.max_key_cpu_hours},
          {"particle_steps_per_cpu_s", l.model.particle_steps_per_cpu_s}};
}

Response refusal(const std::string& detail, const FieldErrors& errors, const JobCostEstimate& e,
                 const AdmissionLimits& l) {
  return validation_problem(detail, errors, {{"estimate", estimate_json(e)}, {"limits", limits_json(l)}});
}

}  // namespace

nlohmann::json estimate_json(const JobCostEstimate& e) {
  return {{"moving_grains", e.moving_grains},   {"fixed_spheres", e.fixed_spheres},
          {"time_step_s", e.time_step_s},       {"steps", e.steps},
          {"particle_steps", e.particle_steps}, {"memory_bytes", e.memory_bytes},
          {"cpu_hours", e.cpu_hours()}};
}

nlohmann::json estimate_json(const JobEstimate& e) {
  return {{"moving_grains", e.moving_grains}, {"memory_bytes", e.memory_bytes}, {"cpu_hours", e.cpu_s / 3600.0}};
}

JobEstimate stored_estimate(const JobCostEstimate& e) { return {e.moving_grains, e.memory_bytes, e.cpu_s}; }

std::optional<Response> refuse_over_job_limits(const JobCostEstimate& e, const AdmissionLimits& l,
                                               const std::string& prefix) {
  FieldErrors errors;
  if (!(e.moving_grains <= l.max_grains))
    errors.push_back({prefix + e.grains_pointer, "the job would have about " + g3(e.moving_grains) +
                                                     " moving grains; this server takes at most " + g3(l.max_grains)});
  if (!(e.memory_bytes <= l.max_memory_bytes))
    errors.push_back({prefix + e.memory_pointer, "the job would need about " + g3(e.memory_bytes / (1 << 20)) +
                                                     " MiB of memory; this server allows " +
                                                     g3(l.max_memory_bytes / (1 << 20)) + " MiB per job"});
  if (!(e.cpu_hours() <= l.max_job_cpu_hours))
    errors.push_back({prefix + e.cpu_pointer, "the job would take about " + g3(e.cpu_hours()) + " CPU-hours (" +
                                                  g3(e.particle_steps) + " particle-steps); this server allows " +
                                                  g3(l.max_job_cpu_hours) + " CPU-hours per job"});
  if (errors.empty()) return std::nullopt;
  return refusal("the job is over this server's limits", errors, e, l);
}

std::optional<Response> refuse_over_key_limit(const JobCostEstimate& e, double key_cpu_s_in_flight,
                                              const AdmissionLimits& l) {
  const double total_hours = (key_cpu_s_in_flight + e.cpu_s) / 3600.0;
  if (total_hours <= l.max_key_cpu_hours) return std::nullopt;
  return refusal("this API key's queued and running jobs are at its limit",
                 {{e.cpu_pointer, "the key's queued and running jobs would take about " + g3(total_hours) +
                                      " CPU-hours with this one (" + g3(e.cpu_hours()) + "); this server allows " +
                                      g3(l.max_key_cpu_hours) + " per key: wait for some to finish, or cancel some"}},
                 e, l);
}

}  // namespace scree::server
