#include "commands/job_wait.hpp"

#include <cstdio>

#include "commands/follow.hpp"
#include "errors.hpp"
#include "output.hpp"

namespace scree::client {

namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string duration_text(double s) {
  if (s < 60.0) return fixed(s, 0) + " s";
  if (s < 3600.0) return fixed(s / 60.0, 1) + " min";
  return fixed(s / 3600.0, 1) + " h";
}

void print_summary(const Context& ctx, const HttpClient& client, const nlohmann::json& job) {
  const std::string id = std::to_string(job.value("id", 0LL));
  const std::string status = job.value("status", std::string());
  nlohmann::json runout = nullptr;
  if (status == "succeeded") {
    const nlohmann::json result = client.get_json("/v1/jobs/" + id + "/result");
    runout = result.value("runout", nlohmann::json());
  }
  if (ctx.json) {
    print_json(ctx.out, {{"job", job}, {"runout", runout}});
    return;
  }
  if (status != "succeeded") {
    ctx.out << "job " << id << " " << status;
    if (job.contains("error") && job["error"].is_string()) ctx.out << ": " << job["error"].get<std::string>();
    ctx.out << "\n";
    return;
  }
  ctx.out << "job " << id << " succeeded; runout:\n";
  print_pairs(ctx.out, {{"front_x_m", cell_at(runout, "front_x_m")},
                        {"x95_m", cell_at(runout, "x95_m")},
                        {"x99_m", cell_at(runout, "x99_m")},
                        {"isolated_grains", cell_at(runout, "isolated_grains")},
                        {"isolated_mass_kg", cell_at(runout, "isolated_mass_kg")}});
}

}  // namespace

// Built by appending pieces ("literal" + std::string temporaries trip GCC 12's -Wrestrict).
std::string progress_text(const nlohmann::json& job) {
  const nlohmann::json p = job.value("progress", nlohmann::json::object());
  const auto number = [&p](const char* key) { return p.contains(key) && p[key].is_number(); };
  const std::string status = job.value("status", std::string("?"));
  const bool running = status == "running";  // phase, speed and ETA only mean something then
  std::string out = status;
  if (running && p.contains("phase") && p["phase"].is_string()) {
    out += " (";
    out += p["phase"].get<std::string>();
    out += ')';
  }
  if (number("time_s")) {
    out += "  t = ";
    out += fixed(p["time_s"].get<double>(), 3);
    if (number("end_time_s")) {
      out += '/';
      out += fixed(p["end_time_s"].get<double>(), 3);
    }
    out += " s";
  }
  out += "  ";
  out += fixed(100.0 * p.value("fraction", 0.0), 1);
  out += " %";
  if (running && number("particle_steps_per_s")) {
    out += "  ";
    out += cell(p["particle_steps_per_s"], 3);
    out += " particle-steps/s";
  }
  if (running && number("eta_s")) {
    out += "  ETA ";
    out += duration_text(p["eta_s"].get<double>());
  }
  return out;
}

int wait_and_report(const Context& ctx, const std::string& id, const WaitOptions& options) {
  const HttpClient client = ctx.client();
  const FollowedWork work{
      "job",
      id,
      "/v1/jobs/" + id,
      "scree wait " + id + ", scree cancel " + id,
      progress_text,
      [](const nlohmann::json& job) { return job.value("progress", nlohmann::json::object()).value("fraction", 0.0); }};
  const std::optional<nlohmann::json> job = follow_until_final(ctx, client, work, options);
  if (!job) return 130;
  print_summary(ctx, client, *job);
  return job->value("status", std::string()) == "succeeded" ? exit_ok : exit_job_failed;
}

}  // namespace scree::client
