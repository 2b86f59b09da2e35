#include "repose/run_repose_job.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/version.hpp"
#include "observables/bulk_state.hpp"
#include "observables/rest_detector.hpp"
#include "repose/repose_sizes.hpp"
#include "scenario/progress_throttle.hpp"
#include "simulation/grain_state.hpp"
#include "spec/job_spec_json.hpp"

namespace scree::repose {
namespace {

using Clock = std::chrono::steady_clock;

// Simulated time between rest, lift and progress checks (s), as the flume's run.
constexpr double kCheckIntervalS = 0.02;
// No grain of a heap a few decimetres high gets near this (free fall from 1 m: 4.4 m/s); faster
// ones were shot out by an unstable contact.
constexpr double kExplodingSpeedMS = 100.0;
// The cylinder is removed once its bottom is this many largest grain diameters above the highest
// grain: no grain can touch it any more.
constexpr double kClearanceDiameters = 0.5;
constexpr double kSettleShare = 0.1;  // of the progress bar

double elapsed_s(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// Speeds of the moving grains, and a check that the state is sane.
class GrainSpeeds {
 public:
  void update(const Simulation& sim, const std::string& when) {
    const ParticleStore& p = sim.particles();
    const std::size_t n = p.moving_count();
    speeds_.resize(n);
    double fastest = 0.0;
    bool finite = true;
    for (std::size_t i = 0; i < n; ++i) {
      speeds_[i] = p.velocity_m_s()[i].norm();
      finite = finite && p.position_m()[i].allFinite() && std::isfinite(speeds_[i]);
      fastest = std::max(fastest, speeds_[i]);
    }
    if (!finite)
      throw RunFailed("the simulation became non-finite (NaN or inf positions) " + when +
                      "; the time step is probably too large for these contacts");
    if (fastest > kExplodingSpeedMS)
      throw RunFailed("grains exploded " + when + " (a grain reached " + std::to_string(fastest) +
                      " m/s); the time step is probably too large for these contacts");
  }
  std::span<const double> view() const { return speeds_; }

 private:
  std::vector<double> speeds_;
};

double highest_grain_top_m(const Simulation& sim) {
  const ParticleStore& p = sim.particles();
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.moving_count(); ++i) top = std::max(top, p.position_m()[i].z() + p.radius_m()[i]);
  return top;
}

// Removes the grains whose centre (a clump's centre of mass) has passed the plate's edge (they
// fall off); returns how many.
std::size_t remove_fallen_grains(Simulation& sim, double plate_radius_m, double& lost_mass_kg) {
  GrainState grains;
  gather_grain_state(sim, grains);
  std::vector<std::uint8_t> flags(sim.particles().moving_count(), 0);
  std::size_t count = 0;
  for (std::size_t g = 0; g < grains.size(); ++g) {
    const Vec3& x = grains.position_m[g];
    if (std::hypot(x.x(), x.y()) > plate_radius_m) {
      flags[grains.particle[g]] = 1;
      ++count;
      lost_mass_kg += grains.mass_kg[g];
    }
  }
  if (count > 0) sim.remove_moving(flags);
  return count;
}

// One run's state across its phases, in the order run_repose_job calls them.
class ReposeRun {
 public:
  ReposeRun(const JobSpec& spec, const ReposeRunOptions& options, Clock::time_point wall_start)
      : spec_(spec),
        progress_(options.on_progress, options.progress_interval_wall_s, wall_start),
        scene_(build_repose_scene(spec, options.parallel_min_items)),
        sim_(scene_.simulation),
        base_particles_(sim_.particles().fixed_count()),
        d_max_m_(largest_grain_diameter_m(spec.species)) {}

  // Settles in the cylinder; true when run.settle_at_rest was met. The velocities end zeroed.
  bool settle() {
    RestDetector rest(spec_.run.settle_at_rest);
    bool at_rest = false;
    while (sim_.time_s() < spec_.run.settle_max_time_s) {
      advance(sim_.time_s() + kCheckIntervalS);
      speeds_.update(sim_, "while settling in the cylinder");
      const double t = sim_.time_s();
      if (!progress_.report(sim_, "settling", t, spec_.run.settle_max_time_s,
                            kSettleShare * t / spec_.run.settle_max_time_s, moving_steps_))
        throw RunCancelled();
      if (rest.update(t, speeds_.view())) {
        at_rest = true;
        break;
      }
    }
    sim_.zero_velocities();
    return at_rest;
  }

  // From t = 0: lifts the cylinder until its bottom clears the highest grain, then follows the heap
  // to rest, removing grains that leave the plate; records the series and fills the lift, loss
  // and ending statistics.
  void lift_and_spread(ReposeSeries& series, ReposeStats& st) {
    t0_s_ = sim_.time_s();
    const double lift_speed = spec_.repose.lift_speed_m_s;
    if (lift_speed > 0.0) {
      for (const std::size_t w : scene_.geometry.cylinder_walls) sim_.set_wall_velocity(w, Vec3(0.0, 0.0, lift_speed));
    } else {
      remove_cylinder();
    }
    auto cylinder_bottom_m = [&]() { return lift_speed * (sim_.time_s() - t0_s_); };
    const double plate_radius_m = 0.5 * scene_.geometry.plate_diameter_m;
    RestDetector rest(spec_.run.at_rest);
    const double interval = spec_.run.output_interval_s;
    const double end = spec_.run.end_time_s;
    const auto frames = static_cast<std::size_t>(std::floor(end / interval + 1e-9));
    st.ended_by = EndedBy::end_time;
    for (std::size_t frame = 0; frame <= frames; ++frame) {
      const double t_out = std::min(static_cast<double>(frame) * interval, end);
      while (sim_.time_s() - t0_s_ < t_out - 1e-12) {
        advance(std::min(t0_s_ + t_out, sim_.time_s() + kCheckIntervalS));
        if (cylinder_present_ && cylinder_bottom_m() > highest_grain_top_m(sim_) + kClearanceDiameters * d_max_m_)
          remove_cylinder();
        const double t = sim_.time_s() - t0_s_;
        if (!progress_.report(sim_, cylinder_present_ ? "lifting" : "spreading", t, end,
                              kSettleShare + (1.0 - kSettleShare) * t / end, moving_steps_))
          throw RunCancelled();
      }
      st.grains_lost += remove_fallen_grains(sim_, plate_radius_m, st.lost_mass_kg);
      speeds_.update(sim_, "at t = " + std::to_string(t_out) + " s");
      const BulkState bulk = bulk_state(sim_.diagnostics());
      series.t_s.push_back(t_out);
      series.kinetic_energy_mean_j.push_back(bulk.kinetic_energy_mean_j);
      series.coordination_number.push_back(bulk.coordination_number);
      series.coordination_number_all.push_back(bulk.coordination_number_all);
      series.cylinder_bottom_m.push_back(cylinder_present_ ? std::optional<double>(cylinder_bottom_m()) : std::nullopt);
      if (!cylinder_present_ && rest.update(t_out, speeds_.view())) {
        st.ended_by = EndedBy::at_rest;
        break;
      }
      if (cylinder_present_) rest.reset();
    }
    st.lift_time_s = cylinder_present_ ? sim_.time_s() - t0_s_ : lift_time_s_;
    st.final_quantile_speed_m_s = rest.last().quantile_speed_m_s;
    st.final_max_speed_m_s = rest.last().max_speed_m_s;
  }

  // The heap's angle, from the grains left on the plate.
  HeapAngle fit_heap() const {
    const ParticleStore& p = sim_.particles();
    const std::size_t n = p.moving_count();
    HeapFitSettings fit;
    fit.sectors = static_cast<std::size_t>(spec_.repose.fit.sectors);
    fit.bin_width_m = spec_.repose.fit.bin_width_m > 0.0 ? spec_.repose.fit.bin_width_m : scene_.mean_diameter_m;
    fit.flank_low_fraction = spec_.repose.fit.flank_low_fraction;
    fit.flank_high_fraction = spec_.repose.fit.flank_high_fraction;
    fit.plate_surface_m = scene_.geometry.plate_surface_m;
    fit.max_radius_m = 0.5 * scene_.geometry.plate_diameter_m;
    return fit_heap_angle(p.position_m().subspan(0, n), p.radius_m().subspan(0, n), fit);
  }

  // The run's totals (the phases' own statistics are filled by them).
  void totals(ReposeStats& st, Clock::time_point wall_start) const {
    st.grains = scene_.grains;
    st.grain_mass_kg = scene_.grain_mass_kg;
    st.grains_on_plate = sim_.grain_count();  // a clump counts once
    st.base_particles = base_particles_;
    st.steps = sim_.steps_taken();
    st.time_step_s = sim_.time_step_s();
    st.wall_s = elapsed_s(wall_start);
    st.particle_steps_per_s = st.wall_s > 0 ? static_cast<double>(moving_steps_) / st.wall_s : 0.0;
    st.settle_time_s = t0_s_;
    st.simulated_time_s = sim_.time_s() - t0_s_;
    st.threads = omp_get_max_threads();
    st.final_kinetic_energy_mean_j = sim_.diagnostics().kinetic_energy_mean_j();
  }

  const ReposeScene& scene() const { return scene_; }

 private:
  void advance(double until_s) {
    while (sim_.time_s() < until_s - 1e-12) {
      sim_.step();
      moving_steps_ += sim_.particles().moving_count();
    }
  }
  void remove_cylinder() {
    for (const std::size_t w : scene_.geometry.cylinder_walls) sim_.remove_wall(w);
    cylinder_present_ = false;
    lift_time_s_ = sim_.time_s() - t0_s_;
  }

  const JobSpec& spec_;
  ProgressThrottle progress_;
  ReposeScene scene_;
  Simulation& sim_;
  const std::size_t base_particles_;
  const double d_max_m_;
  GrainSpeeds speeds_;
  std::uint64_t moving_steps_ = 0;
  double t0_s_ = 0.0;  // the lift's start on the simulation clock
  bool cylinder_present_ = true;
  double lift_time_s_ = 0.0;
};

}  // namespace

ReposeResult run_repose_job(const JobSpec& spec, const ReposeRunOptions& options) {
  if (spec.scenario != "repose")
    throw InvalidInput(
        {{"/scenario", "must be \"repose\" for the angle-of-repose run (got \"" + spec.scenario + "\")"}});
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const Clock::time_point wall_start = Clock::now();
  ReposeRun run(spec, options, wall_start);
  ReposeResult result;
  result.stats.settle_at_rest = run.settle();
  run.lift_and_spread(result.series, result.stats);
  result.angle = run.fit_heap();
  run.totals(result.stats, wall_start);
  result.mean_diameter_m = run.scene().mean_diameter_m;
  result.geometry = run.scene().geometry;
  result.species_names = run.scene().species_names;
  result.spec = to_json(spec);
  result.seed = spec.run.seed;
  result.version = std::string(scree_version());
  return result;
}

}  // namespace scree::repose
