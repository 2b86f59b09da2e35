#include "report/experiment_document.hpp"

#include <cmath>

#include "core/json_pointer.hpp"

namespace scree::report {

namespace {

void parse_one(const nlohmann::json& object, const std::string& at, ExperimentParse& parse) {
  if (!object.is_object()) {
    parse.errors.push_back({at, "must be an object"});
    return;
  }
  Experiment experiment;
  if (object.contains("name")) {
    if (object["name"].is_string())
      experiment.name = object["name"].get<std::string>();
    else
      parse.errors.push_back({at + "/name", "must be a string"});
  }
  if (object.contains("species")) {
    const nlohmann::json& species = object["species"];
    double large_kg = 0.0, total_kg = 0.0;
    bool valid = species.is_array();
    if (!valid) parse.errors.push_back({at + "/species", "must be an array of species"});
    for (std::size_t i = 0; valid && i < species.size(); ++i) {
      const nlohmann::json& s = species[i];
      const std::string where = at + "/species/" + std::to_string(i);
      if (!s.is_object() || !s.contains("mass_kg") || !s["mass_kg"].is_number() ||
          !(s["mass_kg"].get<double>() >= 0.0)) {
        parse.errors.push_back({where + "/mass_kg", "must be a mass >= 0 (kg)"});
        valid = false;
        break;
      }
      total_kg += s["mass_kg"].get<double>();
      if (s.contains("name") && s["name"] == "large") large_kg += s["mass_kg"].get<double>();
    }
    if (valid && total_kg > 0.0) experiment.mass_fraction_large = large_kg / total_kg;
  }
  if (object.contains("runout_m")) {
    if (object["runout_m"].is_number())
      experiment.runout_m = object["runout_m"].get<double>();
    else
      parse.errors.push_back({at + "/runout_m", "must be a number (m)"});
  }
  const auto deposit = object.find("deposit");
  if (deposit == object.end() || !deposit->is_object()) {
    parse.errors.push_back({at + "/deposit", "must be an object with x_m and cumulative_percent"});
    return;
  }
  const auto x = deposit->find("x_m");
  if (x == deposit->end() || !x->is_array() || x->empty()) {
    parse.errors.push_back({at + "/deposit/x_m", "must be a non-empty array of positions (m)"});
    return;
  }
  for (std::size_t i = 0; i < x->size(); ++i) {
    const nlohmann::json& v = (*x)[i];
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      parse.errors.push_back({at + "/deposit/x_m/" + std::to_string(i), "must be a number (m)"});
      return;
    }
    experiment.x_m.push_back(v.get<double>());
  }
  const auto curves = deposit->find("cumulative_percent");
  if (curves == deposit->end() || !curves->is_object() || curves->empty()) {
    parse.errors.push_back(
        {at + "/deposit/cumulative_percent", "must be an object of curves (\"all\", species names)"});
    return;
  }
  for (const auto& [key, values] : curves->items()) {
    const std::string where = at + "/deposit/cumulative_percent/" + escape_pointer_token(key);
    if (!values.is_array() || values.size() != experiment.x_m.size()) {
      std::string message = "must be an array with one value per x_m (";
      message += std::to_string(experiment.x_m.size());
      message += ')';
      parse.errors.push_back({where, std::move(message)});
      continue;
    }
    svg::Values curve;
    for (const nlohmann::json& v : values) {
      if (v.is_null())
        curve.push_back(std::nullopt);
      else if (v.is_number())
        curve.push_back(v.get<double>());
      else {
        parse.errors.push_back({where, "values must be numbers (%) or null"});
        break;
      }
    }
    experiment.cumulative_percent[key] = std::move(curve);
  }
  parse.experiments.push_back(std::move(experiment));
}

}  // namespace

ExperimentParse parse_experiments(const nlohmann::json& document) {
  ExperimentParse parse;
  if (document.is_array()) {
    for (std::size_t i = 0; i < document.size(); ++i)
      parse_one(document[i], std::string("/").append(std::to_string(i)), parse);
  } else {
    parse_one(document, "", parse);
  }
  if (!parse.errors.empty()) parse.experiments.clear();
  return parse;
}

}  // namespace scree::report
