#include "report/result_view.hpp"

#include <algorithm>
#include <cmath>

#include "report/svg_text.hpp"

namespace scree::report {

namespace {

const nlohmann::json* find(const nlohmann::json& document, std::string_view pointer) {
  try {
    const nlohmann::json::json_pointer p{std::string(pointer)};
    return document.contains(p) ? &document.at(p) : nullptr;
  } catch (const nlohmann::json::exception&) {
    return nullptr;  // a malformed pointer or a path through a non-container reads as missing
  }
}

std::optional<double> finite_number(const nlohmann::json& value) {
  if (!value.is_number()) return std::nullopt;
  const double number = value.get<double>();
  return std::isfinite(number) ? std::optional<double>(number) : std::nullopt;
}

}  // namespace

std::optional<double> large_mass_fraction(const nlohmann::json& result) {
  const nlohmann::json* species = find(result, "/spec/species");
  if (!species || !species->is_array() || species->empty()) return std::nullopt;
  double large_kg = 0.0, total_kg = 0.0;
  for (const nlohmann::json& s : *species) {
    const std::optional<double> mass_kg =
        s.is_object() && s.contains("mass_kg") ? finite_number(s["mass_kg"]) : std::nullopt;
    if (!mass_kg) return std::nullopt;
    total_kg += *mass_kg;
    if (s.contains("name") && s["name"] == "large") large_kg += *mass_kg;
  }
  if (!(total_kg > 0.0)) return std::nullopt;
  return large_kg / total_kg;
}

std::string format_percent(double percent) {
  std::string text = svg::format_fixed(percent, 1);
  if (text.size() > 2 && text.compare(text.size() - 2, 2, ".0") == 0) text.resize(text.size() - 2);
  return text;
}

std::string case_label(const nlohmann::json& result) {
  const nlohmann::json* name = find(result, "/spec/name");
  std::string label = name && name->is_string() && !name->get<std::string>().empty() ? name->get<std::string>() : "run";
  if (const auto phi = large_mass_fraction(result)) label += " (Φ_L = " + format_percent(100.0 * *phi) + " %)";
  return label;
}

std::vector<ResultCase> make_cases(std::vector<nlohmann::json> results, const std::vector<std::string>& sources) {
  std::vector<ResultCase> cases;
  for (std::size_t i = 0; i < results.size(); ++i) {
    std::string label = case_label(results[i]);
    cases.push_back({std::move(label), std::move(results[i]), i < sources.size() ? sources[i] : std::string()});
  }
  std::stable_sort(cases.begin(), cases.end(), [](const ResultCase& a, const ResultCase& b) {
    const auto pa = large_mass_fraction(a.document), pb = large_mass_fraction(b.document);
    if (pa && pb) return *pa < *pb;
    return pa.has_value() && !pb.has_value();
  });
  return cases;
}

std::optional<double> number_at(const nlohmann::json& document, std::string_view pointer) {
  const nlohmann::json* value = find(document, pointer);
  return value ? finite_number(*value) : std::nullopt;
}

svg::Values values_at(const nlohmann::json& document, std::string_view pointer) {
  svg::Values values;
  const nlohmann::json* array = find(document, pointer);
  if (!array || !array->is_array()) return values;
  for (const nlohmann::json& v : *array) values.push_back(finite_number(v));
  return values;
}

std::vector<double> numbers_at(const nlohmann::json& document, std::string_view pointer) {
  std::vector<double> numbers;
  for (const auto& v : values_at(document, pointer)) {
    if (!v) return {};
    numbers.push_back(*v);
  }
  return numbers;
}

std::optional<CumulativeCurve> cumulative_curve(const nlohmann::json& result, std::string_view key) {
  const std::vector<double> edges_m = numbers_at(result, "/deposit/bin_edges_m");
  const svg::Values percent = values_at(result, "/deposit/cumulative_percent/" + std::string(key));
  if (edges_m.size() < 2 || percent.size() + 1 != edges_m.size()) return std::nullopt;
  CumulativeCurve curve;
  const std::optional<double> upstream_kg = number_at(result, "/deposit/mass_upstream_kg");
  if (upstream_kg && *upstream_kg == 0.0) {
    curve.x_m.push_back(edges_m.front());
    curve.percent.push_back(0.0);
  }
  for (std::size_t b = 0; b < percent.size(); ++b) {
    curve.x_m.push_back(edges_m[b + 1]);
    curve.percent.push_back(percent[b]);
  }
  return curve;
}

std::optional<double> x_at_percent(const CumulativeCurve& curve, double percent) {
  std::optional<std::pair<double, double>> previous;  // (x, P) of the last point with a value
  for (std::size_t i = 0; i < std::min(curve.x_m.size(), curve.percent.size()); ++i) {
    if (!curve.percent[i]) continue;
    const double x = curve.x_m[i], p = *curve.percent[i];
    if (p >= percent) {
      if (!previous || p == previous->second) return x;
      const double f = (percent - previous->second) / (p - previous->second);
      return previous->first + std::clamp(f, 0.0, 1.0) * (x - previous->first);
    }
    previous = std::pair{x, p};
  }
  return std::nullopt;
}

}  // namespace scree::report
