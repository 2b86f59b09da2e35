#include "observables/deposit_profile.hpp"

#include <algorithm>
#include <cassert>

#include "observables/bin_edges.hpp"

namespace scree {
namespace {

// 100 * cumulative / total, where total is the sum of the same terms in the same order, so the
// last value is exactly 100 when nothing lies downstream. Empty when there is no mass.
std::vector<double> cumulative_percent(double upstream_kg, const std::vector<double>& bins_kg, double downstream_kg) {
  double total_kg = upstream_kg;
  for (const double m : bins_kg) total_kg += m;
  total_kg += downstream_kg;
  if (!(total_kg > 0.0)) return {};
  std::vector<double> percent;
  percent.reserve(bins_kg.size());
  double running_kg = upstream_kg;
  for (const double m : bins_kg) {
    running_kg += m;
    percent.push_back(100.0 * (running_kg / total_kg));  // x / x == 1 exactly; 100 * x / x may not be 100
  }
  return percent;
}

}  // namespace

DepositProfile deposit_profile(const GrainSample& sample, double bin_width_m) {
  assert(sample.consistent() && bin_width_m > 0.0);
  if (sample.size() == 0) {
    DepositProfile empty;
    empty.mass_species_kg.assign(sample.species_count(), {});
    empty.cumulative_species_percent.assign(sample.species_count(), {});
    return empty;
  }
  const auto [lo, hi] = std::minmax_element(sample.x_m.begin(), sample.x_m.end());
  const std::vector<double> edges = aligned_bin_edges(*lo, *hi, bin_width_m);
  return deposit_profile(sample, std::span<const double>(edges));
}

DepositProfile deposit_profile(const GrainSample& sample, std::span<const double> bin_edges_m) {
  assert(sample.consistent() && validate_bin_edges(bin_edges_m, "").empty());
  const std::size_t bins = bin_edges_m.size() - 1;
  const std::size_t species = sample.species_count();
  DepositProfile profile;
  profile.bin_edges_m.assign(bin_edges_m.begin(), bin_edges_m.end());
  profile.mass_all_kg.assign(bins, 0.0);
  profile.mass_species_kg.assign(species, std::vector<double>(bins, 0.0));
  std::vector<double> upstream_kg(species, 0.0), downstream_kg(species, 0.0);

  for (std::size_t k = 0; k < sample.size(); ++k) {
    const double m = sample.mass_kg[k];
    const std::uint16_t s = sample.species[k];
    if (const auto b = bin_index(bin_edges_m, sample.x_m[k])) {
      profile.mass_all_kg[*b] += m;
      profile.mass_species_kg[s][*b] += m;
    } else if (sample.x_m[k] < bin_edges_m.front()) {
      profile.mass_upstream_kg += m;
      upstream_kg[s] += m;
    } else {
      profile.mass_downstream_kg += m;
      downstream_kg[s] += m;
    }
  }

  profile.cumulative_all_percent =
      cumulative_percent(profile.mass_upstream_kg, profile.mass_all_kg, profile.mass_downstream_kg);
  profile.cumulative_species_percent.reserve(species);
  for (std::size_t s = 0; s < species; ++s)
    profile.cumulative_species_percent.push_back(
        cumulative_percent(upstream_kg[s], profile.mass_species_kg[s], downstream_kg[s]));
  return profile;
}

}  // namespace scree
