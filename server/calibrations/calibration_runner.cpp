#include "calibrations/calibration_runner.hpp"

#include <chrono>
#include <optional>

#include "calibrate/report_json.hpp"
#include "calibrate/report_markdown.hpp"
#include "calibrations/calibration_request.hpp"
#include "calibrations/job_batch.hpp"
#include "store/experiment_store.hpp"
#include "util/time.hpp"

namespace scree::server {

namespace {

// What GET /v1/calibrations/{id} shows of a finished report.
nlohmann::json verdict_summary(const nlohmann::json& report) {
  nlohmann::json v = report.at("verdict");
  v["gap_shrank"] = report.value("gap_shrank", false);
  v["w1_reduction"] = report.value("w1_reduction", nlohmann::json());
  v["w1_before_m"] = report["gap_before"]["w1_m"].value("all", nlohmann::json());
  v["w1_after_m"] = report["gap_after"]["w1_m"].value("all", nlohmann::json());
  v["w1_band_before_m"] = report["gap_before"]["band"]["w1_m"].value("all", nlohmann::json());
  v["w1_band_after_m"] = report["gap_after"]["band"]["w1_m"].value("all", nlohmann::json());
  v["simulations"] = report["provenance"].value("simulations", nlohmann::json());
  v["seeds"] = report.value("noise", nlohmann::json::object()).value("seeds", nlohmann::json());
  return v;
}

}  // namespace

CalibrationRunner::CalibrationRunner(Store& store, WorkerPool& pool, Log& log, CalibrationRunnerOptions options)
    : store_(store), pool_(pool), log_(log), options_(options) {}

CalibrationRunner::~CalibrationRunner() { stop(); }

void CalibrationRunner::start() {
  thread_ = std::thread([this] { loop(); });
}

void CalibrationRunner::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void CalibrationRunner::notify() {
  {
    std::lock_guard lock(mutex_);
    notified_ = true;
  }
  wake_.notify_all();
}

bool CalibrationRunner::wait(double seconds) {
  std::unique_lock lock(mutex_);
  wake_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return stopping_ || notified_; });
  notified_ = false;
  return stopping_;
}

void CalibrationRunner::loop() {
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
    }
    std::optional<ClaimedCalibration> c;
    try {
      c = store_.write([](Db& db) { return claim_next_calibration(db, now_rfc3339()); });
    } catch (const DbError& e) {
      log_.info(std::string("calibrations: cannot claim one: ") + e.what());
    }
    if (c) {
      run_one(*c);
      continue;
    }
    if (wait(options_.idle_poll_s)) return;
  }
}

void CalibrationRunner::run_one(const ClaimedCalibration& c) {
  const std::string label = "calibration " + std::to_string(c.id);
  log_.info(label + " started");
  const auto started = std::chrono::steady_clock::now();
  CalibrationOutcome outcome;
  std::optional<JobBatchSimulator> batch;
  try {
    const ExperimentLookup lookup = [this](std::int64_t id) -> std::optional<nlohmann::json> {
      const auto row = store_.read([&](Db& db) { return find_experiment(db, id); });
      if (!row) return std::nullopt;
      return nlohmann::json::parse(row->document);
    };
    const nlohmann::json request = nlohmann::json::parse(c.request);
    CalibrationInputs in = calibration_inputs(request, lookup);
    batch.emplace(store_, pool_,
                  JobBatchOptions{c.id, request.value("name", label), "calibration-" + std::to_string(c.id),
                                  options_.poll_s, c.owner},
                  [this](double s) { return wait(s); });
    in.options.command =
        "POST /v1/calibrations with the request of " + label + " (GET /v1/calibrations/" + std::to_string(c.id) + ")";
    JobBatchSimulator& jobs = *batch;
    in.options.on_stage = [&jobs](const std::string& stage) { jobs.stage(stage); };
    const calibrate::BatchSimulator sim = [&jobs](const std::vector<JobSpec>& specs) { return jobs.run(specs); };
    const calibrate::CalibrationReport report =
        in.cases.empty() ? calibrate::run_calibration(in.experiment, in.base, sim, in.options, in.holdouts)
                         : calibrate::run_calibration(in.cases, sim, in.options, in.holdouts);
    jobs.stage("report");
    const nlohmann::json doc = calibrate::to_json(report);
    const calibrate::MarkdownReport md = calibrate::render_markdown(report, "report");
    outcome.status = "succeeded";
    outcome.report = doc.dump();
    outcome.verdict = verdict_summary(doc).dump();
    outcome.report_markdown = md.markdown;
    outcome.report_files = nlohmann::json(md.files).dump();
  } catch (const CalibrationStopped& e) {
    outcome.status = e.reason() == CalibrationStopped::Reason::cancelled ? "cancelled" : "queued";
  } catch (const InvalidInput& e) {
    outcome.status = "failed";
    outcome.error = std::string("invalid input: ") + e.what();
  } catch (const std::exception& e) {
    outcome.status = "failed";
    outcome.error = e.what();
  }
  // The outcome must reach the database; if it never does, the calibration stays 'running' and
  // is queued again at the next start.
  for (int attempt = 0; attempt < 5; ++attempt) {
    try {
      store_.write([&](Db& db) { complete_calibration(db, c.id, outcome, now_rfc3339()); });
      break;
    } catch (const DbError& e) {
      log_.info(label + ": outcome not stored (" + e.what() + "), retrying");
      std::this_thread::sleep_for(std::chrono::milliseconds(200 * (attempt + 1)));
    }
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const CalibrationProgress p = batch ? batch->progress() : CalibrationProgress{};
  log_.info(label + " " + outcome.status + (outcome.error ? ": " + *outcome.error : "") + " after " +
            std::to_string(wall_s) + " s; " + std::to_string(p.simulations_total) + " simulations, " +
            std::to_string(p.jobs_submitted) + " new job(s), " + std::to_string(p.cache_hits) + " from the cache");
}

}  // namespace scree::server
