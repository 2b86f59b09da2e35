#include "calibrate/observables_vector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

namespace scree::calibrate {

std::string case_prefix(const std::string& label) { return label.empty() ? std::string() : label + "/"; }

namespace {

// How many of the layout's `all_levels` quantile levels curve `ci` of `lc` observes.
std::size_t observed_levels(const LayoutCase& lc, std::size_t ci, std::size_t all_levels) {
  return lc.levels.empty() ? all_levels : std::min(lc.levels[ci], all_levels);
}

}  // namespace

void censor_levels(LayoutCase& lc, const std::vector<double>& grid_x_m,
                   const std::vector<const DepositCurves*>& deposits, const std::string& prefix,
                   const std::vector<double>& probabilities, std::size_t margin_bins) {
  lc.levels.assign(lc.curves.size(), probabilities.size());
  if (grid_x_m.size() < 2) return;
  const std::size_t last_kept = grid_x_m.size() - 1 - std::min(margin_bins, grid_x_m.size() - 1);
  for (const DepositCurves* deposit_ptr : deposits) {
    const DepositCurves& deposit = *deposit_ptr;
    for (std::size_t ci = 0; ci < lc.curves.size(); ++ci) {
      const auto it = deposit.cumulative_percent.find(prefix + lc.curves[ci]);
      std::size_t kept = 0;
      if (it != deposit.cumulative_percent.end() && deposit.x_m.size() >= 2) {
        const std::vector<double> curve = resample(deposit.x_m, it->second, grid_x_m);
        while (kept < probabilities.size() && curve[last_kept] >= 100.0 * probabilities[kept]) ++kept;
      }
      lc.levels[ci] = std::min(lc.levels[ci], kept);
    }
  }
}

ObservableLayout make_layout(std::vector<double> grid_x_m, std::vector<std::string> curves, std::string coarse_species,
                             std::vector<double> probabilities) {
  return make_layout(std::move(grid_x_m),
                     std::vector<LayoutCase>{{"", std::move(curves), std::move(coarse_species), 0, {}}},
                     std::move(probabilities));
}

ObservableLayout make_layout(std::vector<double> grid_x_m, std::vector<LayoutCase> cases,
                             std::vector<double> probabilities) {
  ObservableLayout l;
  l.grid_x_m = std::move(grid_x_m);
  l.cases = std::move(cases);
  l.probabilities = std::move(probabilities);
  auto add = [&l](std::string name, const char* unit, ObservableKind kind) {
    l.names.push_back(std::move(name));
    l.units.emplace_back(unit);
    l.kinds.push_back(kind);
  };
  for (LayoutCase& lc : l.cases) {
    const std::size_t first = l.names.size();
    const std::string prefix = case_prefix(lc.label);
    if (!lc.levels.empty() && lc.levels.size() != lc.curves.size())
      throw std::invalid_argument("make_layout: a case's levels must have one entry per curve");
    for (std::size_t ci = 0; ci < lc.curves.size(); ++ci) {
      const std::string& c = lc.curves[ci];
      l.curves.push_back(prefix + c);
      const std::size_t kept = observed_levels(lc, ci, l.probabilities.size());
      for (std::size_t k = 0; k < kept; ++k) {
        char name[64];
        std::snprintf(name, sizeof name, "x%02d_", static_cast<int>(std::lround(100 * l.probabilities[k])));
        add(prefix + name + c + "_m", "m", ObservableKind::quantile);
      }
      if (kept < l.probabilities.size()) add(prefix + c + "_on_grid_percent", "%", ObservableKind::share_on_grid);
    }
    add(prefix + "runout_m", "m", ObservableKind::runout);
    if (!lc.coarse_species.empty())
      add(prefix + lc.coarse_species + "_beyond_x95_percent", "%", ObservableKind::front_tail);
    lc.observables = l.names.size() - first;
  }
  return l;
}

std::vector<Eigen::Index> ObservableLayout::noise_blocks() const {
  std::vector<Eigen::Index> out;
  if (cases.size() < 2) return out;
  for (const LayoutCase& lc : cases) out.push_back(static_cast<Eigen::Index>(lc.observables));
  return out;
}

std::vector<double> resample(const std::vector<double>& x_m, const std::vector<double>& values,
                             const std::vector<double>& grid_x_m) {
  std::vector<double> out(grid_x_m.size(), 0.0);
  if (x_m.empty()) return out;
  std::size_t hi = 1;
  for (std::size_t k = 0; k < grid_x_m.size(); ++k) {
    const double x = grid_x_m[k];
    if (x <= x_m.front()) {
      out[k] = values.front();
      continue;
    }
    if (x >= x_m.back()) {
      out[k] = values.back();
      continue;
    }
    while (x_m[hi] < x) ++hi;
    while (hi > 1 && x_m[hi - 1] >= x) --hi;
    const double t = (x - x_m[hi - 1]) / (x_m[hi] - x_m[hi - 1]);
    out[k] = values[hi - 1] + t * (values[hi] - values[hi - 1]);
  }
  return out;
}

double curve_quantile_m(const std::vector<double>& grid_x_m, const std::vector<double>& percent, double p) {
  const double target = 100.0 * p;
  double x_prev = grid_x_m[0] - (grid_x_m[1] - grid_x_m[0]);
  double p_prev = 0.0;
  for (std::size_t k = 0; k < grid_x_m.size(); ++k) {
    if (percent[k] >= target) {
      if (percent[k] == p_prev) return grid_x_m[k];
      return x_prev + (target - p_prev) / (percent[k] - p_prev) * (grid_x_m[k] - x_prev);
    }
    x_prev = grid_x_m[k];
    p_prev = percent[k];
  }
  return grid_x_m.back();
}

Eigen::VectorXd observe(const ObservableLayout& layout, const DepositCurves& deposit) {
  Eigen::VectorXd y(static_cast<Eigen::Index>(layout.size()));
  Eigen::Index i = 0;
  const double beyond_m = layout.grid_x_m.back();
  // A curve the deposit lacks has no mass on the channel (it all left): censored beyond the grid.
  auto on_grid = [&](const std::string& name) -> std::optional<std::vector<double>> {
    const auto it = deposit.cumulative_percent.find(name);
    if (it == deposit.cumulative_percent.end() || deposit.x_m.size() < 2) return std::nullopt;
    return resample(deposit.x_m, it->second, layout.grid_x_m);
  };
  for (const LayoutCase& lc : layout.cases) {
    const std::string prefix = case_prefix(lc.label);
    for (std::size_t ci = 0; ci < lc.curves.size(); ++ci) {
      const std::optional<std::vector<double>> curve = on_grid(prefix + lc.curves[ci]);
      const std::size_t kept = observed_levels(lc, ci, layout.probabilities.size());
      for (std::size_t k = 0; k < kept; ++k)
        y[i++] = curve ? curve_quantile_m(layout.grid_x_m, *curve, layout.probabilities[k]) : beyond_m;
      if (kept < layout.probabilities.size()) y[i++] = curve ? curve->back() : 0.0;
    }
    if (lc.label.empty()) {
      y[i++] = deposit.runout_m.value_or(beyond_m);
    } else {
      const auto it = deposit.case_runout_m.find(lc.label);
      y[i++] = it == deposit.case_runout_m.end() ? beyond_m : it->second;
    }
    if (!lc.coarse_species.empty()) {
      const std::optional<std::vector<double>> all = on_grid(prefix + "all");
      const std::optional<std::vector<double>> coarse = on_grid(prefix + lc.coarse_species);
      const double x95 = all ? curve_quantile_m(layout.grid_x_m, *all, 0.95) : beyond_m;
      y[i++] = coarse ? 100.0 - resample(layout.grid_x_m, *coarse, {x95})[0] : 100.0;
    }
  }
  return y;
}

}  // namespace scree::calibrate
