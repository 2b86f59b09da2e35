#pragma once
// The progress reports of a run (flume or repose): at most one per `interval_wall_s` of wall
// time, each with the phase, the simulated time, the share done, the speed in moving
// particle-steps per wall second and the ETA extrapolated from the share done so far.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>

#include "scenario/run_flume_job.hpp"
#include "simulation/simulation.hpp"

namespace scree {

class ProgressThrottle {
 public:
  using Clock = std::chrono::steady_clock;
  ProgressThrottle(std::function<bool(const RunProgress&)> on_progress, double interval_wall_s, Clock::time_point start)
      : on_progress_(std::move(on_progress)), interval_wall_s_(interval_wall_s), start_(start), last_(start) {}

  // False when the callback asked to stop; true when it did not, or when no report was due
  // (`force`: report now whatever the interval).
  bool report(const Simulation& sim, const std::string& phase, double phase_time_s, double phase_end_s, double fraction,
              std::uint64_t moving_steps, bool force = false) {
    if (!on_progress_) return true;
    if (!force && seconds_since(last_) < interval_wall_s_) return true;
    last_ = Clock::now();
    RunProgress p;
    p.phase = phase;
    p.time_s = phase_time_s;
    p.end_time_s = phase_end_s;
    p.fraction = std::clamp(fraction, 0.0, 1.0);
    const double wall_s = seconds_since(start_);
    p.particle_steps_per_s = wall_s > 0 ? static_cast<double>(moving_steps) / wall_s : 0.0;
    p.eta_s = p.fraction > 0.01 ? wall_s * (1.0 - p.fraction) / p.fraction : 0.0;
    p.moving_particles = sim.particles().moving_count();
    p.kinetic_energy_mean_j = sim.diagnostics().kinetic_energy_mean_j();
    return on_progress_(p);
  }

 private:
  static double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

  std::function<bool(const RunProgress&)> on_progress_;
  double interval_wall_s_;  // s
  Clock::time_point start_, last_;
};

}  // namespace scree
