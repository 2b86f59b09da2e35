#include "calibrations/job_batch.hpp"

#include <algorithm>
#include <map>

#include "calibrate/result_curves.hpp"
#include "spec/job_cost_estimate.hpp"
#include "spec/job_spec_json.hpp"
#include "store/job_store.hpp"
#include "store/result_store.hpp"
#include "store/spec_hash.hpp"
#include "util/sha256.hpp"
#include "util/time.hpp"

namespace scree::server {

namespace {

struct JobState {
  std::string status;
  std::optional<std::string> error;
};

std::map<std::int64_t, JobState> job_states(Db& db, const std::vector<std::int64_t>& ids) {
  Statement s = db.prepare("SELECT id, status, error FROM jobs WHERE id IN (SELECT value FROM json_each(?1))");
  s.bind(1, nlohmann::json(ids).dump());
  std::map<std::int64_t, JobState> out;
  while (s.step()) out[s.int64("id")] = {s.text("status"), s.opt_text("error")};
  return out;
}

}  // namespace

JobBatchSimulator::JobBatchSimulator(Store& store, WorkerPool& pool, JobBatchOptions options,
                                     std::function<bool(double)> wait)
    : store_(store), pool_(pool), options_(std::move(options)), wait_(std::move(wait)) {}

void JobBatchSimulator::store_progress() {
  store_.write([&](Db& db) { update_calibration_progress(db, options_.calibration_id, progress_, now_rfc3339()); });
}

void JobBatchSimulator::check_cancel() {
  if (store_.read([&](Db& db) { return calibration_cancel_requested(db, options_.calibration_id); }))
    throw CalibrationStopped(CalibrationStopped::Reason::cancelled);
}

void JobBatchSimulator::stage(const std::string& name) {
  progress_.stage = name;
  store_progress();
}

std::int64_t JobBatchSimulator::queue_or_reuse(Db& db, const JobSpec& spec_in, bool& reused) {
  const std::string hash = spec_hash(to_json(spec_in));
  std::int64_t id = 0;
  if (const auto cached = find_job_by_spec_hash(db, hash)) {
    id = cached->id;
    reused = true;
  } else {
    JobSpec spec = spec_in;
    spec.name = options_.job_name;
    if (std::find(spec.tags.begin(), spec.tags.end(), options_.job_tag) == spec.tags.end())
      spec.tags.push_back(options_.job_tag);
    NewJob job;
    job.spec = to_json(spec).dump();
    job.spec_sha256 = sha256_hex(job.spec);
    job.spec_hash = hash;
    job.name = spec.name;
    job.tags = spec.tags;
    for (const SpeciesSpec& s : spec.species) job.species.push_back({s.name, s.mass_kg});
    job.owner = options_.owner;
    const JobCostEstimate e = estimate_job_cost(spec);
    job.estimate = JobEstimate{e.moving_grains, e.memory_bytes, e.cpu_s};
    id = insert_job(db, job, now_rfc3339()).id;
    reused = false;
  }
  link_calibration_job(db, options_.calibration_id, id);
  return id;
}

std::vector<calibrate::DepositCurves> JobBatchSimulator::run(const std::vector<JobSpec>& specs) {
  check_cancel();
  std::vector<std::int64_t> ids(specs.size(), 0);
  std::int64_t submitted = 0, hits = 0;
  store_.write([&](Db& db) {
    // In the same transaction as the inserts: a cancel either comes first (nothing is queued) or
    // finds these jobs linked and cancels them.
    if (calibration_cancel_requested(db, options_.calibration_id))
      throw CalibrationStopped(CalibrationStopped::Reason::cancelled);
    for (std::size_t k = 0; k < specs.size(); ++k) {
      bool reused = false;
      ids[k] = queue_or_reuse(db, specs[k], reused);
      ++(reused ? hits : submitted);
    }
  });
  for (std::int64_t i = 0; i < std::min<std::int64_t>(submitted, pool_.workers()); ++i) pool_.notify();
  const std::int64_t done_before = progress_.simulations_done;
  std::vector<bool> requeued(specs.size(), false);
  progress_.simulations_total += static_cast<std::int64_t>(specs.size());
  progress_.jobs_submitted += submitted;
  progress_.cache_hits += hits;
  store_progress();

  for (;;) {
    check_cancel();
    const auto states = store_.read([&](Db& db) { return job_states(db, ids); });
    std::int64_t done = 0;
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const std::int64_t id = ids[k];
      const auto it = states.find(id);
      if (it == states.end()) throw std::runtime_error("simulation job " + std::to_string(id) + " is gone");
      const JobState& s = it->second;
      if (s.status == "succeeded") {
        ++done;
      } else if (s.status == "failed") {
        throw std::runtime_error("simulation job " + std::to_string(id) + " failed" + (s.error ? ": " + *s.error : ""));
      } else if (s.status == "cancelled") {
        check_cancel();  // cancelled with this calibration: a cancel, not a failure
        // Cancelled by itself (DELETE /v1/jobs/{id}): the simulation is queued again, once.
        if (requeued[k]) throw std::runtime_error("simulation job " + std::to_string(id) + " was cancelled twice");
        requeued[k] = true;
        bool reused = false;
        ids[k] = store_.write([&](Db& db) {
          if (calibration_cancel_requested(db, options_.calibration_id))
            throw CalibrationStopped(CalibrationStopped::Reason::cancelled);
          return queue_or_reuse(db, specs[k], reused);
        });
        if (!reused) {
          ++progress_.jobs_submitted;
          pool_.notify();
        }
      }
    }
    if (done_before + done != progress_.simulations_done) {
      progress_.simulations_done = done_before + done;
      store_progress();
    }
    if (done == static_cast<std::int64_t>(ids.size())) break;
    if (wait_(options_.poll_s)) throw CalibrationStopped(CalibrationStopped::Reason::shutdown);
  }

  std::map<std::int64_t, calibrate::DepositCurves> curves;
  store_.read([&](Db& db) {
    for (std::int64_t id : ids) {
      if (curves.contains(id)) continue;
      const auto text = find_result(db, id);
      if (!text) throw std::runtime_error("simulation job " + std::to_string(id) + " succeeded without a result");
      try {
        curves[id] = calibrate::deposit_curves_from_result(nlohmann::json::parse(*text));
      } catch (const std::exception& e) {
        throw std::runtime_error("simulation job " + std::to_string(id) + ": " + e.what());
      }
    }
  });
  std::vector<calibrate::DepositCurves> out;
  for (std::int64_t id : ids) out.push_back(curves.at(id));
  return out;
}

}  // namespace scree::server
