#include "report/paper_findings.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>

#include "report/svg_text.hpp"

namespace scree::report {

namespace {

std::string fixed(double value, int decimals) { return svg::format_fixed(value, decimals); }

std::string sci(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::scientific, 2);
  return std::string(buffer, result.ptr);
}

std::string phi_text(const ResultCase& c) {
  const auto phi = large_mass_fraction(c.document);
  return phi ? "Φ_L = " + format_percent(100.0 * *phi) + " %" : c.label;
}

std::string join(const std::vector<std::string>& parts, std::string_view separator) {
  std::string text;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) text += separator;
    text += parts[i];
  }
  return text;
}

struct TimeSeries {
  std::vector<double> t_s;
  svg::Values values;
  std::size_t size() const { return std::min(t_s.size(), values.size()); }
};

TimeSeries series_of(const ResultCase& c, std::string_view pointer) {
  return {numbers_at(c.document, "/series/t_s"), values_at(c.document, pointer)};
}

std::optional<double> first_value(const svg::Values& values) {
  for (const auto& v : values)
    if (v) return v;
  return std::nullopt;
}

std::optional<double> last_value(const svg::Values& values) {
  for (auto it = values.rbegin(); it != values.rend(); ++it)
    if (*it) return *it;
  return std::nullopt;
}

// A note when no grain is left in the flume at the end (the series then end in zeros).
std::string emptied_note(const ResultCase& c) {
  const auto moving = number_at(c.document, "/stats/particles_moving");
  const auto lost = number_at(c.document, "/stats/particles_lost");
  if (moving && *moving == 0.0)
    return " (no grain left in the flume at the end" + (lost ? ", " + fixed(*lost, 0) + " ran off" : std::string()) +
           ")";
  return {};
}

bool is_mixture(const ResultCase& c) {
  const auto phi = large_mass_fraction(c.document);
  return phi && *phi > 0.0 && *phi < 1.0;
}

Finding finding(std::string id, std::string statement) {
  Finding f;
  f.id = std::move(id);
  f.statement = std::move(statement);
  return f;
}

}  // namespace

Finding check_runout_grows(const std::vector<ResultCase>& cases) {
  Finding f = finding("runout_grows_with_phi", "Runout (x95) grows with the mass fraction of large grains Φ_L.");
  std::vector<std::pair<double, const ResultCase*>> ordered;
  std::vector<std::string> missing;
  for (const ResultCase& c : cases) {
    const auto phi = large_mass_fraction(c.document);
    if (!phi) continue;
    if (!number_at(c.document, "/runout/x95_m")) {
      missing.push_back(phi_text(c) + emptied_note(c));
      continue;
    }
    ordered.emplace_back(*phi, &c);
  }
  std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> steps;
  bool increasing = true;
  for (std::size_t i = 0; i < ordered.size(); ++i) {
    const double x95_m = *number_at(ordered[i].second->document, "/runout/x95_m");
    std::string step = phi_text(*ordered[i].second) + ": " + fixed(x95_m, 3) + " m";
    if (i > 0) {
      const double previous_m = *number_at(ordered[i - 1].second->document, "/runout/x95_m");
      if (!(x95_m > previous_m) || !(ordered[i].first > ordered[i - 1].first)) {
        increasing = false;
        step += " (not above the previous)";
      }
    }
    steps.push_back(step);
  }
  f.detail = "x95 " + (steps.empty() ? std::string("of no case") : join(steps, " → "));
  if (!missing.empty()) f.detail += "; no x95 for " + join(missing, ", ");
  f.checked = missing.empty() && ordered.size() >= 2;
  f.holds = f.checked && increasing;
  if (ordered.size() < 2 && missing.empty()) f.detail += "; needs two cases with different Φ_L";
  return f;
}

Finding check_large_downstream(const std::vector<ResultCase>& cases) {
  Finding f = finding("large_downstream_of_small",
                      "In the mixtures the large grains' cumulative mass curve lies downstream of the small grains' "
                      "(x at 50 % of each species' mass).");
  std::vector<std::string> parts;
  bool all_downstream = true;
  std::size_t compared = 0;
  for (const ResultCase& c : cases) {
    if (!is_mixture(c)) continue;
    const auto large = cumulative_curve(c.document, "large");
    const auto small = cumulative_curve(c.document, "small");
    const auto x_large_m = large ? x_at_percent(*large, 50.0) : std::nullopt;
    const auto x_small_m = small ? x_at_percent(*small, 50.0) : std::nullopt;
    if (!x_large_m.has_value() || !x_small_m.has_value()) {
      parts.push_back(phi_text(c) + ": no 50 % point for both species");
      all_downstream = false;
      continue;
    }
    ++compared;
    const double large_m = x_large_m.value(), small_m = x_small_m.value();
    const bool downstream = large_m > small_m;
    all_downstream = all_downstream && downstream;
    std::string part = phi_text(c);
    part += ": x50 large " + fixed(large_m, 3) + " m vs small " + fixed(small_m, 3) +
            " m (Δ = " + fixed(large_m - small_m, 3) + " m";
    part += downstream ? ")" : ", not downstream)";
    parts.push_back(std::move(part));
  }
  f.checked = compared > 0;
  f.holds = f.checked && all_downstream;
  f.detail = parts.empty() ? "no mixture among the cases" : join(parts, "; ");
  return f;
}

Finding check_early_energy(const std::vector<ResultCase>& cases, const FindingCriteria& criteria) {
  Finding f = finding("early_energy_of_large_only",
                      "Early on the mean kinetic energy ⟨E_k⟩ of Φ_L = 100 % is far above the other cases' (ratio ≥ " +
                          fixed(criteria.energy_ratio_min, 0) + "; the paper: 50–100).");
  double window_s = criteria.early_window_s;
  for (const ResultCase& c : cases) {
    const std::vector<double> t_s = numbers_at(c.document, "/series/t_s");
    if (!t_s.empty()) window_s = std::min(window_s, t_s.back() / 2.0);
  }
  std::optional<double> large_only_j;
  std::vector<std::pair<std::string, double>> others;
  for (const ResultCase& c : cases) {
    const TimeSeries ek = series_of(c, "/series/kinetic_energy_mean_j");
    double sum_j = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < ek.size(); ++i)
      if (ek.t_s[i] < window_s && ek.values[i]) {
        sum_j += *ek.values[i];
        ++count;
      }
    if (count == 0) continue;
    const double mean_j = sum_j / static_cast<double>(count);
    const auto phi = large_mass_fraction(c.document);
    if (phi && *phi >= criteria.pure_large_min)
      large_only_j = mean_j;
    else
      others.emplace_back(phi_text(c), mean_j);
  }
  std::vector<std::string> parts;
  for (const auto& [name, mean_j] : others) parts.push_back(name + ": " + sci(mean_j) + " J");
  const std::string window = "mean over t < " + fixed(window_s, 2) + " s";
  if (!large_only_j || others.empty()) {
    f.detail = window + "; needs a Φ_L = 100 % case and another (" +
               (large_only_j ? "Φ_L = 100 %: " + sci(*large_only_j) + " J" : std::string("no Φ_L = 100 % case")) +
               (parts.empty() ? "" : "; " + join(parts, ", ")) + ")";
    return f;
  }
  const auto highest =
      std::max_element(others.begin(), others.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  const double ratio =
      highest->second > 0.0 ? *large_only_j / highest->second : std::numeric_limits<double>::infinity();
  f.checked = true;
  f.holds = ratio >= criteria.energy_ratio_min;
  f.detail = window + ": Φ_L = 100 %: " + sci(*large_only_j) + " J; " + join(parts, ", ") +
             "; ratio to the highest other (" + highest->first +
             ") = " + (std::isfinite(ratio) ? fixed(ratio, 1) : std::string("∞"));
  return f;
}

Finding check_coordination(const std::vector<ResultCase>& cases, const FindingCriteria& criteria) {
  Finding f = finding("coordination_drop_and_rise",
                      "Grain–grain Z starts above " + fixed(criteria.initial_z_min, 0) +
                          ", drops toward 0 during the flow (min < " + fixed(criteria.flowing_z_max, 0) +
                          ") and rises during deposition; for Φ_L = 100 % the final Z stays below " +
                          fixed(criteria.final_z_max_large_only, 0) + ".");
  std::vector<std::string> parts;
  bool all_hold = true, any = false;
  for (const ResultCase& c : cases) {
    const TimeSeries z = series_of(c, "/series/coordination_number");
    const auto z0 = first_value(z.values), z_end = last_value(z.values);
    if (!z0 || !z_end) {
      parts.push_back(phi_text(c) + ": no Z series");
      all_hold = false;
      continue;
    }
    any = true;
    std::size_t at_min = 0;
    double z_min = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < z.size(); ++i)
      if (z.values[i] && *z.values[i] < z_min) {
        z_min = *z.values[i];
        at_min = i;
      }
    std::vector<std::string> failed;
    if (!(*z0 > criteria.initial_z_min)) failed.push_back("start ≤ " + fixed(criteria.initial_z_min, 0));
    if (!(z_min < criteria.flowing_z_max)) failed.push_back("min ≥ " + fixed(criteria.flowing_z_max, 0));
    if (!(*z_end - z_min >= criteria.z_rise_min)) failed.push_back("rise < " + fixed(criteria.z_rise_min, 1));
    const auto phi = large_mass_fraction(c.document);
    if (phi && *phi >= criteria.pure_large_min && !(*z_end < criteria.final_z_max_large_only))
      failed.push_back("final ≥ " + fixed(criteria.final_z_max_large_only, 0));
    all_hold = all_hold && failed.empty();
    const auto z_all = series_of(c, "/series/coordination_number_all");
    const auto z_all_0 = first_value(z_all.values), z_all_end = last_value(z_all.values);
    std::string part = phi_text(c) + ": Z " + fixed(*z0, 2) + " → min " + fixed(z_min, 2) +
                       (at_min < z.t_s.size() ? " at " + fixed(z.t_s[at_min], 2) + " s" : std::string()) + " → final " +
                       fixed(*z_end, 2);
    if (z_all_0 && z_all_end) part += " (incl. base " + fixed(*z_all_0, 2) + " → " + fixed(*z_all_end, 2) + ")";
    part += emptied_note(c);
    if (!failed.empty()) part += " [" + join(failed, ", ") + "]";
    parts.push_back(part);
  }
  f.checked = any;
  f.holds = any && all_hold;
  f.detail = parts.empty() ? "no case" : join(parts, "; ");
  return f;
}

Finding check_segregation(const std::vector<ResultCase>& cases, const FindingCriteria& criteria) {
  Finding f = finding(
      "segregation_rises",
      "In the mixtures α rises over time (slowly on the slopes) and approaches 1 during deposition (final α ≥ " +
          fixed(criteria.final_alpha_min, 1) + ").");
  std::vector<std::string> parts;
  bool all_hold = true;
  std::size_t checked = 0;
  for (const ResultCase& c : cases) {
    if (!is_mixture(c)) continue;
    const TimeSeries alpha = series_of(c, "/series/segregation_alpha_mean");
    const TimeSeries alpha_std = series_of(c, "/series/segregation_alpha_std");
    const auto first = first_value(alpha.values);
    std::optional<double> final_alpha = number_at(c.document, "/segregation/alpha_mean");
    if (!final_alpha) final_alpha = last_value(alpha.values);
    if (!first || !final_alpha) {
      parts.push_back(phi_text(c) + ": no α");
      all_hold = false;
      continue;
    }
    ++checked;
    // α at the middle of the run, to show the slow rise on the slopes.
    std::optional<double> middle;
    if (alpha.size() > 0) {
      const double t_mid_s = alpha.t_s[alpha.size() - 1] / 2.0;
      for (std::size_t i = 0; i < alpha.size() && !middle; ++i)
        if (alpha.t_s[i] >= t_mid_s) middle = alpha.values[i];
    }
    std::optional<std::pair<double, double>> widest;  // (std, t) of the largest spread
    for (std::size_t i = 0; i < alpha_std.size(); ++i)
      if (alpha_std.values[i] && (!widest || *alpha_std.values[i] > widest->first))
        widest = std::pair{*alpha_std.values[i], alpha_std.t_s[i]};
    std::vector<std::string> failed;
    if (!(*final_alpha - *first >= criteria.alpha_rise_min))
      failed.push_back("rise < " + fixed(criteria.alpha_rise_min, 2));
    if (!(*final_alpha >= criteria.final_alpha_min)) failed.push_back("final < " + fixed(criteria.final_alpha_min, 1));
    all_hold = all_hold && failed.empty();
    std::string part = phi_text(c) + ": α " + fixed(*first, 3) +
                       (middle ? " → " + fixed(*middle, 3) + " (mid-run)" : std::string()) + " → final " +
                       fixed(*final_alpha, 3);
    if (widest) part += ", largest std " + fixed(widest->first, 3) + " at " + fixed(widest->second, 2) + " s";
    if (!failed.empty()) part += " [" + join(failed, ", ") + "]";
    parts.push_back(part);
  }
  f.checked = checked > 0;
  f.holds = f.checked && all_hold;
  f.detail = parts.empty() ? "no mixture among the cases" : join(parts, "; ");
  return f;
}

std::vector<Finding> check_paper_findings(const std::vector<ResultCase>& cases, const FindingCriteria& criteria) {
  return {check_runout_grows(cases), check_large_downstream(cases), check_early_energy(cases, criteria),
          check_coordination(cases, criteria), check_segregation(cases, criteria)};
}

}  // namespace scree::report
