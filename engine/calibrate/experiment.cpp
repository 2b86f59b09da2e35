#include "calibrate/experiment.hpp"
#include "core/json_pointer.hpp"

#include <cmath>

namespace scree::calibrate {
namespace {

bool finite_number(const nlohmann::json& v) { return v.is_number() && std::isfinite(v.get<double>()); }

std::optional<DepositCurves> parse_deposit(const nlohmann::json* d, const std::string& pointer, FieldErrors& errors) {
  if (d == nullptr) {
    errors.push_back({pointer, "required"});
    return std::nullopt;
  }
  if (!d->is_object()) {
    errors.push_back({pointer, "must be an object"});
    return std::nullopt;
  }
  const std::size_t before = errors.size();
  DepositCurves out;
  const auto x = d->find("x_m");
  if (x == d->end() || !x->is_array() || x->size() < 2) {
    errors.push_back({pointer + "/x_m", "must be an array of at least 2 numbers"});
  } else {
    for (std::size_t k = 0; k < x->size(); ++k) {
      if (!finite_number((*x)[k])) {
        errors.push_back({pointer + "/x_m/" + std::to_string(k), "must be a finite number"});
        continue;
      }
      const double v = (*x)[k].get<double>();
      if (!out.x_m.empty() && !(v > out.x_m.back()))
        errors.push_back({pointer + "/x_m/" + std::to_string(k), "must be greater than the previous x_m"});
      out.x_m.push_back(v);
    }
  }
  const auto curves = d->find("cumulative_percent");
  if (curves == d->end() || !curves->is_object()) {
    errors.push_back({pointer + "/cumulative_percent", "must be an object of curves"});
  } else {
    if (!curves->contains("all")) errors.push_back({pointer + "/cumulative_percent/all", "required"});
    for (const auto& [name, c] : curves->items()) {
      const std::string cp = child_pointer(pointer + "/cumulative_percent", name);
      if (!c.is_array() || (x != d->end() && x->is_array() && c.size() != x->size())) {
        errors.push_back({cp, "must be an array as long as x_m"});
        continue;
      }
      std::vector<double> values;
      for (std::size_t k = 0; k < c.size(); ++k) {
        const std::string ep = cp + "/" + std::to_string(k);
        if (!finite_number(c[k]) || c[k].get<double>() < 0.0 || c[k].get<double>() > 100.0) {
          errors.push_back({ep, "must be a number in [0, 100]"});
          continue;
        }
        const double v = c[k].get<double>();
        if (!values.empty() && v < values.back()) errors.push_back({ep, "must not be below the previous value"});
        values.push_back(v);
      }
      out.cumulative_percent[name] = std::move(values);
    }
  }
  if (errors.size() != before) return std::nullopt;
  return out;
}

}  // namespace

ExperimentParse parse_experiment(const nlohmann::json& doc) {
  ExperimentParse result;
  if (!doc.is_object()) {
    result.errors.push_back({"", "must be an object"});
    return result;
  }
  MeasuredExperiment e;
  e.name = "experiment";
  if (const auto name = doc.find("name"); name != doc.end()) {
    if (name->is_string())
      e.name = name->get<std::string>();
    else
      result.errors.push_back({"/name", "must be a string"});
  }
  const auto deposit = doc.find("deposit");
  auto d = parse_deposit(deposit == doc.end() ? nullptr : &*deposit, "/deposit", result.errors);
  const auto runout = doc.find("runout_m");
  if (runout == doc.end() || !finite_number(*runout))
    result.errors.push_back({"/runout_m", "must be a finite number (m)"});
  else
    e.runout_m = runout->get<double>();
  if (const auto reps = doc.find("repeats"); reps != doc.end()) {
    if (!reps->is_array()) {
      result.errors.push_back({"/repeats", "must be an array of deposits"});
    } else {
      for (std::size_t k = 0; k < reps->size(); ++k)
        if (auto r = parse_deposit(&(*reps)[k], "/repeats/" + std::to_string(k), result.errors))
          e.repeats.push_back(*r);
    }
  }
  if (!result.errors.empty() || !d) return result;
  e.deposit = std::move(*d);
  e.deposit.runout_m = e.runout_m;
  result.experiment = std::move(e);
  return result;
}

}  // namespace scree::calibrate
