#pragma once
// The calibration runner: one thread, off the HTTP threads and the workers, that takes the oldest
// queued calibration, runs the discrepancy workflow (calibrate::run_calibration) with a
// JobBatchSimulator (its simulations are jobs of the worker pool, cached by spec_hash), and stores
// the JSON and Markdown reports. Cancel reaches it through the database (cancel_requested); on
// shutdown the running calibration goes back to the queue and runs again after the next start,
// reusing every simulation that finished.
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>

#include "jobs/worker_pool.hpp"
#include "store/calibration_store.hpp"
#include "store/store.hpp"
#include "util/log.hpp"

namespace scree::server {

struct CalibrationRunnerOptions {
  double poll_s = 0.25;      // between checks of a batch's jobs (s)
  double idle_poll_s = 1.0;  // between queue checks when nothing notifies (s)
};

class CalibrationRunner {
 public:
  CalibrationRunner(Store& store, WorkerPool& pool, Log& log, CalibrationRunnerOptions options = {});
  ~CalibrationRunner();
  CalibrationRunner(const CalibrationRunner&) = delete;
  CalibrationRunner& operator=(const CalibrationRunner&) = delete;

  void start();
  // Stops waiting (the running calibration goes back to the queue) and joins.
  void stop();
  // A calibration was queued or cancelled.
  void notify();

 private:
  void loop();
  void run_one(const ClaimedCalibration& c);
  // Sleeps up to `seconds` or until notified; true when stopping.
  bool wait(double seconds);

  Store& store_;
  WorkerPool& pool_;
  Log& log_;
  CalibrationRunnerOptions options_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool notified_ = false;
  std::thread thread_;
};

}  // namespace scree::server
