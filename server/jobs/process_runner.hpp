#pragma once
// Runs a short-lived command (sbatch, scontrol, scancel, ...) from an argv vector, never through a
// shell: no word of it is ever re-parsed, so a partition name or a path cannot inject anything.
// Collects stdout and stderr; kills the command (SIGKILL to its process group) past a timeout.
#include <string>
#include <vector>

namespace scree::server {

struct CommandResult {
  bool started = false;  // false: fork/exec failed (error says why)
  bool timed_out = false;
  int exit_code = -1;    // the exit status, or 128 + signal; -1 when it never ran
  std::string out, err;  // what it wrote on stdout and stderr
  std::string error;     // set when it did not run or did not finish

  bool ok() const { return started && !timed_out && exit_code == 0; }
  // One line for error messages: "sbatch: exit code 1: <stderr>" and the like.
  std::string describe(const std::string& program) const;
};

// argv[0] is looked up on PATH when it has no '/'. Output beyond `max_output_bytes` per stream is
// dropped (the first bytes are kept).
CommandResult run_command(const std::vector<std::string>& argv, double timeout_s = 30.0,
                          std::size_t max_output_bytes = 1u << 20);

}  // namespace scree::server
