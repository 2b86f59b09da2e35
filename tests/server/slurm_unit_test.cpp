// The Slurm executor's pure parts, without a cluster: parsing sbatch/scontrol/sacct output, the
// Slurm state → Scree outcome table, the batch scripts, and the argv process runner.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include "jobs/process_runner.hpp"
#include "jobs/slurm_batch_script.hpp"
#include "jobs/slurm_cli.hpp"
#include "jobs/slurm_executor.hpp"
#include "jobs/slurm_outcome.hpp"
#include "jobs/worker_pool.hpp"
#include "options.hpp"

namespace scree::server {
namespace {

TEST(SlurmParse, SbatchParsable) {
  EXPECT_EQ(parse_sbatch_parsable("1234\n"), "1234");
  EXPECT_EQ(parse_sbatch_parsable("77;cluster-a\n"), "77");
  EXPECT_FALSE(parse_sbatch_parsable(""));
  EXPECT_FALSE(parse_sbatch_parsable("Submitted batch job 12\n"));
}

TEST(SlurmParse, ScontrolShowJob) {
  const std::string line =
      "JobId=12 JobName=scree-3 UserId=root(0) JobState=CANCELLED Reason=None Dependency=(null) ExitCode=0:15 "
      "RunTime=00:00:02 NodeList=vm BatchHost=vm WorkDir=/tmp/w/job-3\n";
  const auto info = parse_scontrol_job(line);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->state, "CANCELLED");
  EXPECT_EQ(info->reason, "");
  EXPECT_EQ(info->exit_code, "0:15");
  EXPECT_EQ(info->nodes, "vm");
  EXPECT_EQ(parse_scontrol_job("JobId=5 JobState=PENDING Reason=Priority NodeList=(null)")->reason, "Priority");
  EXPECT_EQ(parse_scontrol_job("JobId=5 JobState=RUNNING+COMPLETING Reason=None")->state, "RUNNING");
  EXPECT_FALSE(parse_scontrol_job("slurm_load_jobs error: Invalid job id specified"));
}

TEST(SlurmParse, Sacct) {
  const auto info = parse_sacct_job("CANCELLED by 0|None|0:15|node01\n");
  ASSERT_TRUE(info);
  EXPECT_EQ(info->state, "CANCELLED");
  EXPECT_EQ(info->nodes, "node01");
  EXPECT_EQ(parse_sacct_job("TIMEOUT|TimeLimit|0:0|n1")->state, "TIMEOUT");
  EXPECT_FALSE(parse_sacct_job(""));
}

SlurmRunFacts facts(const std::string& state, std::optional<int> exit_code = std::nullopt) {
  SlurmRunFacts f;
  f.slurm_job_id = "42";
  f.info = SlurmJobInfo{state, "", "0:0", "node7"};
  f.exit_code = exit_code;
  f.dir = "/shared/job-1";
  return f;
}

TEST(SlurmOutcome, FinalStates) {
  for (const char* s : {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY", "PREEMPTED",
                        "BOOT_FAIL", "DEADLINE"})
    EXPECT_TRUE(is_final_slurm_state(s)) << s;
  for (const char* s : {"PENDING", "RUNNING", "COMPLETING", "SUSPENDED", "REQUEUED", "CONFIGURING"})
    EXPECT_FALSE(is_final_slurm_state(s)) << s;
}

TEST(SlurmOutcome, MapsEveryStateWithItsReason) {
  auto ok = facts("COMPLETED", 0);
  ok.has_result = true;
  EXPECT_EQ(decide_slurm_outcome(ok).status, ExecutionStatus::succeeded);

  auto invalid = facts("FAILED", 2);
  invalid.stderr_tail = "/run/time_step_s: above half the Rayleigh time";
  EXPECT_EQ(decide_slurm_outcome(invalid).status, ExecutionStatus::invalid);
  EXPECT_EQ(decide_slurm_outcome(invalid).error, invalid.stderr_tail);

  auto failed = facts("FAILED", 1);
  failed.stderr_tail = "non-finite velocity";
  EXPECT_EQ(decide_slurm_outcome(failed).status, ExecutionStatus::failed);
  EXPECT_EQ(decide_slurm_outcome(failed).error, "non-finite velocity");

  auto missing_sim = facts("FAILED", 127);
  missing_sim.stderr_tail = "job.sh: line 5: /opt/scree-sim: No such file or directory";
  EXPECT_NE(decide_slurm_outcome(missing_sim).error.find("cannot execute scree-sim on the node"), std::string::npos);

  const struct {
    const char* state;
    const char* words;
  } cases[] = {{"TIMEOUT", "time limit"},    {"OUT_OF_MEMORY", "out of memory"}, {"NODE_FAIL", "node failed"},
               {"PREEMPTED", "preempted"},   {"BOOT_FAIL", "BOOT_FAIL"},         {"DEADLINE", "DEADLINE"},
               {"COMPLETED", "no exit code"}};
  for (const auto& c : cases) {
    const SlurmVerdict v = decide_slurm_outcome(facts(c.state));
    EXPECT_EQ(v.status, ExecutionStatus::failed) << c.state;
    EXPECT_NE(v.error.find(c.words), std::string::npos) << v.error;
    EXPECT_NE(v.error.find("Slurm job 42 " + std::string(c.state)), std::string::npos) << v.error;
  }
  const SlurmVerdict outside = decide_slurm_outcome(facts("CANCELLED"));
  EXPECT_EQ(outside.status, ExecutionStatus::cancelled);
  EXPECT_NE(outside.error.find("outside Scree"), std::string::npos);
  auto asked = facts("CANCELLED");
  asked.cancel_requested = true;
  EXPECT_EQ(decide_slurm_outcome(asked).status, ExecutionStatus::cancelled);
  EXPECT_EQ(decide_slurm_outcome(asked).error, "cancelled");

  auto forgotten = facts("");
  forgotten.info.reset();
  EXPECT_EQ(decide_slurm_outcome(forgotten).status, ExecutionStatus::failed);
  forgotten.exit_code = 0;
  forgotten.has_result = true;
  EXPECT_EQ(decide_slurm_outcome(forgotten).status, ExecutionStatus::succeeded);
}

TEST(SlurmScript, QuotesPathsAndRecordsTheExitCode) {
  EXPECT_EQ(shell_quote("a b"), "'a b'");
  EXPECT_EQ(shell_quote("it's $(x)"), "'it'\\''s $(x)'");
  const std::string s = single_job_script("/opt/my sim/scree-sim", "/shared/w/job-3", 4);
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_NE(s.find("dir='/shared/w/job-3'"), std::string::npos);
  EXPECT_NE(
      s.find("'/opt/my sim/scree-sim' run \"$dir/spec.json\" --out \"$dir/result.json\" --threads 4 --json-progress"),
      std::string::npos);
  EXPECT_NE(s.find("mv -f \"$dir/exit_code.tmp\" \"$dir/exit_code\""), std::string::npos);
  const std::string a = array_job_script("scree-sim", "/w", {7, 9, 12}, 1);
  EXPECT_NE(a.find("job_ids=(7 9 12)"), std::string::npos);
  EXPECT_NE(a.find("dir='/w'/job-\"$id\""), std::string::npos);
  EXPECT_EQ(slurm_job_dir("/w", 12), std::filesystem::path("/w/job-12"));
}

// The batch script runs scree-sim with OMP_WAIT_POLICY=passive unless the environment set one.
TEST(SlurmScript, OpenMpThreadsWaitPassivelyUnlessTheSiteChose) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("scree-slurm-omp-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path fake_sim = dir / "fake-sim";
  {
    std::ofstream f(fake_sim);
    f << "#!/bin/sh\nprintf '%s' \"$OMP_WAIT_POLICY\" > \"$4\"\n";  // $4 = the --out path
  }
  std::filesystem::permissions(fake_sim, std::filesystem::perms::owner_all);
  {
    std::ofstream f(dir / "job.sh");
    f << single_job_script(fake_sim.string(), dir, 1);
  }
  auto policy_seen = [&](const std::string& env) {
    std::filesystem::remove(dir / "result.json");
    const std::string cmd = "env -u OMP_WAIT_POLICY " + env + " bash " + shell_quote((dir / "job.sh").string());
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream in(dir / "result.json");
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(policy_seen(""), "passive");
  EXPECT_EQ(policy_seen("OMP_WAIT_POLICY=active"), "active");
  std::filesystem::remove_all(dir);
}

// A flume job's script checkpoints, resumes from a checkpoint it finds, and starts again from
// t = 0 when scree-sim refuses it; other jobs' scripts pass no checkpoint at all.
TEST(SlurmScript, CheckpointsAndResumesAndStartsAgainWhenTheCheckpointIsRefused) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("scree-slurm-ckpt-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path fake_sim = dir / "fake-sim";
  {
    // Records its arguments; refuses --resume while dir/refuse exists, as scree-sim refuses a
    // checkpoint of another spec (exit 2, "cannot resume: ...").
    std::ofstream f(fake_sim);
    f << "#!/bin/sh\necho \"$*\" >> \"" << (dir / "calls").string() << "\"\n"
      << "case \"$*\" in *--resume*) [ -e \"" << (dir / "refuse").string()
      << "\" ] && { echo 'cannot resume: the checkpoint is of another job spec' >&2; exit 2; };; esac\n"
      << "echo '{}' > \"$4\"\n";
  }
  std::filesystem::permissions(fake_sim, std::filesystem::perms::owner_all);
  const auto run_script = [&](const std::string& script) {
    std::filesystem::remove(dir / "calls");
    {
      std::ofstream f(dir / "job.sh");
      f << script;
    }
    EXPECT_EQ(std::system(("bash " + shell_quote((dir / "job.sh").string()) + " > /dev/null").c_str()), 0);
    std::ifstream in(dir / "calls");
    std::vector<std::string> calls;
    for (std::string line; std::getline(in, line);) calls.push_back(line);
    std::ifstream code(dir / "exit_code");
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(code), {}), "0\n");
    return calls;
  };
  const std::string ckpt = (dir / "checkpoint.ckpt").string();
  const SlurmCheckpointEvery every{0.25, 7.0};

  auto calls = run_script(single_job_script(fake_sim.string(), dir, 1, false, every));
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0].find("--checkpoint"), std::string::npos) << calls[0];

  calls = run_script(single_job_script(fake_sim.string(), dir, 1, true, every));
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_NE(calls[0].find("--checkpoint " + ckpt + " --checkpoint-every-s 0.25 --checkpoint-every-min 7"),
            std::string::npos)
      << calls[0];
  EXPECT_EQ(calls[0].find("--resume"), std::string::npos) << "no checkpoint yet: " << calls[0];

  { std::ofstream(ckpt) << "state"; }  // a requeued job finds the checkpoint of its first attempt
  calls = run_script(single_job_script(fake_sim.string(), dir, 1, true, every));
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_NE(calls[0].find("--resume " + ckpt), std::string::npos) << calls[0];
  EXPECT_TRUE(std::filesystem::exists(ckpt));

  { std::ofstream(dir / "refuse") << ""; }
  calls = run_script(single_job_script(fake_sim.string(), dir, 1, true, every));
  ASSERT_EQ(calls.size(), 2u) << "refused, then again from t = 0";
  EXPECT_NE(calls[0].find("--resume"), std::string::npos);
  EXPECT_EQ(calls[1].find("--resume"), std::string::npos) << calls[1];
  EXPECT_FALSE(std::filesystem::exists(ckpt)) << "a refused checkpoint is removed";

  // Checkpoints off (every 0 s): none, and a stale file is not resumed from.
  { std::ofstream(ckpt) << "state"; }
  calls = run_script(single_job_script(fake_sim.string(), dir, 1, true, SlurmCheckpointEvery{0.0, 5.0}));
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0].find("--checkpoint"), std::string::npos) << calls[0];

  // An array: each task by its own job's flag.
  const std::string a = array_job_script("scree-sim", "/w", {7, 9}, 1, {true, false}, every);
  EXPECT_NE(a.find("checkpointed_jobs=(1 0)"), std::string::npos) << a;
  std::filesystem::remove_all(dir);
}

TEST(SlurmOutcome, TheClusterLosingAJobIsWorthAnotherSubmission) {
  for (const char* s : {"PREEMPTED", "NODE_FAIL", "BOOT_FAIL"}) EXPECT_TRUE(is_lost_slurm_state(s)) << s;
  for (const char* s : {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "OUT_OF_MEMORY", "RUNNING", "PENDING"})
    EXPECT_FALSE(is_lost_slurm_state(s)) << s;
}

// A cluster that ends a job PREEMPTED (a site without requeue): the executor submits it again,
// the new attempt finds the first one's checkpoint and resumes from it. The cluster is a fake one:
// sbatch runs the batch script at once, scontrol reports what the fake recorded.
TEST(SlurmExecutorResubmission, APreemptedJobIsSubmittedAgainAndResumesFromItsCheckpoint) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("scree-slurm-preempt-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path bin = dir / "bin", work = dir / "work";
  fs::create_directories(bin);
  const auto script = [&](const std::string& name, const std::string& text) {
    std::ofstream(bin / name) << "#!/bin/bash\n" << text;
    fs::permissions(bin / name, fs::perms::owner_all);
  };
  const std::string state = (dir / "state").string();
  // The first submission is preempted after writing a checkpoint; the second one completes.
  script("sbatch", "n=$(( $(cat '" + state + ".count' 2>/dev/null || echo 0) + 1 )); echo $n > '" + state +
                       ".count'\n"
                       "for last; do :; done\n"
                       "if [ $n = 1 ]; then FAKE_PREEMPT=1 bash \"$last\" > /dev/null 2>&1; echo PREEMPTED > '" +
                       state +
                       ".'$n\n"
                       "else bash \"$last\" > /dev/null 2>&1; echo COMPLETED > '" +
                       state +
                       ".'$n; fi\n"
                       "echo $n\n");
  script("scontrol", "s=$(cat '" + state +
                         ".'$4 2>/dev/null) || { echo 'Invalid job id' >&2; exit 1; }\n"
                         "echo \"JobId=$4 JobState=$s Reason=None ExitCode=0:0 NodeList=node1\"\n");
  script("sacct", "exit 1\n");
  script("squeue", "exit 0\n");
  script("scancel", "exit 0\n");
  script(
      "fake-sim",
      "echo \"$*\" >> '" + (dir / "sim-calls").string() +
          "'\n"
          "ckpt=''; resumed=false\n"
          "while [ $# -gt 0 ]; do case \"$1\" in --checkpoint) ckpt=$2;; --resume) resumed=true;; esac; shift; done\n"
          "[ -n \"$ckpt\" ] && echo state > \"$ckpt\"\n"
          "[ -n \"$FAKE_PREEMPT\" ] && exit 143\n"
          "echo \"{\\\"resumed\\\": $resumed}\" > result.json\n");
  Log log;
  SlurmExecutorOptions options;
  options.work_dir = work;
  options.sim_path = (bin / "fake-sim").string();
  options.poll_interval_s = 0.05;
  options.checkpoints = {0.1, 5.0};
  options.cli.bin_dir = bin.string();
  SlurmExecutor executor(options, log);
  std::vector<std::string> ids;
  ExecutionRequest request{7, R"({"name": "long flume run"})", 1, "", {}, {}};
  request.on_external_id = [&](const std::string& id) { ids.push_back(id); };
  StopSignal never;
  const ExecutionOutcome outcome = executor.run(request, nullptr, never);
  ASSERT_EQ(outcome.status, ExecutionStatus::succeeded) << outcome.error;
  EXPECT_EQ(nlohmann::json::parse(outcome.result_json)["resumed"], true) << outcome.result_json;
  EXPECT_EQ(ids, (std::vector<std::string>{"1", "2"})) << "one new submission after the preemption";
  std::ifstream calls_in(dir / "sim-calls");
  std::vector<std::string> calls;
  for (std::string line; std::getline(calls_in, line);) calls.push_back(line);
  ASSERT_EQ(calls.size(), 2u);
  EXPECT_EQ(calls[0].find("--resume"), std::string::npos) << calls[0];
  EXPECT_NE(calls[1].find("--resume " + (work / "job-7" / "checkpoint.ckpt").string()), std::string::npos) << calls[1];
  fs::remove_all(dir);
}

TEST(ProcessRunner, ArgvIsNeverReparsed) {
  const CommandResult r = run_command({"printf", "%s|", "a b", "$(echo injected)", ";ls"});
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.out, "a b|$(echo injected)|;ls|");
}

TEST(ProcessRunner, ExitCodeStderrMissingProgramAndTimeout) {
  const CommandResult fail = run_command({"sh", "-c", "echo oops >&2; exit 3"});
  EXPECT_TRUE(fail.started);
  EXPECT_EQ(fail.exit_code, 3);
  EXPECT_EQ(fail.describe("sh"), "sh: exit code 3: oops");
  const CommandResult missing = run_command({"scree-no-such-program"});
  EXPECT_FALSE(missing.started);
  EXPECT_NE(missing.describe("scree-no-such-program").find("not found"), std::string::npos);
  const CommandResult slow = run_command({"sleep", "10"}, 0.3);
  EXPECT_TRUE(slow.timed_out);
  EXPECT_FALSE(slow.ok());
}

ServerOptions parse(std::vector<const char*> args, FieldErrors& errors) {
  args.insert(args.begin(), "scree-server");
  return parse_options(static_cast<int>(args.size()), args.data(), errors);
}

TEST(SlurmOptions, ParsedWithSlurmDefaults) {
  FieldErrors errors;
  const ServerOptions o =
      parse({"--executor", "slurm", "--slurm-workdir", "/shared/w", "--slurm-partition", "gpu,cpu", "--slurm-account",
             "geo-lab", "--slurm-time", "1-02:00:00", "--slurm-mem", "4G", "--slurm-sbatch-arg", "--qos=long",
             "--slurm-sbatch-arg", "--exclusive", "--slurm-poll-s", "0.5"},
            errors);
  EXPECT_TRUE(errors.empty()) << format_field_errors(errors);
  EXPECT_EQ(o.executor, "slurm");
  EXPECT_EQ(o.slurm.work_dir, "/shared/w");
  EXPECT_EQ(o.slurm.partition, "gpu,cpu");
  EXPECT_EQ(o.slurm.account, "geo-lab");
  EXPECT_EQ(o.slurm.time_limit, "1-02:00:00");
  EXPECT_EQ(o.slurm.memory, "4G");
  EXPECT_EQ(o.slurm.sbatch_args, (std::vector<std::string>{"--qos=long", "--exclusive"}));
  EXPECT_DOUBLE_EQ(o.slurm.poll_interval_s, 0.5);
  EXPECT_EQ(o.workers, 64);
  EXPECT_EQ(o.threads_per_job, 1);
}

TEST(ServerOptions, LocalDefaultsAreOneWorkerPerCoreWithThreadsChosenPerJob) {
  FieldErrors errors;
  const ServerOptions o = parse({}, errors);
  EXPECT_TRUE(errors.empty()) << format_field_errors(errors);
  EXPECT_EQ(o.cores, std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
  EXPECT_EQ(o.workers, o.cores);
  EXPECT_EQ(o.threads_per_job, 0);  // adaptive
  const ServerOptions fixed = parse({"--workers", "3", "--threads-per-job", "2"}, errors);
  EXPECT_EQ(fixed.workers, 3);
  EXPECT_EQ(fixed.threads_per_job, 2);
}

// The cores are shared by the jobs in demand: running ones, the one starting, queued ones, at
// most `workers` of them; never less than one thread.
TEST(WorkerPool, AdaptiveThreadsShareTheCoresAmongTheJobsInDemand) {
  EXPECT_EQ(WorkerPool::adaptive_threads(8, 8, 0, 0), 8);   // a lone job: every core
  EXPECT_EQ(WorkerPool::adaptive_threads(8, 8, 0, 1), 4);   // one more waiting
  EXPECT_EQ(WorkerPool::adaptive_threads(8, 8, 3, 20), 1);  // a full queue: one core per job
  EXPECT_EQ(WorkerPool::adaptive_threads(8, 2, 0, 20), 4);  // two workers: half the cores each
  EXPECT_EQ(WorkerPool::adaptive_threads(2, 2, 1, 0), 1);   // the second of two jobs on two cores
  EXPECT_EQ(WorkerPool::adaptive_threads(2, 2, 5, 0), 1);   // never below one
  EXPECT_EQ(WorkerPool::adaptive_threads(6, 4, 0, 1), 3);
}

TEST(SlurmOptions, BadValuesPointAtTheirFlag) {
  FieldErrors errors;
  parse({"--executor", "pbs"}, errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/--executor");
  errors.clear();
  parse({"--executor", "slurm"}, errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].pointer, "/--slurm-workdir");
  errors.clear();
  parse({"--executor", "slurm", "--slurm-workdir", "/w", "--slurm-partition", "a b", "--slurm-mem", "lots",
         "--slurm-time", "1h", "--slurm-sbatch-arg", "qos"},
        errors);
  EXPECT_EQ(errors.size(), 4u) << format_field_errors(errors);
}

}  // namespace
}  // namespace scree::server
