#include "calibrate/workflow.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "calibrate/response_surface.hpp"
#include "calibrate/sim_cache.hpp"
#include "calibrate/verdict_rules.hpp"
#include "core/field_error.hpp"
#include "spec/job_spec_json.hpp"

namespace scree::calibrate {
namespace {

std::vector<Candidate> chosen_candidates(const std::vector<std::string>& ids) {
  std::vector<Candidate> library = candidate_library();
  if (ids.empty()) return library;
  std::vector<Candidate> out;
  FieldErrors errors;
  std::set<std::string> seen;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const auto it = std::find_if(library.begin(), library.end(), [&](const Candidate& c) { return c.id == ids[k]; });
    if (it == library.end()) {
      std::string known;
      for (const Candidate& c : library) known += (known.empty() ? "" : ", ") + c.id;
      errors.push_back({"/candidates/" + std::to_string(k), "unknown candidate '" + ids[k] + "' (known: " + known + ")"});
    } else if (seen.insert(ids[k]).second) {
      out.push_back(*it);
    }
  }
  throw_if_any(std::move(errors));
  return out;
}

std::vector<std::uint64_t> seed_list(std::uint64_t first, std::size_t count) {
  std::vector<std::uint64_t> s;
  for (std::size_t k = 0; k < count; ++k) s.push_back(first + k);
  return s;
}

Eigen::MatrixXd observe_all(const ObservableLayout& layout, const std::vector<DepositCurves>& runs) {
  Eigen::MatrixXd y(static_cast<Eigen::Index>(runs.size()), static_cast<Eigen::Index>(layout.size()));
  for (std::size_t k = 0; k < runs.size(); ++k) y.row(static_cast<Eigen::Index>(k)) = observe(layout, runs[k]).transpose();
  return y;
}

ObservableLayout layout_for(const MeasuredExperiment& e, const JobSpec& base) {
  std::vector<std::string> curves = {"all"};
  std::string coarse;
  double coarse_d = -1.0;
  // One species: its curve is the all-mass curve; counted twice, every gap would weigh double.
  if (base.species.size() < 2) return make_layout(e.deposit.x_m, curves, coarse);
  for (const SpeciesSpec& s : base.species) {
    if (!e.deposit.cumulative_percent.contains(s.name)) continue;
    curves.push_back(s.name);
    if (s.diameter_max_m > coarse_d) {
      coarse_d = s.diameter_max_m;
      coarse = s.name;
    }
  }
  if (curves.size() < 3) coarse.clear();  // the front-tail feature needs two species
  return make_layout(e.deposit.x_m, curves, coarse);
}

Eigen::VectorXd default_sigma(const ObservableLayout& l, const DefaultNoise& d) {
  Eigen::VectorXd s(static_cast<Eigen::Index>(l.size()));
  for (std::size_t i = 0; i < l.size(); ++i)
    s[static_cast<Eigen::Index>(i)] = l.names[i] == "runout_m" ? d.runout_m : l.units[i] == "%" ? d.tail_percent : d.quantile_m;
  return s;
}

std::map<std::string, CurveBand> curve_bands(const ObservableLayout& l, const std::vector<DepositCurves>& runs) {
  std::map<std::string, CurveBand> out;
  for (const std::string& name : l.curves) {
    const std::size_t n = l.grid_x_m.size();
    std::vector<std::vector<double>> c;
    for (const DepositCurves& r : runs)
      if (const auto it = r.cumulative_percent.find(name); it != r.cumulative_percent.end())
        c.push_back(resample(r.x_m, it->second, l.grid_x_m));
    CurveBand b{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
    if (c.empty()) continue;
    for (std::size_t k = 0; k < n; ++k) {
      double m = 0.0, q = 0.0;
      for (const auto& v : c) m += v[k];
      m /= static_cast<double>(c.size());
      for (const auto& v : c) q += (v[k] - m) * (v[k] - m);
      const double sd = c.size() > 1 ? std::sqrt(q / static_cast<double>(c.size() - 1)) : 0.0;
      b.mean[k] = m;
      b.low[k] = m - sd;
      b.high[k] = m + sd;
    }
    out[name] = std::move(b);
  }
  return out;
}

struct Parameter {
  const Candidate* candidate = nullptr;
  double base_value = 0.0;
  Eigen::VectorXd signature;  // raw, per unit
  Eigen::VectorXd whitened;
  Bounds1 bounds;             // of the change from base_value
};

}  // namespace

CalibrationReport run_calibration(const MeasuredExperiment& experiment, const JobSpec& base_in, const Simulator& simulator,
                                  const WorkflowOptions& options, const std::vector<HoldOut>& holdouts) {
  return run_calibration(experiment, base_in, batch_simulator(simulator, options.threads), options, holdouts);
}

CalibrationReport run_calibration(const MeasuredExperiment& experiment, const JobSpec& base_in,
                                  const BatchSimulator& simulator, const WorkflowOptions& options,
                                  const std::vector<HoldOut>& holdouts) {
  const std::vector<Candidate> library = chosen_candidates(options.candidates);
  const JobSpec base = normalised_for_candidates(base_in);
  SimulationCache sims(simulator);
  const auto stage = [&options](const char* name) {
    if (options.on_stage) options.on_stage(name);
  };
  CalibrationReport rep;
  rep.command = options.command;
  rep.experiment_name = experiment.name;
  rep.base_spec = to_json(base_in);
  rep.layout = layout_for(experiment, base);
  rep.seeds = seed_list(options.first_seed, std::max<std::size_t>(options.seeds, 2));
  rep.validation_seeds = seed_list(options.validation_seed, rep.seeds.size());
  const ObservableLayout& layout = rep.layout;
  const auto n = static_cast<Eigen::Index>(layout.size());

  // 1-2. Observables, baseline seeds and the noise.
  stage("baseline");
  const std::vector<DepositCurves> baseline_runs = sims.run(with_seeds(base, rep.seeds));
  const Eigen::MatrixXd y_base = observe_all(layout, baseline_runs);
  rep.measured = observe(layout, experiment.deposit);
  Eigen::MatrixXd y_repeats(0, n);
  if (experiment.repeats.size() >= 2) {
    y_repeats.resize(static_cast<Eigen::Index>(experiment.repeats.size()), n);
    for (std::size_t k = 0; k < experiment.repeats.size(); ++k) {
      DepositCurves r = experiment.repeats[k];
      r.runout_m = experiment.runout_m;
      y_repeats.row(static_cast<Eigen::Index>(k)) = observe(layout, r).transpose();
    }
  }
  Eigen::VectorXd sigma_default = default_sigma(layout, options.default_noise);
  if (y_repeats.rows() >= 2) {
    // Observables the repeats cannot inform (the runout: repeats carry no runout) keep the default.
    const Eigen::RowVectorXd mean = y_repeats.colwise().mean();
    for (Eigen::Index i = 0; i < n; ++i)
      if ((y_repeats.col(i).array() - mean[i]).abs().maxCoeff() > 0.0) sigma_default[i] = 0.0;
  }
  // With repeats, sigma_default keeps only what they cannot inform (the runout): a fixed part of C.
  const NoiseModel noise = make_noise_model(y_base, y_repeats, sigma_default);
  rep.noise_source = noise.source;
  rep.noise_default_flagged = y_repeats.rows() < 2;
  rep.shrinkage = noise.shrinkage;
  rep.baseline_mean = noise.mean;
  rep.sigma = noise.sigma();
  const Eigen::VectorXd residual = rep.measured - noise.mean;
  rep.residual_whitened = noise.whiten(residual);

  // 4. Signatures by paired runs with common seeds: missing candidates at several probe changes.
  std::vector<Parameter> existing, missing;
  std::vector<JobSpec> probe_specs;
  std::vector<std::vector<double>> probe_changes(library.size());
  for (std::size_t k = 0; k < library.size(); ++k) {
    const Candidate& c = library[k];
    const double v0 = c.get(base, base);
    const double direction = v0 + c.probe_step > c.max_value ? -1.0 : 1.0;
    const bool is_existing = c.active_in(base);
    for (double m : options.probe_multiples) {
      const double v = std::clamp(v0 + direction * m * c.probe_step, c.min_value, c.max_value);
      const double change = v - v0;
      if (change == 0.0 || std::find(probe_changes[k].begin(), probe_changes[k].end(), change) != probe_changes[k].end())
        continue;
      probe_changes[k].push_back(change);
      JobSpec s = base;
      c.set(s, base, v);
      for (JobSpec& p : with_seeds(s, rep.seeds)) probe_specs.push_back(std::move(p));
      if (is_existing) break;
    }
    if (probe_changes[k].empty()) probe_changes[k].push_back(direction * c.probe_step);  // degenerate range
  }
  stage("signatures");
  const std::vector<DepositCurves> probe_runs = sims.run(probe_specs);
  std::size_t at = 0;
  std::vector<CandidateResponse> responses;
  for (std::size_t k = 0; k < library.size(); ++k) {
    Parameter p;
    p.candidate = &library[k];
    p.base_value = library[k].get(base, base);
    p.bounds = {library[k].min_value - p.base_value, library[k].max_value - p.base_value};
    CandidateResponse resp;
    for (double change : probe_changes[k]) {
      Eigen::RowVectorXd mean_change = Eigen::RowVectorXd::Zero(n);
      const double v = p.base_value + change;
      if (v >= library[k].min_value && v <= library[k].max_value) {  // else: the degenerate range, no runs
        const std::vector<DepositCurves> runs(probe_runs.begin() + static_cast<std::ptrdiff_t>(at),
                                              probe_runs.begin() + static_cast<std::ptrdiff_t>(at + rep.seeds.size()));
        mean_change = (observe_all(layout, runs) - y_base).colwise().mean();
        at += rep.seeds.size();
      }
      resp.changes.push_back(change);
      resp.deltas.push_back(noise.whiten(Eigen::VectorXd(mean_change.transpose())));
      if (resp.changes.size() == 1) p.signature = mean_change.transpose() / change;
    }
    p.whitened = noise.whiten(p.signature);
    if (library[k].active_in(base)) {
      existing.push_back(p);
    } else {
      missing.push_back(p);
      responses.push_back(std::move(resp));
    }
  }

  // 3 and 5. Gap test, existing-only re-fit, ranking, verdict.
  SelectionInput in;
  in.z = rep.residual_whitened;
  in.level = options.level;
  in.existing.resize(n, static_cast<Eigen::Index>(existing.size()));
  for (std::size_t k = 0; k < existing.size(); ++k) {
    in.existing.col(static_cast<Eigen::Index>(k)) = existing[k].whitened;
    in.existing_bounds.push_back(existing[k].bounds);
  }
  in.candidates = responses;
  for (const Parameter& p : missing) in.candidate_bounds.push_back(p.bounds);
  // The critical values under the estimated noise (parametric bootstrap, noise_model.hpp), with
  // the raw signatures per unit: each replicate whitens them with its own C.
  {
    NullModelInput null_in;
    null_in.existing.resize(n, static_cast<Eigen::Index>(existing.size()));
    for (std::size_t k = 0; k < existing.size(); ++k) null_in.existing.col(static_cast<Eigen::Index>(k)) = existing[k].signature;
    null_in.candidates.resize(n, static_cast<Eigen::Index>(missing.size()));
    for (std::size_t k = 0; k < missing.size(); ++k) {
      null_in.candidates.col(static_cast<Eigen::Index>(k)) = missing[k].signature;
      null_in.candidate_lo.push_back(missing[k].bounds.lo);
      null_in.candidate_hi.push_back(missing[k].bounds.hi);
    }
    null_in.level = options.level;
    null_in.seed = options.first_seed;
    in.null = calibrate_null(noise, null_in);
  }
  const Selection sel = select_model(in);
  rep.chi2_before = sel.chi2_baseline;
  rep.chi2_critical = sel.chi2_gap_critical;
  rep.gap = sel.gap;
  rep.kind = sel.kind;
  rep.reason = sel.reason;

  const double lambda50 = std::max(1.0, chi2_quantile(static_cast<double>(n), options.level) - static_cast<double>(n) + 2.0 / 3.0);
  int rank = 0;
  for (const CandidateScore& cs : sel.singles) {
    const Parameter& p = missing[cs.index];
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
    rep.candidates.push_back(row);
  }
  for (std::size_t k = 0; k < existing.size(); ++k) {
    const Parameter& p = existing[k];
    CandidateRow row;
    row.id = p.candidate->id;
    row.unit = p.candidate->unit;
    row.description = p.candidate->description;
    row.existing = true;
    row.base_value = p.base_value;
    row.off_value = p.candidate->off_value;
    row.min_value = p.candidate->min_value;
    row.max_value = p.candidate->max_value;
    row.probe_step = p.candidate->probe_step;
    row.signature.assign(p.signature.data(), p.signature.data() + p.signature.size());
    row.signature_norm = p.whitened.norm();
    row.chi2 = sel.existing_fit.chi2;
    row.fitted_value = p.base_value + sel.existing_fit.change[static_cast<Eigen::Index>(k)];
    row.admissible = true;
    row.fits = sel.existing_fits;
    rep.candidates.push_back(row);
  }
  for (std::size_t e : sel.effects) rep.effects.push_back(missing[e].candidate->id);

  if (sel.kind == VerdictKind::ambiguous) {
    const CandidateScore* s1 = nullptr;
    const CandidateScore* s2 = nullptr;
    for (const CandidateScore& cs : sel.singles) {
      if (cs.index == sel.effects[0]) s1 = &cs;
      if (cs.index == sel.effects[1]) s2 = &cs;
    }
    const Eigen::VectorXd d = responses[s1->index].at(s1->change) - responses[s2->index].at(s2->change);
    Eigen::Index at = 0;
    d.cwiseAbs().maxCoeff(&at);
    CalibrationReport::Ambiguity a;
    a.first = rep.effects[0];
    a.second = rep.effects[1];
    a.cosine = sel.cosine_of_pair;
    a.observable = layout.names[static_cast<std::size_t>(at)];
    a.separation_sigma = std::abs(d[at]);
    a.note = "the two explanations differ most in " + a.observable + " (by " + std::to_string(a.separation_sigma) +
             " sigma); repeat runs that measure it more precisely, or a run with another mixture or base that "
             "changes one effect and not the other, would tell them apart";
    rep.ambiguity = a;
  }

  // A full-factorial design over `vars` (each from `start`, set relative to the base) with the
  // baseline seeds, a quadratic response surface fitted to it (response_surface.hpp). Up to 2
  // passes: the first variable's range is widened once when the optimum sits at an edge of it.
  const auto fit_on_design = [&](const std::vector<const Candidate*>& design_candidates, std::vector<double> lo,
                                 std::vector<double> hi, const std::vector<std::size_t>& levels, const JobSpec& start,
                                 double interval_delta, std::size_t misfit_dof = 0) {
    SurfaceFit fit;
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<std::vector<double>> design;
      std::vector<JobSpec> specs;
      const std::size_t d = design_candidates.size();
      std::vector<std::size_t> index(d, 0);
      while (true) {
        std::vector<double> u(d);
        JobSpec s = start;
        for (std::size_t k = 0; k < d; ++k) {
          u[k] = levels[k] > 1 ? lo[k] + (hi[k] - lo[k]) * static_cast<double>(index[k]) / static_cast<double>(levels[k] - 1) : lo[k];
          design_candidates[k]->set(s, base, u[k]);
        }
        design.push_back(u);
        for (JobSpec& p : with_seeds(s, rep.seeds)) specs.push_back(std::move(p));
        std::size_t k = 0;
        while (k < d && ++index[k] == levels[k]) index[k++] = 0;
        if (k == d) break;
      }
      stage("calibration");
      const std::vector<DepositCurves> runs = sims.run(specs);
      Eigen::MatrixXd means(static_cast<Eigen::Index>(design.size()), n);
      for (std::size_t i = 0; i < design.size(); ++i) {
        const std::vector<DepositCurves> r(runs.begin() + static_cast<std::ptrdiff_t>(i * rep.seeds.size()),
                                           runs.begin() + static_cast<std::ptrdiff_t>((i + 1) * rep.seeds.size()));
        means.row(static_cast<Eigen::Index>(i)) = observe_all(layout, r).colwise().mean();
      }
      fit = fit_response_surface(design, means, lo, hi, rep.measured, noise, interval_delta, misfit_dof);  // d <= 2
      const Candidate& c0 = *design_candidates[0];
      const bool upper_edge = std::abs(fit.optimum[0] - hi[0]) < 1e-12 * std::max(1.0, std::abs(hi[0]));
      const bool lower_edge = std::abs(fit.optimum[0] - lo[0]) < 1e-12 * std::max(1.0, std::abs(lo[0]));
      if (pass == 0 && fit.at_edge && ((upper_edge && hi[0] < c0.max_value) || (lower_edge && lo[0] > c0.min_value))) {
        const double width = hi[0] - lo[0];
        if (upper_edge) hi[0] = std::min(c0.max_value, hi[0] + width);
        else lo[0] = std::max(c0.min_value, lo[0] - width);
        continue;
      }
      break;
    }
    return fit;
  };

  // 6. Calibration: the effect (with its most similar existing parameter) on a small design.
  const auto calibrate_effects = [&](const std::vector<const Candidate*>& effects_in, JobSpec& out_spec,
                                     std::vector<CalibratedParameter>& out_params) {
    // Design variables: the effect(s); a single effect also takes its most similar existing one.
    std::vector<const Parameter*> vars;
    for (const Candidate* c : effects_in)
      for (const Parameter& p : missing)
        if (p.candidate == c) vars.push_back(&p);
    std::vector<double> first_guess;
    for (const Parameter* p : vars) {
      const CandidateScore* cs = nullptr;
      for (const CandidateScore& s : sel.singles)
        if (missing[s.index].candidate == p->candidate) cs = &s;
      first_guess.push_back(cs ? cs->change : p->candidate->probe_step);
    }
    if (vars.size() == 2) {
      for (const PairScore& ps : sel.pairs)
        if (missing[ps.first].candidate == vars[0]->candidate && missing[ps.second].candidate == vars[1]->candidate)
          first_guess = {ps.change_first, ps.change_second};
    }
    const Parameter* similar = nullptr;
    double best_cos = -1.0;
    if (vars.size() == 1 && options.existing_levels > 1) {
      for (const Parameter& p : existing) {
        const double d = vars[0]->whitened.norm() * p.whitened.norm();
        const double cosine = d > 0.0 ? std::abs(vars[0]->whitened.dot(p.whitened)) / d : 0.0;
        if (cosine > best_cos) {
          best_cos = cosine;
          similar = &p;
        }
      }
    }
    std::vector<double> lo, hi;
    std::vector<std::size_t> levels;
    for (std::size_t k = 0; k < vars.size(); ++k) {
      const Candidate& c = *vars[k]->candidate;
      const double v0 = vars[k]->base_value;
      // Around the screen's estimate, wide enough for the interval.
      const double half = std::max(0.6 * std::abs(first_guess[k]), 0.5 * c.probe_step);
      lo.push_back(std::max(c.min_value, v0 + first_guess[k] - half));
      hi.push_back(std::min(c.max_value, v0 + first_guess[k] + half));
      levels.push_back(vars.size() == 2 ? std::max<std::size_t>(3, options.design_levels - 1) : options.design_levels);
    }
    if (similar) {
      const Candidate& c = *similar->candidate;
      const double centre = similar->base_value;
      const double half = std::max(c.probe_step, 0.1 * std::abs(similar->base_value));
      lo.push_back(std::max(c.min_value, centre - half));
      hi.push_back(std::min(c.max_value, centre + half));
      levels.push_back(options.existing_levels);
    }
    std::vector<const Candidate*> design_candidates;
    for (const Parameter* p : vars) design_candidates.push_back(p->candidate);
    if (similar) design_candidates.push_back(similar->candidate);

    // The profile interval's Delta chi2: the chi2_1 quantile at the level (3.84 at 95 %) for a known C; under the estimated C the
    // calibrated null's level quantile of the effect's one-parameter statistic.
    double interval_delta = chi2_quantile(1.0, options.level);
    if (sel.calibrated_null)
      for (std::size_t k = 0; k < missing.size(); ++k)
        if (&missing[k] == vars[0]) interval_delta = in.null.interval_delta[k];
    const SurfaceFit fit = fit_on_design(design_candidates, lo, hi, levels, base, interval_delta);
    for (std::size_t k = 0; k < design_candidates.size() && k < fit.optimum.size(); ++k) {
      design_candidates[k]->set(out_spec, base, fit.optimum[k]);
      CalibratedParameter cp{design_candidates[k]->id, design_candidates[k]->unit, k < vars.size() ? "effect" : "existing",
                             k < vars.size() ? vars[k]->base_value : similar->base_value, fit.optimum[k], std::nullopt,
                             std::nullopt, fit.at_edge && k == 0};
      if (k == 0) {
        cp.interval_lo = fit.interval_lo;
        cp.interval_hi = fit.interval_hi;
      }
      out_params.push_back(cp);
    }
  };
  // 7. Validation with fresh seeds: the fitted model's chi2 and its critical value under the
  // calibrated null (the fitted model's chi2: existing, + the effect, + the pair).
  struct Validation {
    std::vector<DepositCurves> runs;
    Eigen::VectorXd mean;
    double chi2 = 0.0, critical = 0.0, refute = 0.0;  // critical at options.level, refute at 99 %
  };
  const auto validate = [&](const JobSpec& spec, const std::vector<const Candidate*>& effects_in) {
    Validation v;
    v.runs = sims.run(with_seeds(spec, rep.validation_seeds));
    const Eigen::MatrixXd y_val = observe_all(layout, v.runs);
    v.mean = y_val.colwise().mean().transpose();
    // Judged against the spread of the fitted model's own runs (its predictive distribution at
    // the calibrated values), not the baseline's: where the baseline's runs are censored (their
    // front beyond the grid) or pinned, their spread is far smaller than the calibrated model's,
    // and the right model would fail its own validation (issue 15: x95 at 8 sigma of the
    // baseline's spread, 1.6 of its own).
    const NoiseModel at_fit = make_noise_model(y_val, y_repeats, sigma_default);
    v.chi2 = at_fit.whiten(Eigen::VectorXd(rep.measured - v.mean)).squaredNorm();
    // Its critical values: the same statistic's quantiles when the fitted model is the truth and
    // its K runs estimate the covariance (predictive_critical); without the calibrated null, the
    // chi2 quantiles with the fitted parameters' dof.
    if (sel.calibrated_null) {
      v.critical = predictive_critical(at_fit, options.level, in.null.replicates, options.first_seed);
      // The refutation of re-tuned existing parameters keeps the screen's null of the existing
      // fit (its 99 % point, with the fitted dof): the predictive quantile has none fitted.
      v.refute = in.null.existing_refute_critical;
    } else {
      const double k_fit = static_cast<double>(existing.size() + effects_in.size());
      v.critical = chi2_quantile(static_cast<double>(n) - k_fit, options.level);
      v.refute = chi2_quantile(static_cast<double>(n) - k_fit, 0.99);
    }
    return v;
  };

  // The linear fit extrapolates each signature from one probe step; a re-tuning far beyond it
  // (the paper's mu_b fitted in another contact law) needs the simulator's own response. One
  // existing parameter is re-fitted on a response-surface design around its linear estimate
  // (base + change), the others held as they are in `spec`; its value gets a profile interval
  // (response_surface.hpp). Returns the design's fitted chi2 minimum.
  const auto refine_existing = [&](std::size_t k, double change, JobSpec& spec) {
    const Candidate& c = *existing[k].candidate;
    const double v0 = existing[k].base_value;
    // From the base value to 2.5x the linear estimate: a response that saturates (or a censored
    // observable) makes the linear estimate short, and the base value anchors the surface.
    const double reach = std::max(2.5 * std::abs(change), c.probe_step);
    const double direction = change < 0.0 ? -1.0 : 1.0;
    const std::vector<double> lo = {std::max(c.min_value, std::min(v0, v0 + direction * reach))};
    const std::vector<double> hi = {std::min(c.max_value, std::max(v0, v0 + direction * reach))};
    const SurfaceFit fit = fit_on_design({&c}, lo, hi, {options.design_levels}, spec, chi2_quantile(1.0, options.level),
                                           static_cast<std::size_t>(n) - 1);
    c.set(spec, base, fit.optimum[0]);
    auto cp = std::find_if(rep.calibrated.begin(), rep.calibrated.end(), [&](const CalibratedParameter& p) { return p.id == c.id; });
    if (cp == rep.calibrated.end()) {
      rep.calibrated.push_back({c.id, c.unit, "existing", v0, fit.optimum[0], std::nullopt, std::nullopt, false});
      cp = rep.calibrated.end() - 1;
    }
    cp->value = fit.optimum[0];
    cp->interval_lo = fit.interval_lo;
    cp->interval_hi = fit.interval_hi;
    cp->at_design_edge = fit.at_edge;
    return fit.chi2_min;
  };

  JobSpec calibrated = base;
  bool refit_unexplained = false;  // an existing parameter re-fitted after an unexplained screen
  std::vector<const Candidate*> cal_effects;
  if (sel.kind == VerdictKind::named) {
    for (std::size_t e : sel.effects) cal_effects.push_back(missing[e].candidate);
  } else if ((sel.kind == VerdictKind::ambiguous || sel.kind == VerdictKind::unexplained) && !sel.singles.empty() &&
             sel.singles.front().admissible) {
    cal_effects.push_back(missing[sel.singles.front().index].candidate);
  }
  if (sel.kind == VerdictKind::calibration_drift) {
    for (std::size_t k = 0; k < existing.size(); ++k) {
      const double v = existing[k].base_value + sel.existing_fit.change[static_cast<Eigen::Index>(k)];
      existing[k].candidate->set(calibrated, base, v);
      rep.calibrated.push_back({existing[k].candidate->id, existing[k].candidate->unit, "existing", existing[k].base_value, v,
                                std::nullopt, std::nullopt, false});
    }
  } else if (!cal_effects.empty()) {
    calibrate_effects(cal_effects, calibrated, rep.calibrated);
  } else if (sel.kind == VerdictKind::unexplained && rep.gap && !existing.empty() && options.design_levels > 1) {
    // Nothing in the library is admissible and the linearised existing-only fit does not fit:
    // the gap may still be a re-tuning too large for the linear screen. The existing parameter
    // whose signature explains most of the residual on its own (|a.z| / |a|) is re-fitted on a
    // design around its one-parameter least-squares change; the validation decides.
    std::size_t top = 0;
    double best = -1.0, top_change = 0.0;
    for (std::size_t k = 0; k < existing.size(); ++k) {
      const double norm2 = existing[k].whitened.squaredNorm();
      if (norm2 <= 0.0) continue;
      const double proj = existing[k].whitened.dot(rep.residual_whitened);
      if (std::abs(proj) / std::sqrt(norm2) > best) {
        best = std::abs(proj) / std::sqrt(norm2);
        top = k;
        const Candidate& c = *existing[k].candidate;
        top_change = std::clamp(proj / norm2, c.min_value - existing[k].base_value, c.max_value - existing[k].base_value);
      }
    }
    if (best > 0.0) {
      refine_existing(top, top_change, calibrated);
      refit_unexplained = true;
    }
  }

  // 6-7. Validation at the optimum with fresh seeds, and the gap metrics.
  rep.measured_curves = experiment.deposit;
  rep.before_curves = curve_bands(layout, baseline_runs);
  rep.gap_before = gap_metrics(experiment.deposit, baseline_runs);
  rep.after_mean = noise.mean;
  rep.gap_after = rep.gap_before;
  rep.after_curves = rep.before_curves;
  if (!rep.calibrated.empty()) {
    rep.validated = true;
    stage("validation");
    Validation v = validate(calibrated, cal_effects);
    // "Calibration drift" claims that re-tuning the existing parameters closes the gap; the
    // screen judged that on the linearised model, the simulator must agree. When the re-tuned
    // spec's validation chi2 is beyond the existing-only fit's 99 % quantile (strong evidence,
    // not a 1-in-20 miss), the existing-only model is refuted: the best admissible candidate is
    // calibrated and validated on the same fresh seeds, and named when it validates and
    // improves significantly on the re-tuned spec (the nested test's critical value); when
    // neither validates, nothing in the model or the library closes the gap.
    const double refute = v.refute;
    if (rep.kind == VerdictKind::calibration_drift && v.chi2 > refute) {
      const CandidateScore* top = !sel.singles.empty() && sel.singles.front().admissible ? &sel.singles.front() : nullptr;
      std::optional<Validation> vc;
      JobSpec candidate_spec = base;
      std::vector<CalibratedParameter> candidate_params;
      if (top) {
        stage("calibration");
        calibrate_effects({missing[top->index].candidate}, candidate_spec, candidate_params);
        stage("validation");
        vc = validate(candidate_spec, {missing[top->index].candidate});
      }
      if (vc && vc->chi2 <= vc->critical && v.chi2 - vc->chi2 > sel.beyond_critical) {
        rep.kind = VerdictKind::named;
        rep.effects = {missing[top->index].candidate->id};
        rep.reason = "the re-tuned existing parameters do not validate (chi2 " + std::to_string(v.chi2) + " > " +
                     std::to_string(refute) + "); the calibrated candidate does and is significantly better";
        cal_effects = {missing[top->index].candidate};
        calibrated = candidate_spec;
        rep.calibrated = candidate_params;
        v = *vc;
      } else if (!vc || vc->chi2 > vc->critical) {
        // Before "unexplained": the linear re-tuning may be off only because it extrapolates the
        // signatures; the existing parameter it moves most (|change| x |whitened signature|) is
        // re-fitted on the simulator's own response and validated on the same fresh seeds.
        std::optional<Validation> vr;
        std::string refit_id;
        if (options.design_levels > 1 && !existing.empty()) {
          std::size_t top = 0;
          double top_sigma = -1.0;
          for (std::size_t k = 0; k < existing.size(); ++k) {
            const double sigma = std::abs(sel.existing_fit.change[static_cast<Eigen::Index>(k)]) * existing[k].whitened.norm();
            if (sigma > top_sigma) {
              top_sigma = sigma;
              top = k;
            }
          }
          stage("calibration");
          refit_id = existing[top].candidate->id;
          refine_existing(top, sel.existing_fit.change[static_cast<Eigen::Index>(top)], calibrated);
          stage("validation");
          vr = validate(calibrated, {});
        }
        if (vr && vr->chi2 <= vr->refute) {
          rep.reason = "the linearly re-tuned existing parameters did not validate; re-fitting " + refit_id +
                       " on the simulator's own response does (chi2 " + std::to_string(vr->chi2) + " <= " +
                       std::to_string(vr->refute) + ")";
          v = *vr;
        } else {
          rep.kind = VerdictKind::unexplained;
          rep.reason = "the re-tuned existing parameters do not validate (chi2 " + std::to_string(vr ? vr->chi2 : v.chi2) +
                       " > " + std::to_string(vr ? vr->refute : refute) + ") and no candidate does";
          if (vr) v = *vr;
        }
      }
    }
    if (refit_unexplained) {
      const CalibratedParameter& cp = rep.calibrated.front();  // the only one
      const std::string what = cp.id + " " + std::to_string(cp.base_value) + " -> " + std::to_string(cp.value);
      if (v.chi2 <= v.critical) {
        rep.kind = VerdictKind::calibration_drift;
        rep.reason = "the linear screen could not reach it, but re-fitting the existing " + what +
                     " on the simulator's own response validates within the noise (chi2 " + std::to_string(v.chi2) +
                     " <= " + std::to_string(v.critical) + ")";
      } else {
        rep.reason = "no candidate fits the gap within the noise; re-fitting the existing " + what +
                     " is the best the model does (validation chi2 " + std::to_string(v.chi2) + " > " +
                     std::to_string(v.critical) + "): the gaps after it are what the model still misses";
      }
    }
    rep.after_mean = v.mean;
    rep.chi2_after = v.chi2;
    rep.chi2_after_critical = v.critical;
    rep.after_curves = curve_bands(layout, v.runs);
    rep.gap_after = gap_metrics(experiment.deposit, v.runs);
    // The linear screen cannot see a strongly non-linear effect fit: a calibrated candidate that
    // validates within the noise and improves on the existing-only fit significantly (the
    // screen's nested test and family-wise critical value) is named.
    if (rep.kind == VerdictKind::unexplained && !cal_effects.empty() && rep.chi2_after <= rep.chi2_after_critical &&
        sel.existing_fit.chi2 - rep.chi2_after > sel.beyond_critical) {
      rep.kind = VerdictKind::named;
      rep.effects = {cal_effects[0]->id};
      rep.reason = "the calibrated candidate validates within the noise (the linear screen alone did not)";
    }
  } else {
    rep.chi2_after = rep.chi2_before;
  }
  rep.calibrated_spec = to_json(calibrated);
  if (rep.gap_before.w1_m.contains("all") && rep.gap_after.w1_m.contains("all")) {
    const SeedStat& b = rep.gap_before.w1_m.at("all");
    const SeedStat& a = rep.gap_after.w1_m.at("all");
    rep.gap_shrank = rep.validated && gap_shrank(b, a);
    rep.w1_reduction = b.mean > 0.0 ? 1.0 - a.mean / b.mean : 0.0;
  }

  apply_verdict_rules(library, rep);

  // Held-out mixtures: predicted with the calibrated values, never fitted.
  if (!holdouts.empty()) stage("holdouts");
  for (const HoldOut& h : holdouts) {
    const JobSpec hb = normalised_for_candidates(h.base);
    JobSpec hc = hb;
    for (const CalibratedParameter& cp : rep.calibrated)
      for (const Candidate& c : library)
        if (c.id == cp.id) c.set(hc, hb, cp.value);
    HoldOutResult r;
    r.name = h.experiment.name;
    r.before = gap_metrics(h.experiment.deposit, sims.run(with_seeds(hb, rep.validation_seeds)));
    r.after = gap_metrics(h.experiment.deposit, sims.run(with_seeds(hc, rep.validation_seeds)));
    if (r.before.w1_m.contains("all") && r.after.w1_m.contains("all")) {
      r.shrank = gap_shrank(r.before.w1_m.at("all"), r.after.w1_m.at("all"));
      const double b = r.before.w1_m.at("all").mean;
      r.w1_reduction = b > 0.0 ? 1.0 - r.after.w1_m.at("all").mean / b : 0.0;
    }
    rep.holdouts.push_back(r);
  }
  rep.simulations = sims.runs();
  return rep;
}

}  // namespace scree::calibrate
