#pragma once
// Runs each job as a child process:
//   scree-sim run WORK/spec.json --out WORK/result.json --threads M --json-progress
// reading progress JSON lines from its stdout and keeping the tail of its stderr as the error
// message. Stop = SIGTERM, then SIGKILL after the grace period. The child dies with its worker
// thread (PR_SET_PDEATHSIG), so a killed server leaves no orphan runs. The request's hard limits
// hold: the child's address space is limited (RLIMIT_AS, the child's alone), and a run past its
// wall-clock limit is stopped; either way the job fails with a message naming the limit. Run
// directories left by a killed server are removed when the executor is made.
//
// Checkpoints: a flume run writes WORK/checkpoints/job-ID.ckpt (scree-sim --checkpoint, atomic)
// as it goes; when the same job runs again (re-queued after a crash, a kill -9 or a restart) it
// resumes from that file (--resume), and the result equals the uninterrupted run's. A checkpoint
// that scree-sim refuses (another spec, another build) is removed and the run starts from t = 0.
// The file is removed once the job has ended (succeeded, failed, invalid, cancelled); a shutdown
// keeps it.
#include <filesystem>
#include <string>

#include "jobs/executor.hpp"

namespace scree::server {

struct CheckpointPolicy {
  double every_s = 0.5;    // simulated seconds between checkpoints; 0: none
  double every_min = 5.0;  // wall minutes between checkpoints
};

class LocalProcessExecutor final : public Executor {
 public:
  // nice_increment: added to each run's nice value (0: the server's priority).
  LocalProcessExecutor(std::string sim_path, std::filesystem::path work_dir, double kill_grace_s = 2.0,
                       int nice_increment = 0, CheckpointPolicy checkpoints = {});
  ExecutionOutcome run(const ExecutionRequest& request, const ProgressCallback& on_progress,
                       const StopSignal& stop) override;

 private:
  std::string sim_path_;
  std::filesystem::path work_dir_;
  double kill_grace_s_;  // s between SIGTERM and SIGKILL
  int nice_increment_;
  CheckpointPolicy checkpoints_;

  ExecutionOutcome run_once(const ExecutionRequest& request, const ProgressCallback& on_progress,
                            const StopSignal& stop, const std::filesystem::path& checkpoint, bool resume,
                            bool& checkpoint_refused);
};

// The last `max_lines` non-empty lines of a text, joined with '\n'.
std::string last_lines(const std::string& text, std::size_t max_lines);

}  // namespace scree::server
