#include "observables/mass_along_x.hpp"

#include <algorithm>
#include <cassert>
#include <numeric>

namespace scree {

MassAlongX sort_mass_along_x(const GrainSample& sample) {
  assert(sample.consistent());
  std::vector<std::size_t> order(sample.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return sample.x_m[a] < sample.x_m[b]; });
  MassAlongX grains;
  grains.x_m.reserve(order.size());
  grains.mass_kg.reserve(order.size());
  for (const std::size_t k : order) {
    grains.x_m.push_back(sample.x_m[k]);
    grains.mass_kg.push_back(sample.mass_kg[k]);
    grains.total_mass_kg += sample.mass_kg[k];
    grains.max_radius_m = std::max(grains.max_radius_m, sample.radius_m[k]);
  }
  return grains;
}

double mass_quantile_x_m(const MassAlongX& grains, double fraction) {
  assert(grains.size() > 0 && grains.total_mass_kg > 0.0);
  const double target_kg = std::clamp(fraction, 0.0, 1.0) * grains.total_mass_kg;
  double before_kg = 0.0;        // mass upstream of grain k
  double previous_mid_kg = 0.0;  // midpoint cumulative mass of grain k - 1
  for (std::size_t k = 0; k < grains.size(); ++k) {
    const double mid_kg = before_kg + 0.5 * grains.mass_kg[k];
    if (mid_kg >= target_kg) {
      if (k == 0 || mid_kg == previous_mid_kg) return grains.x_m[k];
      const double t = (target_kg - previous_mid_kg) / (mid_kg - previous_mid_kg);
      return grains.x_m[k - 1] + t * (grains.x_m[k] - grains.x_m[k - 1]);
    }
    previous_mid_kg = mid_kg;
    before_kg += grains.mass_kg[k];
  }
  return grains.x_m.back();
}

}  // namespace scree
