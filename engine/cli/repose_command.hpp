#pragma once
// scree-sim run for a repose spec: the angle-of-repose test and its result document (docs/repose.md).
#include "cli/run_command.hpp"
#include "spec/job_spec.hpp"

namespace scree::cli {

// Exit codes as run_command's: 0 success, 2 invalid spec, 1 the run failed.
int run_repose_command(const JobSpec& spec, const ScenarioRunArgs& args);

}  // namespace scree::cli
