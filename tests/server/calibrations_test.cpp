// POST /v1/calibrations end to end on a reduced DEM flume (real scree-server, real scree-sim):
// the workflow's simulations are jobs of the worker pool, cached by spec + seed; cancel; kill -9
// in the middle and a restart. Labelled slow (each test runs up to a dozen short DEM jobs).
#include <gtest/gtest.h>

#include <iostream>
#include <set>

#include "calibration_fixture.hpp"
#include "server_harness.hpp"

namespace scree::server::test {
namespace {

const std::vector<std::string> kFinal = {"succeeded", "failed", "cancelled"};
const std::set<std::string> kVerdicts = {"named", "ambiguous", "unexplained", "no_discrepancy", "calibration_drift"};

nlohmann::json jobs_of(int port, long long calibration) {
  return http(port, "GET", "/v1/calibrations/" + std::to_string(calibration) + "/jobs").json()["items"];
}

long long job_count(int port) {
  long long n = 0;
  std::string cursor;
  for (;;) {
    const nlohmann::json page = http(port, "GET", "/v1/jobs?limit=500" + cursor).json();
    n += static_cast<long long>(page["items"].size());
    if (!page["next_cursor"].is_string()) return n;
    cursor = "&cursor=" + page["next_cursor"].get<std::string>();
  }
}

TEST(CalibrationsApi, EndToEndThenAnIdenticalSecondCalibrationRunsNothingNew) {
  TempDir dir;
  ServerProcess server{{dir.path() / "cal.db", 2}};
  const int port = server.port();
  const long long experiment = measured_experiment(port);
  const long long jobs_before = job_count(port);  // the truth run

  // A held-out mixture (here the same data again: the plumbing, not the statistics).
  nlohmann::json request = small_request(experiment);
  request["holdouts"] = {{{"experiment_id", experiment}, {"base", reduced_flume_spec()}}};
  const auto started = std::chrono::steady_clock::now();
  const HttpReply submitted = post_json(port, "/v1/calibrations", request);
  ASSERT_EQ(submitted.status, 202) << submitted.body;
  const long long id = submitted.json()["id"].get<long long>();
  EXPECT_EQ(submitted.header("location"), "/v1/calibrations/" + std::to_string(id));
  EXPECT_EQ(submitted.json()["status"], "queued");
  const nlohmann::json done = wait_for_calibration(port, id, kFinal);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  ASSERT_EQ(done["status"], "succeeded") << done.dump();
  std::cout << "calibration " << id << ": " << done["progress"].dump() << ", verdict " << done["verdict"].dump() << ", "
            << wall_s << " s wall\n";

  // The resource: progress complete, a verdict summary; the jobs are the simulations.
  const nlohmann::json& p = done["progress"];
  EXPECT_EQ(p["stage"], "done");
  EXPECT_GT(p["simulations_total"].get<long long>(), 0);
  EXPECT_EQ(p["simulations_done"], p["simulations_total"]);
  EXPECT_EQ(p["jobs_submitted"].get<long long>() + p["cache_hits"].get<long long>(),
            p["simulations_total"].get<long long>());
  ASSERT_TRUE(done["verdict"].is_object());
  EXPECT_TRUE(kVerdicts.contains(done["verdict"]["kind"].get<std::string>())) << done["verdict"].dump();
  // Operators see it in /metrics.
  const std::string metrics = http(port, "GET", "/metrics").body;
  EXPECT_NE(metrics.find("scree_calibrations{state=\"succeeded\"} 1"), std::string::npos) << metrics;

  // The report: schema keys scripts rely on; its simulation count is the number of linked jobs.
  const HttpReply report = http(port, "GET", "/v1/calibrations/" + std::to_string(id) + "/report");
  ASSERT_EQ(report.status, 200);
  const nlohmann::json r = report.json();
  EXPECT_EQ(r["verdict"]["kind"], done["verdict"]["kind"]);
  ASSERT_EQ(r["holdouts"].size(), 1u);
  EXPECT_TRUE(r["holdouts"][0]["gap_before"]["w1_m"].contains("all")) << r["holdouts"].dump();
  for (const char* gap : {"gap_before", "gap_after"}) {
    EXPECT_TRUE(r[gap]["w1_m"].contains("all")) << r[gap].dump();
    EXPECT_TRUE(r[gap]["rmse_percent"].contains("grains")) << r[gap].dump();
    EXPECT_TRUE(r[gap].contains("runout_error_m"));
  }
  const nlohmann::json jobs = jobs_of(port, id);
  EXPECT_EQ(static_cast<long long>(jobs.size()), r["provenance"]["simulations"].get<long long>());
  EXPECT_EQ(static_cast<long long>(jobs.size()), p["simulations_total"].get<long long>());
  for (const auto& j : jobs) EXPECT_EQ(j["status"], "succeeded") << j.dump();
  EXPECT_EQ(job_count(port), jobs_before + p["jobs_submitted"].get<long long>());
  // The seeds vary across a point's runs: the jobs are distinct simulations.
  std::set<long long> ids;
  for (const auto& j : jobs) ids.insert(j["id"].get<long long>());
  EXPECT_EQ(ids.size(), jobs.size());

  // The Markdown report and its figures.
  const HttpReply md = http(port, "GET", "/v1/calibrations/" + std::to_string(id) + "/report.md");
  ASSERT_EQ(md.status, 200);
  EXPECT_NE(md.header("content-type").find("text/markdown"), std::string::npos);
  EXPECT_NE(md.body.find("report-curves.svg"), std::string::npos);
  const HttpReply svg = http(port, "GET", "/v1/calibrations/" + std::to_string(id) + "/report-curves.svg");
  ASSERT_EQ(svg.status, 200);
  EXPECT_EQ(svg.header("content-type"), "image/svg+xml");
  EXPECT_NE(svg.body.find("<svg"), std::string::npos);

  // Listing and a finished calibration's cancel.
  const nlohmann::json list = http(port, "GET", "/v1/calibrations?status=succeeded").json();
  ASSERT_EQ(list["items"].size(), 1u);
  EXPECT_EQ(list["items"][0]["id"], id);
  EXPECT_EQ(http(port, "POST", "/v1/calibrations/" + std::to_string(id) + ":cancel").status, 409);

  // The same calibration again: every simulation comes from the cache, the verdict is the same.
  const long long jobs_after_first = job_count(port);
  const long long second = post_json(port, "/v1/calibrations", request).json()["id"].get<long long>();
  const nlohmann::json again = wait_for_calibration(port, second, kFinal);
  ASSERT_EQ(again["status"], "succeeded") << again.dump();
  EXPECT_EQ(again["progress"]["jobs_submitted"], 0);
  EXPECT_EQ(again["progress"]["cache_hits"], p["simulations_total"]);
  EXPECT_EQ(job_count(port), jobs_after_first);
  const nlohmann::json r2 = http(port, "GET", "/v1/calibrations/" + std::to_string(second) + "/report").json();
  EXPECT_EQ(r2["verdict"], r["verdict"]);
  EXPECT_EQ(r2["gap_after"], r["gap_after"]);
  std::cout << "second calibration " << second << ": " << again["progress"].dump() << "\n";
}

// A joint fit (docs/calibration.md, "Joint fits"): two experiments share every candidate; each
// case's simulations are jobs of their own (case k runs seed s as s + k * 1000000007), and the
// report labels the cases by their experiment ids.
TEST(CalibrationsApi, AJointFitOverTwoExperimentsRunsBothCasesAsJobs) {
  TempDir dir;
  ServerProcess server{{dir.path() / "joint.db", 2}};
  const int port = server.port();
  const long long first = measured_experiment(port);
  const long long second = measured_experiment(port);
  nlohmann::json request = small_request(first);
  request["joint"] = {{{"experiment_id", second}, {"base", reduced_flume_spec()}}};
  const HttpReply submitted = post_json(port, "/v1/calibrations", request);
  ASSERT_EQ(submitted.status, 202) << submitted.body;
  const long long id = submitted.json()["id"].get<long long>();
  const nlohmann::json done = wait_for_calibration(port, id, kFinal);
  ASSERT_EQ(done["status"], "succeeded") << done.dump();
  EXPECT_EQ(done["experiment_id"], first);

  const nlohmann::json r = http(port, "GET", "/v1/calibrations/" + std::to_string(id) + "/report").json();
  ASSERT_EQ(r["provenance"]["cases"].size(), 2u) << r["provenance"].dump();
  EXPECT_EQ(r["provenance"]["cases"][0]["label"], "experiment-" + std::to_string(first));
  EXPECT_EQ(r["provenance"]["cases"][1]["label"], "experiment-" + std::to_string(second));
  EXPECT_TRUE(kVerdicts.contains(r["verdict"]["kind"].get<std::string>())) << r["verdict"].dump();
  // Both cases' runs are jobs: every seed of the first case has its partner in the second.
  std::set<long long> seeds;
  for (const auto& j : jobs_of(port, id)) {
    ASSERT_EQ(j["status"], "succeeded") << j.dump();
    const nlohmann::json job = http(port, "GET", "/v1/jobs/" + std::to_string(j["id"].get<long long>())).json();
    seeds.insert(job["spec"]["run"]["seed"].get<long long>());
  }
  std::size_t paired = 0;
  for (long long s : seeds) paired += s < 1000000007 && seeds.contains(s + 1000000007);
  EXPECT_GT(paired, 0u);
  EXPECT_EQ(2 * paired, seeds.size());
}

TEST(CalibrationsApi, CancelStopsTheCalibrationAndItsJobs) {
  TempDir dir;
  ServerProcess server{{dir.path() / "cancel.db", 1}};
  const int port = server.port();
  const long long experiment = measured_experiment(port);
  // Longer runs, so that the cancel lands while jobs run.
  const long long id =
      post_json(port, "/v1/calibrations", small_request(experiment, 3.0)).json()["id"].get<long long>();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  nlohmann::json running;
  do {
    running = http(port, "GET", "/v1/calibrations/" + std::to_string(id)).json();
    if (running["progress"]["simulations_total"].get<long long>() > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  } while (std::chrono::steady_clock::now() < deadline);
  ASSERT_EQ(running["status"], "running") << running.dump();
  const HttpReply cancel = http(port, "POST", "/v1/calibrations/" + std::to_string(id) + ":cancel");
  ASSERT_TRUE(cancel.status == 200 || cancel.status == 202) << cancel.body;
  const nlohmann::json c = wait_for_calibration(port, id, kFinal, 60.0);
  EXPECT_EQ(c["status"], "cancelled") << c.dump();
  EXPECT_TRUE(c["error"].is_null());
  EXPECT_EQ(http(port, "GET", "/v1/calibrations/" + std::to_string(id) + "/report").status, 409);
  // Its jobs end: none queued or running (a job that finished before the cancel stays succeeded).
  const nlohmann::json jobs = jobs_of(port, id);
  ASSERT_FALSE(jobs.empty());
  std::size_t cancelled = 0;
  for (const auto& j : jobs) {
    const nlohmann::json final_job = wait_for_status(port, j["id"].get<long long>(), kFinal, 60.0);
    EXPECT_TRUE(final_job["status"] == "cancelled" || final_job["status"] == "succeeded") << final_job.dump();
    cancelled += final_job["status"] == "cancelled";
  }
  EXPECT_GT(cancelled, 0u);
  EXPECT_EQ(http(port, "DELETE", "/v1/calibrations/" + std::to_string(id)).status, 409);
}

TEST(CalibrationsApi, AJobCancelledOnItsOwnIsQueuedAgainAndTheCalibrationFinishes) {
  TempDir dir;
  ServerProcess server{{dir.path() / "job-cancel.db", 1}};
  const int port = server.port();
  const long long experiment = measured_experiment(port);
  const long long id = post_json(port, "/v1/calibrations", small_request(experiment)).json()["id"].get<long long>();
  // With one worker the baseline's second job waits in the queue: cancel it through the jobs API.
  long long victim = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (victim == 0 && std::chrono::steady_clock::now() < deadline) {
    for (const auto& j : jobs_of(port, id))
      if (j["status"] == "queued") victim = j["id"].get<long long>();
    if (victim == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_GT(victim, 0);
  const HttpReply cancel = http(port, "DELETE", "/v1/jobs/" + std::to_string(victim));
  ASSERT_TRUE(cancel.status == 200 || cancel.status == 202) << cancel.body;
  const nlohmann::json c = wait_for_calibration(port, id, kFinal);
  ASSERT_EQ(c["status"], "succeeded") << c.dump();
  // The cancelled simulation ran again as a new job: one job more than simulations.
  EXPECT_EQ(c["progress"]["jobs_submitted"].get<long long>(), c["progress"]["simulations_total"].get<long long>() + 1);
  EXPECT_EQ(wait_for_status(port, victim, kFinal)["status"], "cancelled");
}

TEST(CalibrationsApi, KilledServerRequeuesTheCalibrationAndReusesFinishedSimulations) {
  TempDir dir;
  const auto db = dir.path() / "restart.db";
  long long id = 0, experiment = 0;
  std::map<long long, std::string> finished_before;  // job id -> finished_at
  {
    ServerProcess server{{db, 2}};
    experiment = measured_experiment(server.port());
    id = post_json(server.port(), "/v1/calibrations", small_request(experiment)).json()["id"].get<long long>();
    // Kill it once the baseline has finished and later simulations were queued.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
    nlohmann::json c;
    do {
      c = http(server.port(), "GET", "/v1/calibrations/" + std::to_string(id)).json();
      if (c["progress"]["simulations_done"].get<long long>() >= 2 &&
          c["progress"]["simulations_total"].get<long long>() > c["progress"]["simulations_done"].get<long long>())
        break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    } while (c["status"] == "queued" || c["status"] == "running");
    ASSERT_EQ(c["status"], "running") << c.dump();
    ASSERT_LT(std::chrono::steady_clock::now(), deadline);
    for (const auto& j : jobs_of(server.port(), id))
      if (j["status"] == "succeeded") finished_before[j["id"].get<long long>()] = j["finished_at"].get<std::string>();
    server.kill9();
  }
  ASSERT_GE(finished_before.size(), 2u);
  ServerProcess server{{db, 2}};
  const nlohmann::json c = wait_for_calibration(server.port(), id, kFinal);
  ASSERT_EQ(c["status"], "succeeded") << c.dump();
  EXPECT_EQ(c["attempts"], 2);
  EXPECT_GE(c["progress"]["cache_hits"].get<long long>(), static_cast<long long>(finished_before.size()));
  // Accepted work is not lost or redone: the jobs that had finished were reused as they were, and
  // each simulation of the report ran as exactly one job.
  const nlohmann::json jobs = jobs_of(server.port(), id);
  for (const auto& j : jobs) {
    const long long job = j["id"].get<long long>();
    if (finished_before.contains(job)) {
      EXPECT_EQ(j["finished_at"], finished_before[job]) << j.dump();
      EXPECT_EQ(j["attempts"], 1) << j.dump();
    }
    EXPECT_EQ(j["status"], "succeeded") << j.dump();
  }
  const nlohmann::json r = http(server.port(), "GET", "/v1/calibrations/" + std::to_string(id) + "/report").json();
  EXPECT_EQ(static_cast<long long>(jobs.size()), r["provenance"]["simulations"].get<long long>());
  std::cout << "after restart: " << c["progress"].dump() << ", " << finished_before.size()
            << " simulation(s) had finished before the kill\n";
}

}  // namespace
}  // namespace scree::server::test
