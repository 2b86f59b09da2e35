#pragma once
// Human progress line (overwritten in place on a terminal) and the JSON-lines progress record;
// attach_progress wires both to a run's progress callback (scree-sim run --progress, --json-progress).
#include <functional>
#include <ostream>
#include <string>

#include "scenario/run_flume_job.hpp"

namespace scree {

class ProgressLine {
 public:
  explicit ProgressLine(std::ostream& out);
  void show(const RunProgress& p);
  void finish();

 private:
  std::ostream& out_;
  bool terminal_ = false;
  bool shown_ = false;
};

std::string progress_json(const RunProgress& p);

// The progress callback of `scree-sim run`: `line` shows it on stderr when `human`, and one
// progress_json line a call goes to stdout when `json`; it never asks the run to stop.
std::function<bool(const RunProgress&)> progress_printer(ProgressLine& line, bool human, bool json);

// Sets the progress callback and its wall-time interval (1 s for programs, 0.5 s for people) on a
// run's options (RunHooks, repose::ReposeRunOptions); leaves them unset when neither is asked for.
template <class Options>
void attach_progress(Options& options, ProgressLine& line, bool human, bool json) {
  if (!human && !json) return;
  options.progress_interval_wall_s = json ? 1.0 : 0.5;
  options.on_progress = progress_printer(line, human, json);
}

}  // namespace scree
