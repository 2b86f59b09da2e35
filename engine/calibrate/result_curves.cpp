#include "calibrate/result_curves.hpp"

#include <stdexcept>

namespace scree::calibrate {
namespace {

double sum_of(const nlohmann::json& values) {
  double s = 0.0;
  if (values.is_array())
    for (const auto& v : values)
      if (v.is_number()) s += v.get<double>();
  return s;
}

double number_or(const nlohmann::json& object, const char* key, double fallback) {
  if (!object.is_object()) return fallback;
  const auto it = object.find(key);
  return it != object.end() && it->is_number() ? it->get<double>() : fallback;
}

}  // namespace

DepositCurves deposit_curves_from_result(const nlohmann::json& result) {
  const auto deposit = result.find("deposit");
  if (deposit == result.end() || !deposit->is_object()) throw std::runtime_error("the result has no deposit profile");
  DepositCurves out;
  if (const auto edges = deposit->find("bin_edges_m"); edges != deposit->end() && edges->is_array())
    for (const auto& x : *edges) out.x_m.push_back(x.get<double>());
  const nlohmann::json stats = result.value("stats", nlohmann::json::object());
  const nlohmann::json lost_by_species = stats.value("lost_mass_by_species_kg", nlohmann::json::object());
  const nlohmann::json masses = deposit->value("mass_kg", nlohmann::json::object());
  const double upstream_kg = number_or(*deposit, "mass_upstream_kg", 0.0);
  const double downstream_kg = number_or(*deposit, "mass_downstream_kg", 0.0);
  if (out.x_m.size() >= 2) {
    if (const auto cum = deposit->find("cumulative_percent"); cum != deposit->end() && cum->is_object()) {
      for (const auto& [name, values] : cum->items()) {
        if (!values.is_array() || values.empty()) continue;
        // The share of the curve's released mass that is still in the deposit.
        const double kept_kg =
            sum_of(masses.value(name, nlohmann::json::array())) + (name == "all" ? upstream_kg + downstream_kg : 0.0);
        const double lost_kg =
            name == "all" ? number_or(stats, "lost_mass_kg", 0.0) : number_or(lost_by_species, name.c_str(), 0.0);
        const double kept = kept_kg + lost_kg > 0.0 ? kept_kg / (kept_kg + lost_kg) : 1.0;
        std::vector<double> curve = {0.0};
        for (const auto& v : values) curve.push_back(kept * (v.is_number() ? v.get<double>() : 0.0));
        if (curve.size() != out.x_m.size())
          throw std::runtime_error("deposit curve '" + name + "' does not match the bins");
        out.cumulative_percent[name] = std::move(curve);
      }
    }
  }
  const auto runout = result.find("runout");
  if (runout != result.end() && runout->is_object() && runout->contains("front_x_m") &&
      (*runout)["front_x_m"].is_number())
    out.runout_m = (*runout)["front_x_m"].get<double>();
  return out;
}

}  // namespace scree::calibrate
