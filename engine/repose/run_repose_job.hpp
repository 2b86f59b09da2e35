#pragma once
// Runs one angle-of-repose job end to end (scenario "repose"; docs/repose.md):
//  1. fill: the grains are dropped loosely into the cylinder standing on the plate;
//  2. settle: until run.settle_at_rest holds (or run.settle_max_time_s), then the velocities are
//     zeroed, as in the flume's tank;
//  3. lift (t = 0): the cylinder rises at repose.lift_speed_m_s until its bottom is half a largest
//     grain diameter above the highest grain, and is then removed (at once when the speed is 0);
//  4. rest: the heap spreads until run.at_rest holds (or run.end_time_s after t = 0); grains whose
//     centre passes the plate's edge are removed and counted at every output time;
//  5. the angle is fitted to the heap's surface (repose/heap_angle.hpp).
// Everything runs in a fixed order from the seed, so the result is the same for any thread count.
#include <cstddef>
#include <functional>

#include "repose/repose_result.hpp"
#include "scenario/run_flume_job.hpp"
#include "spec/job_spec.hpp"

namespace scree::repose {

struct ReposeRunOptions {
  int threads = 0;                     // 0: OpenMP default
  std::size_t parallel_min_items = 0;  // 0: the engine's default (SimulationSettings)
  // Called about every progress_interval_wall_s of wall time; return false to cancel (RunCancelled).
  // Phases: "settling", "lifting", "spreading".
  std::function<bool(const RunProgress&)> on_progress;
  double progress_interval_wall_s = 1.0;
};

// Throws InvalidInput (a spec that is not a repose spec, a fill that cannot be placed),
// RunCancelled, or RunFailed (a non-finite state, exploding grains).
ReposeResult run_repose_job(const JobSpec& spec, const ReposeRunOptions& options = {});

}  // namespace scree::repose
