#include "cli/repose_command.hpp"

#include <cstdio>
#include <iostream>
#include <string>

#include "cli/progress_line.hpp"
#include "cli/spec_file.hpp"
#include "core/durable_file.hpp"
#include "repose/run_repose_job.hpp"

namespace scree::cli {

int run_repose_command(const JobSpec& spec, const ScenarioRunArgs& args) {
  ProgressLine line(std::cerr);
  try {
    repose::ReposeRunOptions options;
    options.threads = args.threads;
    attach_progress(options, line, args.progress, args.json_progress);
    const repose::ReposeResult result = repose::run_repose_job(spec, options);
    if (args.progress) line.finish();
    // Written whole or not at all: a reader never sees a partial result.
    write_file_durably(args.out_path, repose::to_json(result).dump(1) + "\n");
    const std::string angle = result.angle.angle_deg ? std::to_string(*result.angle.angle_deg) : "n/a";
    std::fprintf(
        stderr, "scree-sim: %s -> %s: %zu grains (%zu lost), angle of repose %s deg, %s after %.2f s, %.1f s wall\n",
        args.job_path.c_str(), args.out_path.c_str(), result.stats.grains, result.stats.grains_lost, angle.c_str(),
        std::string(to_string(result.stats.ended_by)).c_str(), result.stats.simulated_time_s, result.stats.wall_s);
    return kExitOk;
  } catch (const InvalidInput& e) {
    if (args.progress) line.finish();
    std::cerr << args.job_path << ": invalid job spec:\n";
    print_field_errors(e.errors());
    return kExitInvalid;
  } catch (const std::exception& e) {
    if (args.progress) line.finish();
    std::cerr << "scree-sim: run failed: " << e.what() << "\n";
    return kExitFailed;
  }
}

}  // namespace scree::cli
