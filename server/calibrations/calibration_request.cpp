#include "calibrations/calibration_request.hpp"
#include "core/json_pointer.hpp"

#include <cmath>
#include <set>

#include "calibrate/candidates.hpp"
#include "calibrate/experiment.hpp"
#include "spec/job_spec_json.hpp"

namespace scree::server {

namespace {

using nlohmann::json;

struct Parsed {
  json normalised = json::object();
  std::string experiment_name;
  CalibrationInputs inputs;
  FieldErrors errors;
};

void prefixed(FieldErrors& out, const std::string& prefix, const FieldErrors& in) {
  for (const FieldError& e : in) out.push_back({prefix + e.pointer, e.message});
}

// A stored experiment that the workflow can read, or errors at `pointer`.
std::optional<calibrate::MeasuredExperiment> experiment_at(const json& body, const std::string& key,
                                                           const std::string& pointer, const ExperimentLookup& lookup,
                                                           FieldErrors& errors, std::int64_t& id) {
  const auto it = body.find(key);
  if (it == body.end()) {
    errors.push_back({pointer, "is required (the id of a stored experiment, POST /v1/experiments)"});
    return std::nullopt;
  }
  if (!it->is_number_integer() || it->get<std::int64_t>() <= 0) {
    errors.push_back({pointer, "must be a positive integer (an experiment id)"});
    return std::nullopt;
  }
  id = it->get<std::int64_t>();
  const std::optional<json> doc = lookup(id);
  if (!doc) {
    errors.push_back({pointer, "no experiment " + std::to_string(id)});
    return std::nullopt;
  }
  calibrate::ExperimentParse e = calibrate::parse_experiment(*doc);
  if (!e.experiment) {
    for (const FieldError& f : e.errors)
      errors.push_back({pointer, "experiment " + std::to_string(id) + " cannot be calibrated against: " +
                                     (f.pointer.empty() ? "(document)" : f.pointer) + ": " + f.message});
    return std::nullopt;
  }
  return e.experiment;
}

std::optional<JobSpec> spec_at(const json& body, const std::string& key, const std::string& pointer,
                               FieldErrors& errors) {
  const auto it = body.find(key);
  if (it == body.end()) {
    errors.push_back({pointer, "is required (the baseline job spec, schemas/job.schema.json)"});
    return std::nullopt;
  }
  ParseResult parsed = parse_job_spec(*it);
  prefixed(errors, pointer, parsed.errors);
  return parsed.spec;
}

// An integer member in [lo, hi]; `fallback` when absent.
std::int64_t integer_at(const json& body, const std::string& key, std::int64_t lo, std::int64_t hi,
                        std::int64_t fallback, FieldErrors& errors) {
  const auto it = body.find(key);
  if (it == body.end()) return fallback;
  if (!it->is_number_integer() || it->get<std::int64_t>() < lo || it->get<std::int64_t>() > hi) {
    errors.push_back({"/" + key, "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi)});
    return fallback;
  }
  return it->get<std::int64_t>();
}

// /name: the given name, else one from the experiment.
std::string name_at(const json& body, const calibrate::MeasuredExperiment& experiment, std::int64_t experiment_id,
                    FieldErrors& errors) {
  std::string name = "calibration against " +
                     (experiment.name.empty() ? "experiment " + std::to_string(experiment_id) : experiment.name);
  if (const auto it = body.find("name"); it != body.end()) {
    if (!it->is_string() || it->get_ref<const std::string&>().empty() || it->get_ref<const std::string&>().size() > 200)
      errors.push_back({"/name", "must be a string of 1 to 200 characters"});
    else
      name = it->get<std::string>();
  }
  return name;
}

// /candidates: ids of the candidate library, each kept once in the given order (absent: all).
void candidates_at(const json& body, std::vector<std::string>& candidates, FieldErrors& errors) {
  const auto it = body.find("candidates");
  if (it == body.end()) return;
  if (!it->is_array()) {
    errors.push_back({"/candidates", "must be an array of candidate ids"});
    return;
  }
  const std::vector<calibrate::Candidate> library = calibrate::candidate_library();
  std::string ids;
  for (const calibrate::Candidate& c : library) ids += (ids.empty() ? "" : ", ") + c.id;
  std::set<std::string> seen;
  for (std::size_t k = 0; k < it->size(); ++k) {
    const json& c = (*it)[k];
    const std::string pointer = "/candidates/" + std::to_string(k);
    if (!c.is_string()) {
      errors.push_back({pointer, "must be a candidate id (one of " + ids + ")"});
      continue;
    }
    const std::string id = c.get<std::string>();
    bool found = false;
    for (const calibrate::Candidate& l : library) found = found || l.id == id;
    if (!found)
      errors.push_back({pointer, "unknown candidate '" + id + "' (known: " + ids + ")"});
    else if (seen.insert(id).second)
      candidates.push_back(id);
  }
}

// /probe_multiples: 1 to 8 positive numbers (absent: the workflow's default).
void probe_multiples_at(const json& body, std::vector<double>& multiples, FieldErrors& errors) {
  const auto it = body.find("probe_multiples");
  if (it == body.end()) return;
  if (!it->is_array() || it->empty() || it->size() > 8) {
    errors.push_back({"/probe_multiples", "must be an array of 1 to 8 positive numbers (probe steps)"});
    return;
  }
  multiples.clear();
  for (std::size_t k = 0; k < it->size(); ++k) {
    const json& m = (*it)[k];
    if (!m.is_number() || !(m.get<double>() > 0.0) || !std::isfinite(m.get<double>()))
      errors.push_back({"/probe_multiples/" + std::to_string(k), "must be a positive number"});
    else
      multiples.push_back(m.get<double>());
  }
}

// /default_noise: positive numbers overriding members of the workflow's default noise.
void default_noise_at(const json& body, calibrate::DefaultNoise& noise, FieldErrors& errors) {
  const auto it = body.find("default_noise");
  if (it == body.end()) return;
  if (!it->is_object()) {
    errors.push_back({"/default_noise", "must be an object {quantile_m, runout_m, tail_percent, share_percent}"});
    return;
  }
  for (const auto& [key, value] : it->items()) {
    double* target = key == "quantile_m"      ? &noise.quantile_m
                     : key == "runout_m"      ? &noise.runout_m
                     : key == "tail_percent"  ? &noise.tail_percent
                     : key == "share_percent" ? &noise.share_percent
                                              : nullptr;
    if (!target)
      errors.push_back({child_pointer("/default_noise", key), "unknown member"});
    else if (!value.is_number() || !(value.get<double>() > 0.0) || !std::isfinite(value.get<double>()))
      errors.push_back({"/default_noise/" + key, "must be a positive number"});
    else
      *target = value.get<double>();
  }
}

// One {experiment_id, base} of a list: the stored experiment's id, its reading and the base spec.
struct ExperimentAndBase {
  std::int64_t experiment_id = 0;
  calibrate::MeasuredExperiment experiment;
  JobSpec base;
};

// /`key`: at most `most` {experiment_id, base}; errors at /key/k/...
std::vector<ExperimentAndBase> experiments_and_bases_at(const json& body, const std::string& key, std::size_t most,
                                                        const ExperimentLookup& lookup, FieldErrors& errors) {
  std::vector<ExperimentAndBase> out;
  const auto it = body.find(key);
  if (it == body.end()) return out;
  const std::string list_pointer = "/" + key;
  if (!it->is_array() || it->size() > most) {
    errors.push_back({list_pointer, "must be an array of at most " + std::to_string(most) + " {experiment_id, base}"});
    return out;
  }
  for (std::size_t k = 0; k < it->size(); ++k) {
    const json& h = (*it)[k];
    const std::string pointer = list_pointer + "/" + std::to_string(k);
    if (!h.is_object()) {
      errors.push_back({pointer, "must be an object {experiment_id, base}"});
      continue;
    }
    for (const auto& [member, value] : h.items())
      if (member != "experiment_id" && member != "base")
        errors.push_back({child_pointer(pointer, member), "unknown member"});
    ExperimentAndBase item;
    auto e = experiment_at(h, "experiment_id", pointer + "/experiment_id", lookup, errors, item.experiment_id);
    auto s = spec_at(h, "base", pointer + "/base", errors);
    if (e && s) {
      item.experiment = std::move(*e);
      item.base = std::move(*s);
      out.push_back(std::move(item));
    }
  }
  return out;
}

json normalised_list(const std::vector<ExperimentAndBase>& items) {
  json out = json::array();
  for (const ExperimentAndBase& i : items)
    out.push_back({{"experiment_id", i.experiment_id}, {"base", to_json(i.base)}});
  return out;
}

// /holdouts: at most 8 {experiment_id, base}, into `in.holdouts`; returns their normalised form.
json holdouts_at(const json& body, const ExperimentLookup& lookup, CalibrationInputs& in, FieldErrors& errors) {
  const std::vector<ExperimentAndBase> items = experiments_and_bases_at(body, "holdouts", 8, lookup, errors);
  for (const ExperimentAndBase& i : items) in.holdouts.push_back({i.experiment, i.base});
  return normalised_list(items);
}

// /joint: at most 7 further {experiment_id, base} of one joint fit with the request's own
// experiment and base, into `in.cases` (labelled "experiment-ID"); returns their normalised form.
// A candidate parameter whose value differs from /base's is an error at /joint/k/base.
// `first_ok`: the request's own experiment and base were read (else nothing is compared with them).
json joint_at(const json& body, std::int64_t experiment_id, bool first_ok, const ExperimentLookup& lookup,
              CalibrationInputs& in, FieldErrors& errors) {
  const std::size_t errors_before = errors.size();
  const std::vector<ExperimentAndBase> items = experiments_and_bases_at(body, "joint", 7, lookup, errors);
  if (items.empty() || !first_ok || errors.size() != errors_before) return normalised_list(items);
  std::vector<std::string> wanted = {"experiment-" + std::to_string(experiment_id)};
  for (const ExperimentAndBase& i : items) wanted.push_back("experiment-" + std::to_string(i.experiment_id));
  const std::vector<std::string> labels = calibrate::unique_case_labels(wanted);
  std::vector<calibrate::CalibrationCase> cases = {{labels[0], in.experiment, in.base}};
  for (std::size_t k = 0; k < items.size(); ++k) cases.push_back({labels[k + 1], items[k].experiment, items[k].base});
  try {
    calibrate::check_joint_cases(cases, calibrate::candidate_library());
    in.cases = std::move(cases);
  } catch (const InvalidInput& e) {
    // "/cases/0/..." is the request's own base, "/cases/k/..." its /joint/k-1.
    for (const FieldError& f : e.errors()) {
      const std::size_t index_end = f.pointer.find('/', 7);
      const std::size_t k = std::stoul(f.pointer.substr(7, index_end - 7));
      const std::string rest = index_end == std::string::npos ? "" : f.pointer.substr(index_end);
      errors.push_back({k == 0 ? rest : "/joint/" + std::to_string(k - 1) + rest, f.message});
    }
  }
  return normalised_list(items);
}

// The request with every default written out.
json normalised_request(const std::string& name, std::int64_t experiment_id, const CalibrationInputs& in,
                        const json& holdouts, const json& joint) {
  const calibrate::WorkflowOptions& o = in.options;
  return {{"name", name},
          {"experiment_id", experiment_id},
          {"base", to_json(in.base)},
          {"candidates", o.candidates},
          {"seeds", o.seeds},
          {"first_seed", o.first_seed},
          {"validation_seed", o.validation_seed},
          {"probe_multiples", o.probe_multiples},
          {"design_levels", o.design_levels},
          {"existing_levels", o.existing_levels},
          {"default_noise",
           {{"quantile_m", o.default_noise.quantile_m},
            {"runout_m", o.default_noise.runout_m},
            {"tail_percent", o.default_noise.tail_percent},
            {"share_percent", o.default_noise.share_percent}}},
          {"holdouts", holdouts},
          {"joint", joint}};
}

Parsed parse(const json& body, const ExperimentLookup& lookup) {
  Parsed p;
  FieldErrors& errors = p.errors;
  if (!body.is_object()) {
    errors.push_back({"", "must be an object {experiment_id, base, ...}"});
    return p;
  }
  static const std::set<std::string> known = {"name",
                                              "experiment_id",
                                              "base",
                                              "candidates",
                                              "seeds",
                                              "first_seed",
                                              "validation_seed",
                                              "probe_multiples",
                                              "design_levels",
                                              "existing_levels",
                                              "default_noise",
                                              "holdouts",
                                              "joint"};
  for (const auto& [key, value] : body.items())
    if (!known.contains(key)) errors.push_back({child_pointer("", key), "unknown member"});

  CalibrationInputs& in = p.inputs;
  std::int64_t experiment_id = 0;
  const auto experiment = experiment_at(body, "experiment_id", "/experiment_id", lookup, errors, experiment_id);
  if (experiment) in.experiment = *experiment;
  const auto base = spec_at(body, "base", "/base", errors);
  if (base) in.base = *base;
  p.experiment_name = in.experiment.name;
  const std::string name = name_at(body, in.experiment, experiment_id, errors);

  calibrate::WorkflowOptions& o = in.options;
  candidates_at(body, o.candidates, errors);
  o.seeds = static_cast<std::size_t>(integer_at(body, "seeds", 2, 32, 6, errors));
  o.first_seed = static_cast<std::uint64_t>(integer_at(body, "first_seed", 0, 1LL << 53, 1001, errors));
  o.validation_seed = static_cast<std::uint64_t>(integer_at(body, "validation_seed", 0, 1LL << 53, 9001, errors));
  o.design_levels = static_cast<std::size_t>(integer_at(body, "design_levels", 2, 9, 5, errors));
  o.existing_levels = static_cast<std::size_t>(integer_at(body, "existing_levels", 1, 5, 3, errors));
  probe_multiples_at(body, o.probe_multiples, errors);
  default_noise_at(body, o.default_noise, errors);
  const json holdouts = holdouts_at(body, lookup, in, errors);
  const json joint = joint_at(body, experiment_id, experiment && base, lookup, in, errors);
  if (errors.empty()) p.normalised = normalised_request(name, experiment_id, in, holdouts, joint);
  return p;
}

}  // namespace

CalibrationRequestParse parse_calibration_request(const nlohmann::json& body, const ExperimentLookup& experiments) {
  Parsed p = parse(body, experiments);
  CalibrationRequestParse out;
  out.errors = std::move(p.errors);
  out.experiment_name = p.experiment_name;
  if (out.errors.empty()) out.normalised = std::move(p.normalised);
  return out;
}

CalibrationInputs calibration_inputs(const nlohmann::json& normalised, const ExperimentLookup& experiments) {
  Parsed p = parse(normalised, experiments);
  throw_if_any(std::move(p.errors));
  return std::move(p.inputs);
}

}  // namespace scree::server
