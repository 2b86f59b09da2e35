#include "jobs/slurm_outcome.hpp"

#include <array>

namespace scree::server {

namespace {

constexpr std::array<const char*, 10> kFinal = {"COMPLETED",     "FAILED",    "CANCELLED", "TIMEOUT",  "NODE_FAIL",
                                                "OUT_OF_MEMORY", "PREEMPTED", "BOOT_FAIL", "DEADLINE", "REVOKED"};

std::string with_tail(std::string message, const std::string& tail) {
  if (!tail.empty()) message += ": " + tail;
  return message;
}

// "Slurm job 12 TIMEOUT (TimeLimit, exit code 0:15)".
std::string slurm_summary(const SlurmRunFacts& f) {
  std::string s = "Slurm job " + f.slurm_job_id + " " + f.info->state;
  std::string detail = f.info->reason;
  if (!f.info->exit_code.empty() && f.info->exit_code != "0:0")
    detail += (detail.empty() ? "" : ", ") + std::string("exit code ") + f.info->exit_code;
  if (!f.info->nodes.empty()) detail += (detail.empty() ? "" : ", ") + std::string("on ") + f.info->nodes;
  if (!detail.empty()) s += " (" + detail + ")";
  return s;
}

std::string best_tail(const SlurmRunFacts& f) { return f.stderr_tail.empty() ? f.slurm_out_tail : f.stderr_tail; }

}  // namespace

bool is_final_slurm_state(const std::string& state) {
  for (const char* s : kFinal)
    if (state == s) return true;
  return false;
}

bool is_lost_slurm_state(const std::string& state) {
  return state == "PREEMPTED" || state == "NODE_FAIL" || state == "BOOT_FAIL";
}

SlurmVerdict decide_slurm_outcome(const SlurmRunFacts& f) {
  const std::string state = f.info ? f.info->state : "";
  if (f.cancel_requested && (state == "CANCELLED" || !f.exit_code || !f.info))
    return {ExecutionStatus::cancelled, "cancelled"};

  // scree-sim finished and the batch script recorded how.
  if (f.exit_code && (state.empty() || state == "COMPLETED" || state == "FAILED")) {
    const int code = *f.exit_code;
    if (code == 0) {
      if (f.has_result) return {ExecutionStatus::succeeded, ""};
      return {ExecutionStatus::failed, "scree-sim exited 0 but left no result.json in " + f.dir};
    }
    if (code == 2) return {ExecutionStatus::invalid, f.stderr_tail.empty() ? "invalid job spec" : f.stderr_tail};
    if (code == 126 || code == 127)
      return {
          ExecutionStatus::failed,
          with_tail("cannot execute scree-sim on the node (is it installed at the same path there?)", best_tail(f))};
    if (code > 128)
      return {ExecutionStatus::failed,
              with_tail("scree-sim died of signal " + std::to_string(code - 128), best_tail(f))};
    return {ExecutionStatus::failed,
            f.stderr_tail.empty() ? "scree-sim exited with code " + std::to_string(code) : f.stderr_tail};
  }

  if (!f.info)
    return {ExecutionStatus::failed,
            "Slurm no longer knows job " + f.slurm_job_id + " and its batch script left no exit code in " + f.dir};
  const std::string summary = slurm_summary(f);
  if (state == "COMPLETED")
    return {ExecutionStatus::failed, summary + " but its batch script left no exit code in " + f.dir +
                                         " (is the working directory shared with the compute nodes?)"};
  if (state == "CANCELLED") return {ExecutionStatus::cancelled, summary + ": cancelled outside Scree"};
  if (state == "TIMEOUT") return {ExecutionStatus::failed, summary + ": ran past its time limit (raise --slurm-time)"};
  if (state == "OUT_OF_MEMORY") return {ExecutionStatus::failed, summary + ": ran out of memory (raise --slurm-mem)"};
  if (state == "NODE_FAIL") return {ExecutionStatus::failed, summary + ": its node failed; submit the job again"};
  if (state == "PREEMPTED")
    return {ExecutionStatus::failed, summary + ": preempted by a higher-priority job; submit the job again"};
  return {ExecutionStatus::failed, with_tail(summary, best_tail(f))};
}

}  // namespace scree::server
