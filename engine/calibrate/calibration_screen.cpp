// Steps 1-5 of the workflow (docs/calibration.md): the baseline and its noise, the candidates'
// signatures, the screen and the candidate table. The calibration steps are in
// calibration_fit.cpp.
#include <algorithm>
#include <cmath>

#include "calibrate/calibration_run.hpp"
#include "spec/job_spec_json.hpp"

namespace scree::calibrate {
namespace {

std::vector<std::uint64_t> seed_list(std::uint64_t first, std::size_t count) {
  std::vector<std::uint64_t> s;
  for (std::size_t k = 0; k < count; ++k) s.push_back(first + k);
  return s;
}

// The case's curves; its quantile levels are set once the baseline has run (censor_levels).
LayoutCase layout_case(const std::string& label, const MeasuredExperiment& e, const JobSpec& base) {
  LayoutCase lc{label, {"all"}, "", 0, {}};
  double coarse_d = -1.0;
  // One species: its curve is the all-mass curve; counted twice, every gap would weigh double.
  if (base.species.size() >= 2) {
    for (const SpeciesSpec& s : base.species) {
      if (!e.deposit.cumulative_percent.contains(s.name)) continue;
      lc.curves.push_back(s.name);
      if (s.diameter_max_m > coarse_d) {
        coarse_d = s.diameter_max_m;
        lc.coarse_species = s.name;
      }
    }
    if (lc.curves.size() < 3) lc.coarse_species.clear();  // the front-tail feature needs two species
  }
  return lc;
}

std::vector<std::string> joint_labels(const std::vector<CalibrationCase>& cases,
                                      const std::vector<Candidate>& library) {
  if (cases.empty()) throw InvalidInput(FieldErrors{{"/cases", "a calibration needs at least one experiment"}});
  if (cases.size() == 1) return {};
  check_joint_cases(cases, library);
  std::vector<std::string> labels;
  for (const CalibrationCase& c : cases) labels.push_back(c.label);
  return labels;
}

std::vector<JobSpec> normalised_bases(const std::vector<CalibrationCase>& cases) {
  std::vector<JobSpec> out;
  for (const CalibrationCase& c : cases) out.push_back(normalised_for_candidates(c.base));
  return out;
}

Eigen::VectorXd default_sigma(const ObservableLayout& l, const DefaultNoise& d) {
  Eigen::VectorXd s(static_cast<Eigen::Index>(l.size()));
  for (std::size_t i = 0; i < l.size(); ++i)
    s[static_cast<Eigen::Index>(i)] = l.kinds[i] == ObservableKind::runout          ? d.runout_m
                                      : l.kinds[i] == ObservableKind::front_tail    ? d.tail_percent
                                      : l.kinds[i] == ObservableKind::share_on_grid ? d.share_percent
                                                                                    : d.quantile_m;
  return s;
}

// The measured repeats' observables, one row per repeat (none below two repeats).
Eigen::MatrixXd observe_repeats(const ObservableLayout& layout, const MeasuredExperiment& e) {
  const auto n = static_cast<Eigen::Index>(layout.size());
  Eigen::MatrixXd y(0, n);
  if (e.repeats.size() < 2) return y;
  y.resize(static_cast<Eigen::Index>(e.repeats.size()), n);
  for (std::size_t k = 0; k < e.repeats.size(); ++k) {
    DepositCurves r = e.repeats[k];
    r.runout_m = e.runout_m;
    y.row(static_cast<Eigen::Index>(k)) = observe(layout, r).transpose();
  }
  return y;
}

}  // namespace

Eigen::MatrixXd observe_all(const ObservableLayout& layout, const std::vector<DepositCurves>& runs) {
  Eigen::MatrixXd y(static_cast<Eigen::Index>(runs.size()), static_cast<Eigen::Index>(layout.size()));
  for (std::size_t k = 0; k < runs.size(); ++k)
    y.row(static_cast<Eigen::Index>(k)) = observe(layout, runs[k]).transpose();
  return y;
}

CalibrationRun::CalibrationRun(const std::vector<CalibrationCase>& cases, const BatchSimulator& simulator,
                               const WorkflowOptions& options, std::vector<Candidate> library)
    : labels_(joint_labels(cases, library)),
      case_bases_(normalised_bases(cases)),
      experiment_(labels_.empty() ? cases[0].experiment : joint_experiment(cases)),
      options_(options),
      library_(std::move(library)),
      base_(case_bases_[0]),
      sims_(simulator),
      calibrated_(base_) {
  rep_.command = options.command;
  rep_.level = options.level;
  rep_.experiment_name = experiment_.name;
  rep_.base_spec = to_json(cases[0].base);
  std::vector<LayoutCase> layout_cases;
  for (std::size_t k = 0; k < cases.size(); ++k)
    layout_cases.push_back(layout_case(labels_.empty() ? "" : labels_[k], cases[k].experiment, case_bases_[k]));
  for (std::size_t k = 0; k < labels_.size(); ++k)
    rep_.cases.push_back({labels_[k], cases[k].experiment.name, to_json(cases[k].base), nullptr});
  rep_.seeds = seed_list(options.first_seed, std::max<std::size_t>(options.seeds, 2));
  rep_.validation_seeds = seed_list(options.validation_seed, rep_.seeds.size());

  stage("baseline");
  baseline_runs_ = simulate(with_seeds(base_, rep_.seeds));
  // The quantile levels the measurement and every baseline run reach within the grid; the others
  // are observed as the curve's share on the grid (observables_vector.hpp).
  std::vector<const DepositCurves*> ends = {&experiment_.deposit};
  for (const DepositCurves& r : baseline_runs_) ends.push_back(&r);
  for (LayoutCase& lc : layout_cases) censor_levels(lc, experiment_.deposit.x_m, ends, case_prefix(lc.label));
  rep_.layout = make_layout(experiment_.deposit.x_m, std::move(layout_cases));
  n_ = static_cast<Eigen::Index>(rep_.layout.size());
  y_base_ = observe_all(rep_.layout, baseline_runs_);
  rep_.measured = observe(rep_.layout, experiment_.deposit);
  measure_noise(cases);
}

// Step 2: the noise model from the baseline seeds and each case's measured repeats, each case in
// its own block (a joint fit's cases have each their own repeats).
void CalibrationRun::measure_noise(const std::vector<CalibrationCase>& cases) {
  sigma_default_ = default_sigma(rep_.layout, options_.default_noise);
  const std::vector<Eigen::Index> blocks = rep_.layout.noise_blocks();
  Eigen::Index at = 0;
  bool all_repeated = true;
  for (std::size_t k = 0; k < rep_.layout.cases.size(); ++k) {
    const LayoutCase& lc = rep_.layout.cases[k];
    LayoutCase unlabelled = lc;
    unlabelled.label.clear();
    const ObservableLayout own = make_layout(rep_.layout.grid_x_m, std::vector<LayoutCase>{unlabelled});
    y_repeats_.push_back(observe_repeats(own, cases[k].experiment));
    const Eigen::MatrixXd& y = y_repeats_.back();
    if (y.rows() >= 2) {
      // Observables the repeats cannot inform (the runout: repeats carry no runout) keep the default.
      const Eigen::RowVectorXd mean = y.colwise().mean();
      for (Eigen::Index i = 0; i < y.cols(); ++i)
        if ((y.col(i).array() - mean[i]).abs().maxCoeff() > 0.0) sigma_default_[at + i] = 0.0;
    } else {
      all_repeated = false;
    }
    at += static_cast<Eigen::Index>(lc.observables);
  }
  noise_ = make_noise_model(y_base_, y_repeats_, sigma_default_, blocks);
  rep_.noise_source = noise_.source;
  rep_.noise_default_flagged = !all_repeated;
  rep_.shrinkage = noise_.shrinkage;
  rep_.baseline_mean = noise_.mean;
  rep_.sigma = noise_.sigma();
  rep_.residual_whitened = noise_.whiten(Eigen::VectorXd(rep_.measured - noise_.mean));
}

void CalibrationRun::stage(const char* name) const {
  if (options_.on_stage) options_.on_stage(name);
}

std::vector<DepositCurves> CalibrationRun::simulate(const std::vector<JobSpec>& specs) {
  if (labels_.empty()) return sims_.run(specs);
  std::vector<JobSpec> per_case;
  for (const JobSpec& s : specs)
    for (std::size_t k = 0; k < case_bases_.size(); ++k)
      per_case.push_back(transplant(s, base_, case_bases_[k], k, library_));
  const std::vector<DepositCurves> runs = sims_.run(per_case);
  std::vector<DepositCurves> merged;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    std::vector<const DepositCurves*> parts;
    for (std::size_t k = 0; k < case_bases_.size(); ++k) parts.push_back(&runs[i * case_bases_.size() + k]);
    merged.push_back(merge_deposits(labels_, parts));
  }
  return merged;
}

void CalibrationRun::measure_signatures() {
  // Paired runs with common seeds: a missing candidate at several probe changes, an existing
  // parameter at one.
  std::vector<JobSpec> probe_specs;
  std::vector<std::vector<double>> probe_changes(library_.size());
  for (std::size_t k = 0; k < library_.size(); ++k) {
    const Candidate& c = library_[k];
    const double v0 = c.get(base_, base_);
    const double direction = v0 + c.probe_step > c.max_value ? -1.0 : 1.0;
    const bool is_existing = c.active_in(base_);
    for (double m : options_.probe_multiples) {
      const double v = std::clamp(v0 + direction * m * c.probe_step, c.min_value, c.max_value);
      const double change = v - v0;
      if (change == 0.0 ||
          std::find(probe_changes[k].begin(), probe_changes[k].end(), change) != probe_changes[k].end())
        continue;
      probe_changes[k].push_back(change);
      JobSpec s = base_;
      c.set(s, base_, v);
      for (JobSpec& p : with_seeds(s, rep_.seeds)) probe_specs.push_back(std::move(p));
      if (is_existing) break;
    }
    if (probe_changes[k].empty()) probe_changes[k].push_back(direction * c.probe_step);  // degenerate range
  }
  stage("signatures");
  const std::vector<DepositCurves> probe_runs = simulate(probe_specs);
  const std::size_t per_point = rep_.seeds.size();
  std::size_t at = 0;
  for (std::size_t k = 0; k < library_.size(); ++k) {
    Parameter p;
    p.candidate = &library_[k];
    p.base_value = library_[k].get(base_, base_);
    p.bounds = {library_[k].min_value - p.base_value, library_[k].max_value - p.base_value};
    CandidateResponse resp;
    for (double change : probe_changes[k]) {
      Eigen::RowVectorXd mean_change = Eigen::RowVectorXd::Zero(n_);
      const double v = p.base_value + change;
      if (v >= library_[k].min_value && v <= library_[k].max_value) {  // else: the degenerate range, no runs
        const std::vector<DepositCurves> runs(probe_runs.begin() + static_cast<std::ptrdiff_t>(at),
                                              probe_runs.begin() + static_cast<std::ptrdiff_t>(at + per_point));
        mean_change = (observe_all(rep_.layout, runs) - y_base_).colwise().mean();
        at += per_point;
      }
      resp.changes.push_back(change);
      resp.deltas.push_back(noise_.whiten(Eigen::VectorXd(mean_change.transpose())));
      if (resp.changes.size() == 1) p.signature = mean_change.transpose() / change;
    }
    p.whitened = noise_.whiten(p.signature);
    if (library_[k].active_in(base_)) {
      existing_.push_back(p);
    } else {
      missing_.push_back(p);
      responses_.push_back(std::move(resp));
    }
  }
}

NullCalibration CalibrationRun::calibrated_null() const {
  // The critical values under the estimated noise (parametric bootstrap, noise_model.hpp), with
  // the raw signatures per unit: each replicate whitens them with its own C.
  NullModelInput null_in;
  null_in.existing.resize(n_, static_cast<Eigen::Index>(existing_.size()));
  for (std::size_t k = 0; k < existing_.size(); ++k)
    null_in.existing.col(static_cast<Eigen::Index>(k)) = existing_[k].signature;
  null_in.candidates.resize(n_, static_cast<Eigen::Index>(missing_.size()));
  for (std::size_t k = 0; k < missing_.size(); ++k) {
    null_in.candidates.col(static_cast<Eigen::Index>(k)) = missing_[k].signature;
    null_in.candidate_lo.push_back(missing_[k].bounds.lo);
    null_in.candidate_hi.push_back(missing_[k].bounds.hi);
  }
  null_in.level = options_.level;
  null_in.seed = options_.first_seed;
  return calibrate_null(noise_, null_in);
}

void CalibrationRun::screen() {
  in_.z = rep_.residual_whitened;
  in_.level = options_.level;
  in_.existing.resize(n_, static_cast<Eigen::Index>(existing_.size()));
  for (std::size_t k = 0; k < existing_.size(); ++k) {
    in_.existing.col(static_cast<Eigen::Index>(k)) = existing_[k].whitened;
    in_.existing_bounds.push_back(existing_[k].bounds);
  }
  in_.candidates = responses_;
  for (const Parameter& p : missing_) in_.candidate_bounds.push_back(p.bounds);
  in_.null = calibrated_null();
  sel_ = select_model(in_);
  rep_.chi2_before = sel_.chi2_baseline;
  rep_.chi2_critical = sel_.chi2_gap_critical;
  rep_.gap = sel_.gap;
  rep_.kind = sel_.kind;
  rep_.reason = sel_.reason;
  fill_candidate_rows();
  for (std::size_t e : sel_.effects) rep_.effects.push_back(missing_[e].candidate->id);
  if (sel_.kind == VerdictKind::ambiguous) describe_ambiguity();
}

CandidateRow CalibrationRun::row_of(const Parameter& p) const {
  CandidateRow row;
  row.id = p.candidate->id;
  row.unit = p.candidate->unit;
  row.description = p.candidate->description;
  row.base_value = p.base_value;
  row.off_value = p.candidate->off_value;
  row.min_value = p.candidate->min_value;
  row.max_value = p.candidate->max_value;
  row.probe_step = p.candidate->probe_step;
  row.signature.assign(p.signature.data(), p.signature.data() + p.signature.size());
  return row;
}

void CalibrationRun::fill_candidate_rows() {
  // The change the gap test detects with 50 % power: the non-centrality lambda that puts the
  // median of the non-central chi2_n (about n + lambda - 2/3, the central median k - 2/3 of
  // Wilson & Hilferty 1931 shifted by lambda) at the gap test's critical value; at least 1.
  const double lambda50 =
      std::max(1.0, chi2_quantile(static_cast<double>(n_), options_.level) - static_cast<double>(n_) + 2.0 / 3.0);
  int rank = 0;
  for (const CandidateScore& cs : sel_.singles) {
    const Parameter& p = missing_[cs.index];
    CandidateRow row = row_of(p);
    row.signature_norm = cs.signature_norm;
    if (p.whitened.norm() > 0.0) row.detectable_change = std::sqrt(lambda50) / p.whitened.norm();
    if (cs.signature_norm > 0.0) row.identifiable_change = std::sqrt(lambda50) / cs.signature_norm;
    row.chi2 = cs.chi2;
    row.chi2_drop = cs.chi2_drop;
    row.bic = cs.bic;
    row.fitted_value = p.base_value + cs.change;
    row.admissible = cs.admissible;
    row.fits = cs.fits;
    row.rank = ++rank;
    rep_.candidates.push_back(row);
  }
  for (std::size_t k = 0; k < existing_.size(); ++k) {
    const Parameter& p = existing_[k];
    CandidateRow row = row_of(p);
    row.existing = true;
    row.signature_norm = p.whitened.norm();
    row.chi2 = sel_.existing_fit.chi2;
    row.fitted_value = p.base_value + sel_.existing_fit.change[static_cast<Eigen::Index>(k)];
    row.admissible = true;
    row.fits = sel_.existing_fits;
    rep_.candidates.push_back(row);
  }
}

void CalibrationRun::describe_ambiguity() {
  const CandidateScore* s1 = nullptr;
  const CandidateScore* s2 = nullptr;
  for (const CandidateScore& cs : sel_.singles) {
    if (cs.index == sel_.effects[0]) s1 = &cs;
    if (cs.index == sel_.effects[1]) s2 = &cs;
  }
  const Eigen::VectorXd d = responses_[s1->index].at(s1->change) - responses_[s2->index].at(s2->change);
  Eigen::Index at = 0;
  d.cwiseAbs().maxCoeff(&at);
  CalibrationReport::Ambiguity a;
  a.first = rep_.effects[0];
  a.second = rep_.effects[1];
  a.cosine = sel_.cosine_of_pair;
  a.observable = rep_.layout.names[static_cast<std::size_t>(at)];
  a.separation_sigma = std::abs(d[at]);
  a.note = "the two explanations differ most in " + a.observable + " (by " + std::to_string(a.separation_sigma) +
           " sigma); repeat runs that measure it more precisely, or a run with another mixture or base that "
           "changes one effect and not the other, would tell them apart";
  rep_.ambiguity = a;
}

}  // namespace scree::calibrate
