#pragma once
// Shared pieces of the calibration API tests: a reduced DEM flume that runs in about a second
// (a few hundred grains, as in tests/calibrate/dem_end_to_end_test.cpp), "measured" data made by
// running it through the server with grain-grain rolling resistance switched on, and polling.
#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "server_harness.hpp"
#include "support/reduced_flume.hpp"

namespace scree::server::test {

// The baseline of the calibration: rolling resistance off (tests/support); its `end_time_s` makes
// it longer for the cancel and restart tests.
using ::scree::test::reduced_flume_spec;

inline nlohmann::json wait_for_calibration(int port, long long id, const std::vector<std::string>& statuses,
                                           double timeout_s = 600.0) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  nlohmann::json c;
  for (;;) {
    const HttpReply r = http(port, "GET", "/v1/calibrations/" + std::to_string(id));
    if (r.status == 200) {
      c = r.json();
      for (const auto& s : statuses)
        if (c["status"] == s) return c;
    }
    if (std::chrono::steady_clock::now() > deadline) return c;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

// Runs the reduced flume with rolling resistance mu_r = 0.3 (seed 777) as a job and stores its
// deposit, on 5 cm bins, as an experiment; returns the experiment id.
inline long long measured_experiment(int port) {
  nlohmann::json truth = reduced_flume_spec();
  truth["name"] = "hidden-rolling-resistance";
  truth["contact"]["rolling_model"] = "epsd2";
  truth["contact"]["flow_flow"]["rolling_friction"] = 0.3;
  truth["run"]["seed"] = 777;
  const long long job = post_json(port, "/v1/jobs", truth).json()["id"].get<long long>();
  const nlohmann::json done = wait_for_status(port, job, {"succeeded", "failed", "cancelled"}, 300.0);
  if (done["status"] != "succeeded") throw std::runtime_error("truth run: " + done.dump());
  const nlohmann::json result = http(port, "GET", "/v1/jobs/" + std::to_string(job) + "/result").json();
  const nlohmann::json& deposit = result["deposit"];
  nlohmann::json x = nlohmann::json::array(), all = nlohmann::json::array(), grains = nlohmann::json::array();
  const auto& edges = deposit["bin_edges_m"];
  for (std::size_t i = 2; i < edges.size(); i += 2) {  // right edges, every second bin: 5 cm bins
    x.push_back(edges[i]);
    all.push_back(std::clamp(deposit["cumulative_percent"]["all"][i - 1].get<double>(), 0.0, 100.0));
    grains.push_back(std::clamp(deposit["cumulative_percent"]["grains"][i - 1].get<double>(), 0.0, 100.0));
  }
  const nlohmann::json base = reduced_flume_spec();
  const nlohmann::json experiment = {
      {"name", "reduced flume, hidden rolling resistance"},
      {"lab", "test"},
      {"date", "2026-12-15"},
      {"flume", base["flume"]},
      {"species", base["species"]},
      {"deposit", {{"x_m", x}, {"cumulative_percent", {{"all", all}, {"grains", grains}}}}},
      {"runout_m", result["runout"]["front_x_m"]}};
  const HttpReply r = post_json(port, "/v1/experiments", experiment);
  if (r.status != 201) throw std::runtime_error("experiment: " + r.body);
  return r.json()["id"].get<long long>();
}

// A small calibration request: one candidate, two seeds, a two-level design.
inline nlohmann::json small_request(long long experiment_id, double end_time_s = 1.2) {
  return {{"experiment_id", experiment_id},
          {"base", reduced_flume_spec(end_time_s)},
          {"candidates", {"rolling_resistance"}},
          {"seeds", 2},
          {"probe_multiples", {3.0}},
          {"design_levels", 2},
          {"existing_levels", 1},
          {"default_noise", {{"quantile_m", 0.01}, {"runout_m", 0.02}}}};
}

}  // namespace scree::server::test
