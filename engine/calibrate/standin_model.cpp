#include "calibrate/standin_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/rng.hpp"

namespace scree::calibrate {
namespace {

constexpr double kG = 9.81;  // m/s^2
// Released volume at which the volume effect is 1: the paper's 60 kg at 2650 kg/m^3, 60 % solids.
constexpr double kReferenceVolumeM3 = 60.0 / (0.6 * 2650.0);

// Standard normal deviate by the Box-Muller transform (Box & Muller 1958, Ann. Math. Stat. 29:610).
double normal(Rng& rng) {
  const double u1 = 1.0 - rng.uniform01(), u2 = rng.uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

struct Parcel {
  double x_m, mass_kg;
  std::size_t species;
};

// The parcels of every species that stay in the flume, each at the distance it travels: the
// release draws and the sliding-block model (the random numbers drawn in one fixed order).
std::vector<Parcel> run_parcels(const JobSpec& spec, const StandinOptions& options) {
  Rng rng(spec.run.seed * 0x9e3779b97f4a7c15ULL + 17);
  const auto& c = spec.contact;
  const bool rolling = c.rolling_model != "none";
  const double mu_rff = rolling ? c.flow_flow.rolling_friction : 0.0;
  const double mu_rb = rolling ? c.flow_base.rolling_friction : 0.0;
  const double d_b = spec.flume.base.kind == "flat" ? 0.0 : spec.flume.base.diameter_m;
  const double k_coh = c.flow_flow.cohesion_energy_density_j_m3;
  const double e = c.flow_flow.restitution;
  double mass = 0.0, volume = 0.0, d_mean = 0.0, d_max = 0.0;
  for (const SpeciesSpec& s : spec.species) {
    mass += s.mass_kg;
    volume += s.mass_kg / (0.6 * s.density_kg_m3);
    d_mean += s.mass_kg * 0.5 * (s.diameter_min_m + s.diameter_max_m);
    d_max = std::max(d_max, s.diameter_max_m);
  }
  d_mean /= mass;
  const double width = spec.flume.width_m;
  const double depth = volume / (2.0 * width);
  const double segregation = 0.25 / (1.0 + 6.0 * mu_rff);
  const double volume_effect = std::pow(volume / kReferenceVolumeM3, -0.157);
  const double f_run = 1.0 + 0.02 * normal(rng);
  const auto& segs = spec.flume.segments;
  const double channel_m = segs.back().length_m;

  std::vector<Parcel> parcels;
  for (std::size_t sp = 0; sp < spec.species.size(); ++sp) {
    const SpeciesSpec& s = spec.species[sp];
    std::vector<double> d(options.parcels_per_species);
    double sum_d3 = 0.0;
    for (double& di : d) {
      di = rng.uniform(s.diameter_min_m, s.diameter_max_m);
      sum_d3 += di * di * di;
    }
    for (double di : d) {
      const double r = 0.5 * di;
      const double scale =
          (1.0 - segregation * (di - d_mean) / d_mean) * f_run * volume_effect * (1.0 + 0.08 * normal(rng));
      const double base_rolling = mu_rb * (d_b > 0.0 ? d_b / (d_b + di) : 1.0);
      const double mu_common = 0.9 * c.flow_base.friction + 0.1 * c.flow_flow.friction +
                               mu_rff * d_mean / (di + d_mean) + 0.12 * std::sqrt(d_b / di) +
                               c.flow_wall.friction * depth / width + 0.002 * k_coh / (s.density_kg_m3 * kG * di) +
                               0.1 * (1.0 - e * e);
      // Grains roll mostly on the gentle channel: base rolling resistance acts there in full.
      const double mu = (mu_common + 0.3 * base_rolling) * scale;
      const double mu_channel = (mu_common + 1.5 * base_rolling) * scale;
      // Release: a point along the tank floor, upstream of the first segment.
      double v2 = 0.0;
      double x = 0.0;
      bool stopped = false;
      double along = rng.uniform(0.0, spec.flume.tank.length_m);  // distance up the tank
      for (std::size_t k = 0; k + 1 < segs.size() && !stopped; ++k) {
        const double theta = segs[k].angle_deg * std::numbers::pi / 180.0;
        const double length = segs[k].length_m + (k == 0 ? along : 0.0);
        const double a = 2.0 * kG * (std::sin(theta) - mu * std::cos(theta));
        if (v2 + a * length <= 0.0) {
          const double l_stop = a < 0.0 ? v2 / -a : length;
          double downstream = length - l_stop;
          for (std::size_t q = k + 1; q + 1 < segs.size(); ++q) downstream += segs[q].length_m;
          x = -downstream;
          stopped = true;
        } else {
          v2 += a * length;
        }
      }
      if (!stopped) {
        const double rho_air = spec.air.density_kg_m3;
        const double beta = 3.0 * rho_air * spec.air.drag_coefficient / (8.0 * s.density_kg_m3 * r);
        const double mu_h = std::max(mu_channel, 1e-3);
        x = beta > 0.0 ? std::log1p(beta * v2 / (kG * mu_h)) / (2.0 * beta) : v2 / (2.0 * kG * mu_h);
      }
      x += (0.03 + 0.2 * e * di / d_max) / (1.0 + k_coh / 2e4) * normal(rng);
      if (std::isfinite(options.obstacle_x_m) && x > options.obstacle_x_m && rng.uniform01() < options.obstacle_capture)
        x = options.obstacle_x_m + rng.uniform(0.0, 0.05);
      if (x > channel_m) continue;  // left the flume
      parcels.push_back({x, s.mass_kg * di * di * di / sum_d3, sp});
    }
  }
  std::sort(parcels.begin(), parcels.end(), [](const Parcel& a, const Parcel& b) { return a.x_m < b.x_m; });

  return parcels;
}

// Cumulative mass curves on the deposit bins from the sorted parcels, and the runout front.
DepositCurves curves_of(const JobSpec& spec, const std::vector<Parcel>& parcels) {
  double d_max = 0.0;
  for (const SpeciesSpec& s : spec.species) d_max = std::max(d_max, s.diameter_max_m);
  DepositCurves out;
  if (parcels.empty()) {
    out.x_m = {0.0, spec.observables.deposit_bin_width_m};
    out.cumulative_percent["all"] = {0.0, 0.0};
    for (const SpeciesSpec& s : spec.species) out.cumulative_percent[s.name] = {0.0, 0.0};
    out.runout_m = 0.0;
    return out;
  }
  const double w = spec.observables.deposit_bin_width_m;
  const double first = std::floor(parcels.front().x_m / w) * w;
  const double last = std::max(first + w, std::ceil(parcels.back().x_m / w) * w);
  const auto bins = static_cast<std::size_t>(std::lround((last - first) / w));
  for (std::size_t b = 0; b <= bins; ++b) out.x_m.push_back(first + static_cast<double>(b) * w);
  std::vector<double> total(spec.species.size() + 1, 0.0);
  for (const Parcel& p : parcels) {
    total[0] += p.mass_kg;
    total[p.species + 1] += p.mass_kg;
  }
  std::vector<std::vector<double>> cum(spec.species.size() + 1, std::vector<double>(out.x_m.size(), 0.0));
  std::vector<double> running(spec.species.size() + 1, 0.0);
  std::size_t next = 0;
  for (std::size_t b = 0; b < out.x_m.size(); ++b) {
    while (next < parcels.size() && (parcels[next].x_m <= out.x_m[b] || b + 1 == out.x_m.size())) {
      running[0] += parcels[next].mass_kg;
      running[parcels[next].species + 1] += parcels[next].mass_kg;
      ++next;
    }
    for (std::size_t q = 0; q < running.size(); ++q) cum[q][b] = total[q] > 0.0 ? 100.0 * running[q] / total[q] : 0.0;
  }
  out.cumulative_percent["all"] = cum[0];
  for (std::size_t sp = 0; sp < spec.species.size(); ++sp) out.cumulative_percent[spec.species[sp].name] = cum[sp + 1];
  // Front: from the median parcel downstream to the first gap wider than 2 d_max
  // (the DEM's rule, docs/observables.md).
  std::size_t k = 0;
  double acc = 0.0;
  while (k + 1 < parcels.size() && acc + parcels[k].mass_kg < 0.5 * total[0]) acc += parcels[k++].mass_kg;
  while (k + 1 < parcels.size() && parcels[k + 1].x_m - parcels[k].x_m <= 2.0 * d_max) ++k;
  out.runout_m = parcels[k].x_m;
  return out;
}

}  // namespace

DepositCurves standin_run(const JobSpec& spec, const StandinOptions& options) {
  return curves_of(spec, run_parcels(spec, options));
}

Simulator standin_simulator(StandinOptions options) {
  return [options](const JobSpec& spec) { return standin_run(spec, options); };
}

}  // namespace scree::calibrate
