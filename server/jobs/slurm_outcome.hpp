#pragma once
// How a Slurm job's end maps onto Scree's outcome, as a pure function of what the executor saw:
// the Slurm state (scontrol/sacct) and the files the batch script left in the job's directory.
//
//   Slurm state            Scree                  error kept in the job
//   PENDING, RUNNING, ...  running (still waits)  -
//   COMPLETED              succeeded              -
//   FAILED                 failed (invalid when scree-sim exited 2)  scree-sim's stderr tail
//   CANCELLED              cancelled              "cancelled outside Scree" unless Scree asked
//   TIMEOUT                failed                 ran past its time limit
//   OUT_OF_MEMORY          failed                 ran out of memory
//   NODE_FAIL              failed                 the node failed (the executor first submits it again)
//   PREEMPTED              failed                 preempted by another job (submitted again first)
//   BOOT_FAIL, DEADLINE    failed                 the state and Slurm's reason
//
// scree-sim's own exit code (written by the batch script) wins over the Slurm state when it is
// there: it says whether the run itself succeeded.
#include <optional>
#include <string>

#include "jobs/executor.hpp"
#include "jobs/slurm_cli.hpp"

namespace scree::server {

// True for states after which the job will not run again (COMPLETED, FAILED, CANCELLED, TIMEOUT,
// NODE_FAIL, OUT_OF_MEMORY, PREEMPTED, BOOT_FAIL, DEADLINE, REVOKED); PENDING, RUNNING,
// COMPLETING, SUSPENDED, REQUEUED, ... are still active.
bool is_final_slurm_state(const std::string& state);

// Final states in which the cluster, not the run, ended the job (PREEMPTED, NODE_FAIL, BOOT_FAIL):
// submitting it again may finish it.
bool is_lost_slurm_state(const std::string& state);

struct SlurmRunFacts {
  std::string slurm_job_id;
  std::optional<SlurmJobInfo> info;  // nullopt: Slurm no longer knows the job
  std::optional<int> exit_code;      // scree-sim's exit code, from the batch script's file
  bool has_result = false;           // result.json is there
  bool cancel_requested = false;     // Scree ran scancel
  std::string stderr_tail;           // last lines of scree-sim's stderr
  std::string slurm_out_tail;        // last lines of the batch job's own output (Slurm's messages)
  std::string dir;                   // the job's directory on the shared file system
};

struct SlurmVerdict {
  ExecutionStatus status = ExecutionStatus::failed;
  std::string error;
};

SlurmVerdict decide_slurm_outcome(const SlurmRunFacts& facts);

}  // namespace scree::server
