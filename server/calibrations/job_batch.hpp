#pragma once
// The calibration workflow's batch simulator on the server: each spec of a batch becomes a job of
// the worker pool (so the batch runs in parallel on the pool's workers), unless a job with the same
// spec_hash (store/spec_hash.hpp: spec + seed, without name and tags) already succeeded or is
// queued or running: then that job is reused (the cache). Every job is linked to the calibration
// (calibration_jobs). The batch waits for its jobs, polling the store, and reads their deposit
// curves from the result store. It throws CalibrationStopped on cancel or shutdown, and
// std::runtime_error when one of its jobs failed; a job cancelled on its own (not with the
// calibration) is queued again, once.
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "calibrate/simulator.hpp"
#include "jobs/worker_pool.hpp"
#include "store/calibration_store.hpp"
#include "store/store.hpp"

namespace scree::server {

class CalibrationStopped : public std::runtime_error {
 public:
  enum class Reason { cancelled, shutdown };
  explicit CalibrationStopped(Reason reason)
      : std::runtime_error(reason == Reason::cancelled ? "cancelled" : "server shutting down"), reason_(reason) {}
  Reason reason() const { return reason_; }

 private:
  Reason reason_;
};

struct JobBatchOptions {
  std::int64_t calibration_id = 0;
  std::string job_name;  // name of the jobs it queues
  std::string job_tag;   // tag added to them, e.g. "calibration-3"
  double poll_s = 0.25;  // between checks of the jobs' states (s)
  Owner owner;           // of the calibration: its jobs are the same lab's work
};

class JobBatchSimulator {
 public:
  // `wait(seconds)` sleeps up to `seconds` and returns true when the server is stopping.
  JobBatchSimulator(Store& store, WorkerPool& pool, JobBatchOptions options, std::function<bool(double)> wait);

  // The workflow's BatchSimulator.
  std::vector<calibrate::DepositCurves> run(const std::vector<JobSpec>& specs);
  // The workflow's stage callback: stores the stage with the progress.
  void stage(const std::string& name);
  const CalibrationProgress& progress() const { return progress_; }

 private:
  void store_progress();
  void check_cancel();
  // The job of this simulation: an existing one with its spec_hash, else a new queued one; linked
  // to the calibration.
  std::int64_t queue_or_reuse(Db& db, const JobSpec& spec, bool& reused);

  Store& store_;
  WorkerPool& pool_;
  JobBatchOptions options_;
  std::function<bool(double)> wait_;
  CalibrationProgress progress_;
};

}  // namespace scree::server
