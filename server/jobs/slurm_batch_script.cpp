#include "jobs/slurm_batch_script.hpp"

namespace scree::server {

namespace {

// The part every script shares, once `dir` is set.
std::string run_part(const std::string& sim_path, int threads) {
  // Idle OpenMP threads sleep instead of spinning unless the site set a policy: cluster nodes
  // are often shared, and spinning waits slowed shared 2-thread runs about tenfold here
  // (docs/performance.md; the local executor does the same).
  return "export OMP_WAIT_POLICY=\"${OMP_WAIT_POLICY:-passive}\"\n"
         "cd \"$dir\" || exit 1\n"
         "rm -f \"$dir/exit_code\" \"$dir/exit_code.tmp\"\n" +
         shell_quote(sim_path) + " run \"$dir/spec.json\" --out \"$dir/result.json\" --threads " +
         std::to_string(threads) +
         " --json-progress >\"$dir/progress.jsonl\" 2>\"$dir/stderr.txt\"\n"
         "code=$?\n"
         "echo \"$code\" >\"$dir/exit_code.tmp\" && mv -f \"$dir/exit_code.tmp\" \"$dir/exit_code\"\n"
         "exit \"$code\"\n";
}

}  // namespace

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

std::filesystem::path slurm_job_dir(const std::filesystem::path& work_dir, std::int64_t job_id) {
  return work_dir / ("job-" + std::to_string(job_id));
}

std::string single_job_script(const std::string& sim_path, const std::filesystem::path& job_dir, int threads) {
  return "#!/bin/bash\n"
         "# Written by scree-server: runs scree-sim on one job spec (exit code 0 ok, 2 invalid spec, 1 failed).\n"
         "dir=" + shell_quote(job_dir.string()) + "\n" + run_part(sim_path, threads);
}

std::string array_job_script(const std::string& sim_path, const std::filesystem::path& work_dir,
                             const std::vector<std::int64_t>& job_ids, int threads) {
  std::string ids;
  for (const std::int64_t id : job_ids) {
    if (!ids.empty()) ids += ' ';
    ids += std::to_string(id);
  }
  return "#!/bin/bash\n"
         "# Written by scree-server: task i of this array runs scree-sim on the spec of job_ids[i].\n"
         "job_ids=(" + ids + ")\n"
         "id=\"${job_ids[${SLURM_ARRAY_TASK_ID:?not an array task}]}\"\n"
         "[ -n \"$id\" ] || { echo \"no job for array task $SLURM_ARRAY_TASK_ID\" >&2; exit 1; }\n"
         "dir=" + shell_quote(work_dir.string()) + "/job-\"$id\"\n" + run_part(sim_path, threads);
}

}  // namespace scree::server
