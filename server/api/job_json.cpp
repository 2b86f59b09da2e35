#include "api/job_json.hpp"

#include "api/admission.hpp"

namespace scree::server {

namespace {
nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }
nlohmann::json opt(const std::optional<std::string>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json job_json(const JobRow& j, bool with_spec) {
  const std::string self = "/v1/jobs/" + std::to_string(j.id);
  nlohmann::json doc = {{"id", j.id},
                        {"name", j.name},
                        {"tags", j.tags},
                        {"status", j.status},
                        {"cancel_requested", j.cancel_requested},
                        {"attempts", j.attempts},
                        {"progress",
                         {{"phase", opt(j.progress.phase)},
                          {"fraction", j.progress.fraction},
                          {"time_s", opt(j.progress.time_s)},
                          {"end_time_s", opt(j.progress.end_time_s)},
                          {"particle_steps_per_s", opt(j.progress.particle_steps_per_s)},
                          {"eta_s", opt(j.progress.eta_s)}}},
                        {"created_at", j.created_at},
                        {"updated_at", j.updated_at},
                        {"started_at", opt(j.started_at)},
                        {"finished_at", opt(j.finished_at)},
                        {"error", opt(j.error)},
                        {"owner", opt(j.owner)},
                        {"estimate", j.estimate ? estimate_json(*j.estimate) : nlohmann::json(nullptr)},
                        {"links", {{"self", self}, {"result", self + "/result"}, {"cancel", self + ":cancel"}}}};
  if (with_spec) doc["spec"] = nlohmann::json::parse(j.spec, nullptr, false);
  return doc;
}

std::string job_etag(const JobRow& j) {
  return "\"job-" + std::to_string(j.id) + "-r" + std::to_string(j.revision) + "\"";
}

}  // namespace scree::server
