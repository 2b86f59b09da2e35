#include "api/experiment_validation.hpp"
#include "core/json_pointer.hpp"

#include <cmath>
#include <set>
#include <string>

#include "spec/job_spec_json.hpp"

namespace scree::server {

namespace {

bool is_date(const std::string& s) {
  if (s.size() != 10 || s[4] != '-' || s[7] != '-') return false;
  for (std::size_t i : {0, 1, 2, 3, 5, 6, 8, 9})
    if (s[i] < '0' || s[i] > '9') return false;
  const int month = std::stoi(s.substr(5, 2)), day = std::stoi(s.substr(8, 2));
  return month >= 1 && month <= 12 && day >= 1 && day <= 31;
}

bool finite_number(const nlohmann::json& v) { return v.is_number() && std::isfinite(v.get<double>()); }

void check_string(const nlohmann::json& doc, const char* key, FieldErrors& errors) {
  const std::string p = std::string("/") + key;
  if (!doc.contains(key))
    errors.push_back({p, "is required"});
  else if (!doc[key].is_string() || doc[key].get<std::string>().empty())
    errors.push_back({p, "must be a non-empty string"});
}

void check_deposit(const nlohmann::json& d, const std::string& at, const std::set<std::string>& species,
                   FieldErrors& errors) {
  if (!d.is_object()) {
    errors.push_back({at, "must be an object with x_m and cumulative_percent"});
    return;
  }
  for (const auto& [k, v] : d.items())
    if (k != "x_m" && k != "cumulative_percent") errors.push_back({child_pointer(at, k), "is not a deposit field"});
  std::size_t n = 0;
  if (!d.contains("x_m")) {
    errors.push_back({at + "/x_m", "is required"});
  } else if (!d["x_m"].is_array() || d["x_m"].size() < 2) {
    errors.push_back({at + "/x_m", "must be an array of at least 2 numbers (m)"});
  } else {
    n = d["x_m"].size();
    for (std::size_t i = 0; i < n; ++i) {
      const auto& v = d["x_m"][i];
      const std::string p = at + "/x_m/" + std::to_string(i);
      if (!finite_number(v))
        errors.push_back({p, "must be a number (m)"});
      else if (i > 0 && finite_number(d["x_m"][i - 1]) && v.get<double>() <= d["x_m"][i - 1].get<double>())
        errors.push_back({p, "must be greater than the previous bin edge (x_m increases strictly)"});
    }
  }
  if (!d.contains("cumulative_percent")) {
    errors.push_back({at + "/cumulative_percent", "is required"});
    return;
  }
  const auto& cum = d["cumulative_percent"];
  if (!cum.is_object()) {
    errors.push_back({at + "/cumulative_percent", "must be an object of curves (all, <species>)"});
    return;
  }
  if (!cum.contains("all")) errors.push_back({at + "/cumulative_percent/all", "is required"});
  for (const auto& [name, curve] : cum.items()) {
    const std::string p = child_pointer(at + "/cumulative_percent", name);
    if (name != "all" && !species.count(name)) {
      errors.push_back({p, "is neither 'all' nor a species of this experiment"});
      continue;
    }
    if (!curve.is_array()) {
      errors.push_back({p, "must be an array of percentages"});
      continue;
    }
    if (n && curve.size() != n)
      errors.push_back(
          {p, "must have one value per x_m (" + std::to_string(n) + "), has " + std::to_string(curve.size())});
    for (std::size_t i = 0; i < curve.size(); ++i) {
      const auto& v = curve[i];
      const std::string pi = p + "/" + std::to_string(i);
      if (!finite_number(v) || v.get<double>() < 0.0 || v.get<double>() > 100.0)
        errors.push_back({pi, "must be a percentage from 0 to 100"});
      else if (i > 0 && finite_number(curve[i - 1]) && v.get<double>() < curve[i - 1].get<double>() - 1e-9)
        errors.push_back({pi, "must not be below the previous value (the curve is cumulative)"});
    }
  }
}

}  // namespace

FieldErrors validate_experiment(const nlohmann::json& doc) {
  FieldErrors errors;
  if (!doc.is_object()) return {{"", "must be a JSON object"}};
  static const std::set<std::string> kKeys = {"$schema", "name",    "lab",      "date",    "material", "flume",
                                              "species", "deposit", "runout_m", "repeats", "notes",    "photos"};
  for (const auto& [k, v] : doc.items())
    if (!kKeys.count(k)) errors.push_back({child_pointer("", k), "is not an experiment field"});
  check_string(doc, "name", errors);
  check_string(doc, "lab", errors);
  if (!doc.contains("date"))
    errors.push_back({"/date", "is required"});
  else if (!doc["date"].is_string() || !is_date(doc["date"].get<std::string>()))
    errors.push_back({"/date", "must be a date YYYY-MM-DD"});
  if (!doc.contains("flume")) errors.push_back({"/flume", "is required"});

  // flume, species and material mean what they mean in a job spec: let its parser check them.
  nlohmann::json job = nlohmann::json::object();
  for (const char* k : {"flume", "species", "material"})
    if (doc.contains(k)) job[k] = doc[k];
  for (const FieldError& e : parse_job_spec(job).errors)
    if (e.pointer.rfind("/flume", 0) == 0 || e.pointer.rfind("/species", 0) == 0 ||
        e.pointer.rfind("/material", 0) == 0)
      errors.push_back(e);
  std::set<std::string> species;
  if (doc.contains("species") && doc["species"].is_array())
    for (const auto& s : doc["species"])
      if (s.is_object() && s.contains("name") && s["name"].is_string()) species.insert(s["name"].get<std::string>());

  if (!doc.contains("deposit"))
    errors.push_back({"/deposit", "is required"});
  else
    check_deposit(doc["deposit"], "/deposit", species, errors);
  if (!doc.contains("runout_m"))
    errors.push_back({"/runout_m", "is required"});
  else if (!finite_number(doc["runout_m"]))
    errors.push_back({"/runout_m", "must be a number (m)"});
  if (doc.contains("repeats")) {
    if (!doc["repeats"].is_array())
      errors.push_back({"/repeats", "must be an array of deposit objects"});
    else
      for (std::size_t i = 0; i < doc["repeats"].size(); ++i)
        check_deposit(doc["repeats"][i], "/repeats/" + std::to_string(i), species, errors);
  }
  if (doc.contains("notes") && !doc["notes"].is_string()) errors.push_back({"/notes", "must be a string"});
  if (doc.contains("photos")) {
    if (!doc["photos"].is_array())
      errors.push_back({"/photos", "must be an array of strings"});
    else
      for (std::size_t i = 0; i < doc["photos"].size(); ++i)
        if (!doc["photos"][i].is_string()) errors.push_back({"/photos/" + std::to_string(i), "must be a string"});
  }
  return errors;
}

}  // namespace scree::server
