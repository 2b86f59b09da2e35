#include "calibrate/model_selection.hpp"

#include <algorithm>
#include <cmath>

#include "calibrate/noise_model.hpp"

namespace scree::calibrate {

std::string to_string(VerdictKind kind) {
  switch (kind) {
    case VerdictKind::named:
      return "named";
    case VerdictKind::ambiguous:
      return "ambiguous";
    case VerdictKind::unexplained:
      return "unexplained";
    case VerdictKind::no_discrepancy:
      return "no_discrepancy";
    case VerdictKind::calibration_drift:
      return "calibration_drift";
  }
  return "unexplained";
}

LinearFit bounded_least_squares(const Eigen::MatrixXd& x, const Eigen::VectorXd& z,
                                const std::vector<Bounds1>& bounds) {
  const Eigen::Index p = x.cols();
  LinearFit fit;
  fit.change = Eigen::VectorXd::Zero(p);
  std::vector<int> fixed(static_cast<std::size_t>(p), 0);  // 0 free, -1 at lo, +1 at hi
  for (int iter = 0; iter <= p; ++iter) {
    Eigen::VectorXd rhs = z;
    std::vector<Eigen::Index> free_cols;
    for (Eigen::Index j = 0; j < p; ++j) {
      const auto sj = static_cast<std::size_t>(j);
      if (fixed[sj] != 0) {
        fit.change[j] = fixed[sj] < 0 ? bounds[sj].lo : bounds[sj].hi;
        rhs -= x.col(j) * fit.change[j];
      } else {
        free_cols.push_back(j);
      }
    }
    if (!free_cols.empty()) {
      Eigen::MatrixXd xf(x.rows(), static_cast<Eigen::Index>(free_cols.size()));
      for (std::size_t q = 0; q < free_cols.size(); ++q) xf.col(static_cast<Eigen::Index>(q)) = x.col(free_cols[q]);
      const Eigen::VectorXd b = xf.completeOrthogonalDecomposition().solve(rhs);
      for (std::size_t q = 0; q < free_cols.size(); ++q) fit.change[free_cols[q]] = b[static_cast<Eigen::Index>(q)];
    }
    // Clamp the free variable furthest outside its bounds, then solve again.
    double worst = 0.0;
    Eigen::Index worst_j = -1;
    for (Eigen::Index j : free_cols) {
      const auto sj = static_cast<std::size_t>(j);
      const double out = std::max(bounds[sj].lo - fit.change[j], fit.change[j] - bounds[sj].hi);
      if (out > worst) {
        worst = out;
        worst_j = j;
      }
    }
    if (worst_j < 0) break;
    const auto sw = static_cast<std::size_t>(worst_j);
    fixed[sw] = fit.change[worst_j] < bounds[sw].lo ? -1 : 1;
    fit.clamped = true;
  }
  fit.chi2 = p > 0 ? (z - x * fit.change).squaredNorm() : z.squaredNorm();
  return fit;
}

Eigen::VectorXd remove_span(const Eigen::MatrixXd& a, const Eigen::VectorXd& v) {
  if (a.cols() == 0) return v;
  return v - a * a.completeOrthogonalDecomposition().solve(v);
}

double residual_cosine(const Eigen::MatrixXd& a, const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
  const Eigen::VectorXd ru = remove_span(a, u), rv = remove_span(a, v);
  const double d = ru.norm() * rv.norm();
  return d > 0.0 ? std::abs(ru.dot(rv)) / d : 0.0;
}

double CandidateResponse::lowest() const { return std::min(0.0, *std::min_element(changes.begin(), changes.end())); }
double CandidateResponse::highest() const { return std::max(0.0, *std::max_element(changes.begin(), changes.end())); }

namespace {

// The pchip end slope: the three-point formula, kept shape-preserving (Moler 2004, pchip.m).
double pchip_end_slope(double h0, double h1, double del0, double del1) {
  double d = ((2.0 * h0 + h1) * del0 - h0 * del1) / (h0 + h1);
  if (d * del0 <= 0.0)
    d = 0.0;
  else if (del0 * del1 <= 0.0 && std::abs(d) > std::abs(3.0 * del0))
    d = 3.0 * del0;
  return d;
}

}  // namespace

Eigen::VectorXd CandidateResponse::at(double change) const {
  // Points sorted by change, with (0, 0) among them.
  std::vector<std::pair<double, Eigen::VectorXd>> pts;
  pts.emplace_back(0.0, Eigen::VectorXd::Zero(deltas.front().size()));
  for (std::size_t k = 0; k < changes.size(); ++k) pts.emplace_back(changes[k], deltas[k]);
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  if (change <= pts.front().first) return pts.front().second;
  if (change >= pts.back().first) return pts.back().second;
  std::size_t k = 1;
  while (pts[k].first < change) ++k;
  const double h = pts[k].first - pts[k - 1].first;
  const double t = (change - pts[k - 1].first) / h;
  if (linear || pts.size() < 3) return (1.0 - t) * pts[k - 1].second + t * pts[k].second;
  // Slopes at the two ends of interval [k-1, k], per observable.
  const std::size_t last = pts.size() - 1;
  auto width = [&](std::size_t i) { return pts[i + 1].first - pts[i].first; };
  const Eigen::Index n = pts.front().second.size();
  Eigen::VectorXd out(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    auto del = [&](std::size_t i) { return (pts[i + 1].second[j] - pts[i].second[j]) / width(i); };
    auto slope = [&](std::size_t i) {
      if (i == 0) return pchip_end_slope(width(0), width(1), del(0), del(1));
      if (i == last) return pchip_end_slope(width(last - 1), width(last - 2), del(last - 1), del(last - 2));
      const double d0 = del(i - 1), d1 = del(i);
      if (d0 * d1 <= 0.0) return 0.0;
      const double w1 = 2.0 * width(i) + width(i - 1), w2 = width(i) + 2.0 * width(i - 1);
      return (w1 + w2) / (w1 / d0 + w2 / d1);
    };
    const double y0 = pts[k - 1].second[j], y1 = pts[k].second[j];
    const double m0 = slope(k - 1), m1 = slope(k);
    // Cubic Hermite basis on [0, 1].
    const double t2 = t * t, t3 = t2 * t;
    out[j] = (2 * t3 - 3 * t2 + 1) * y0 + (t3 - 2 * t2 + t) * h * m0 + (-2 * t3 + 3 * t2) * y1 + (t3 - t2) * h * m1;
  }
  return out;
}

namespace {

// The searched range of a candidate's change: the probed range within its bounds.
std::pair<double, double> search_range(const CandidateResponse& r, const Bounds1& b) {
  return {std::max(b.lo, r.lowest()), std::min(b.hi, r.highest())};
}

struct ExistingRefit {
  double chi2 = 0.0;
  Eigen::VectorXd change;
};

ExistingRefit refit_existing(const SelectionInput& in, const Eigen::VectorXd& z) {
  const LinearFit f = bounded_least_squares(in.existing, z, in.existing_bounds);
  return {f.chi2, f.change};
}

// What the scores share: the number of observables and whether the null is calibrated by
// simulation (its critical values) or taken from the chi-square distribution.
struct SelectionScale {
  double n = 0.0, log_n = 0.0;
  double p_e = 0.0;   // existing parameters
  std::size_t m = 0;  // candidates
  bool calibrated = false;
};

SelectionScale selection_scale(const SelectionInput& in) {
  SelectionScale k;
  k.n = static_cast<double>(in.z.size());
  k.log_n = std::log(k.n);
  k.p_e = static_cast<double>(in.existing.cols());
  k.m = in.candidates.size();
  k.calibrated = in.null.replicates > 0 && in.null.single_critical.size() == k.m;
  return k;
}

// The gap test, the re-fit of the existing parameters alone, and the critical value of the
// nested test of a candidate beyond them.
void test_gap_and_existing(const SelectionInput& in, const SelectionScale& k, Selection& s) {
  s.calibrated_null = k.calibrated;
  s.observables = static_cast<std::size_t>(in.z.size());
  s.chi2_baseline = in.z.squaredNorm();
  s.chi2_gap_critical = k.calibrated ? in.null.gap_critical : chi2_quantile(k.n, in.level);
  s.gap = s.chi2_baseline > s.chi2_gap_critical;
  s.existing_fit = bounded_least_squares(in.existing, in.z, in.existing_bounds);
  s.bic_existing = s.existing_fit.chi2 + k.p_e * k.log_n;
  s.existing_critical = k.calibrated ? in.null.existing_critical : chi2_quantile(k.n - k.p_e, in.level);
  s.existing_fits = s.existing_fit.chi2 <= s.existing_critical;
  // Family-wise critical value of max_c D_c; uncalibrated: Bonferroni over the m candidates on
  // the one-sided (chi-bar-square) tail, P(D_c > d) = P(chi2_1 > d) / 2 = (1 - level) / m.
  if (k.calibrated) {
    s.beyond_critical = in.null.beyond_critical;
  } else {
    const double q = normal_quantile(1.0 - (1.0 - in.level) / static_cast<double>(std::max<std::size_t>(k.m, 1)));
    s.beyond_critical = q * q;
  }
}

// Candidate c alone: its best change on the grid over its searched range, the existing
// parameters re-fitted at each; `fit_single` is the uncalibrated critical value.
CandidateScore score_single(const SelectionInput& in, const SelectionScale& k, const Selection& s, std::size_t c,
                            double fit_single) {
  const CandidateResponse& resp = in.candidates[c];
  CandidateScore cs;
  cs.index = c;
  cs.signature_norm = remove_span(in.existing, resp.slope()).norm();
  const auto [lo, hi] = search_range(resp, in.candidate_bounds[c]);
  double best_chi2 = s.existing_fit.chi2, best_change = 0.0;
  for (int g = 0; g < in.grid_single; ++g) {
    const double change = lo + (hi - lo) * g / (in.grid_single - 1);
    const double chi2 = refit_existing(in, in.z - resp.at(change)).chi2;
    if (chi2 < best_chi2) {
      best_chi2 = chi2;
      best_change = change;
    }
  }
  cs.chi2 = best_chi2;
  cs.chi2_drop = s.existing_fit.chi2 - best_chi2;
  cs.bic = best_chi2 + (k.p_e + 1) * k.log_n;
  cs.change = best_change;
  const double range = hi - lo;
  // Pinned at a physical bound (not merely at the end of the probed range) is inadmissible.
  const bool at_bound = (std::abs(best_change - in.candidate_bounds[c].lo) <= 1e-9 * range) ||
                        (std::abs(best_change - in.candidate_bounds[c].hi) <= 1e-9 * range);
  cs.admissible = cs.signature_norm > 0.0 && cs.chi2_drop > 0.0 && best_change != 0.0 && !at_bound;
  cs.critical = k.calibrated ? in.null.single_critical[c] : fit_single;
  cs.fits = cs.admissible && best_chi2 <= cs.critical;
  return cs;
}

// Every pair with at least one admissible member, scored on the grid of both changes; the
// admissible ones go to s.pairs. Needs s.singles in candidate order.
void score_pairs(const SelectionInput& in, const SelectionScale& k, Selection& s) {
  const double fit_pair = chi2_quantile(k.n - k.p_e - 2, in.level);
  for (std::size_t a = 0; a < k.m; ++a)
    for (std::size_t c = a + 1; c < k.m; ++c) {
      if (!s.singles[a].admissible && !s.singles[c].admissible) continue;
      const auto [lo_a, hi_a] = search_range(in.candidates[a], in.candidate_bounds[a]);
      const auto [lo_c, hi_c] = search_range(in.candidates[c], in.candidate_bounds[c]);
      PairScore ps{a, c, INFINITY, INFINITY, 0.0, 0.0, false, false};
      for (int ga = 0; ga < in.grid_pair; ++ga) {
        const double xa = lo_a + (hi_a - lo_a) * ga / (in.grid_pair - 1);
        const Eigen::VectorXd za = in.z - in.candidates[a].at(xa);
        for (int gc = 0; gc < in.grid_pair; ++gc) {
          const double xc = lo_c + (hi_c - lo_c) * gc / (in.grid_pair - 1);
          const double chi2 = refit_existing(in, za - in.candidates[c].at(xc)).chi2;
          if (chi2 < ps.chi2) {
            ps.chi2 = chi2;
            ps.change_first = xa;
            ps.change_second = xc;
          }
        }
      }
      ps.bic = ps.chi2 + (k.p_e + 2) * k.log_n;
      auto inside = [](double x, const Bounds1& b) { return x > b.lo && x < b.hi && x != 0.0; };
      ps.admissible = inside(ps.change_first, in.candidate_bounds[a]) &&
                      inside(ps.change_second, in.candidate_bounds[c]) && s.singles[a].signature_norm > 0 &&
                      s.singles[c].signature_norm > 0;
      const double pair_critical =
          k.calibrated ? in.null.pair_critical(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(c)) : fit_pair;
      ps.fits = ps.admissible && ps.chi2 <= pair_critical;
      if (ps.admissible) s.pairs.push_back(ps);
    }
}

// The level quantile of one candidate's D_c under the null: calibrated (the two-sided quantile of
// its profile statistic, noise_model.hpp) or chi2_1's.
double rival_critical(const SelectionInput& in, std::size_t c) {
  if (in.null.replicates > 0 && c < in.null.interval_delta.size()) return in.null.interval_delta[c];
  return chi2_quantile(1.0, in.level);
}

// The verdict from the scored selection (singles and pairs sorted best first): its kind, the
// named effects and the reason.
void decide_verdict(const SelectionInput& in, Selection& s) {
  if (!s.gap) {
    s.kind = VerdictKind::no_discrepancy;
    s.reason = "the residual is within the noise (chi2 " + std::to_string(s.chi2_baseline) +
               " <= " + std::to_string(s.chi2_gap_critical) + ")";
    return;
  }
  const CandidateScore* best = s.singles.empty() || !s.singles.front().admissible ? nullptr : &s.singles.front();
  const PairScore* best_pair = s.pairs.empty() ? nullptr : &s.pairs.front();
  const double best_single_bic = best ? best->bic : INFINITY;
  const double best_pair_bic = best_pair && best_pair->fits ? best_pair->bic : INFINITY;
  // Drift against a missing effect: the nested test of the best admissible single candidate.
  s.beyond_drop = best ? best->chi2_drop : 0.0;
  s.beyond = best && s.beyond_drop > s.beyond_critical;
  if (s.existing_fits && !s.beyond) {
    s.kind = VerdictKind::calibration_drift;
    s.reason =
        "re-fitting the existing parameters closes the gap; no candidate improves the fit significantly "
        "(chi2 drop " +
        std::to_string(s.beyond_drop) + " <= " + std::to_string(s.beyond_critical) + ")";
    return;
  }
  // A pair is preferred only with strong evidence over the best single effect (parsimony: a
  // second effect must earn its place).
  if (best_pair && best_pair->fits && best_pair_bic <= best_single_bic - in.strong_bic) {
    s.kind = VerdictKind::named;
    s.effects = {best_pair->first, best_pair->second};
    s.reason = "two effects together fit within the noise and beat every single effect strongly (BIC)";
    return;
  }
  // A single effect is named only with evidence for it (the nested test) and when it is
  // adequate (fits): a candidate that fits but lowers chi2 no more than chance would is no
  // explanation of its own.
  if (best && best->fits && s.beyond) {
    // The answer is ambiguous when a rival explains the gap about as well: a near-parallel one
    // that fits about as well (BIC within near_bic), or any one that is an explanation of its own
    // (it fits within the noise and improves on existing-only significantly: with the effect's
    // presence settled by the best candidate's family-wise test, the rival's own D_c is tested at
    // the level, not family-wise) and which the best does not beat strongly (BIC within
    // strong_bic: Kass & Raftery's "positive" evidence is not enough to name one of two adequate
    // explanations).
    for (std::size_t k = 1; k < s.singles.size(); ++k) {
      const CandidateScore& r = s.singles[k];
      const double bic_gap = r.bic - best->bic;
      if (!r.admissible || bic_gap >= std::max(in.near_bic, in.strong_bic)) continue;
      const double cosine = residual_cosine(in.existing, in.candidates[best->index].at(best->change),
                                            in.candidates[r.index].at(r.change));
      const bool parallel = bic_gap < in.near_bic && cosine >= in.parallel_cosine;
      const bool adequate_rival = r.fits && r.chi2_drop > rival_critical(in, r.index) && bic_gap < in.strong_bic;
      if (parallel || adequate_rival) {
        s.kind = VerdictKind::ambiguous;
        s.effects = {best->index, r.index};
        s.cosine_of_pair = cosine;
        s.reason = parallel ? "two candidates with near-parallel signatures fit equally well"
                            : "two candidates each fit within the noise and the better one does not win strongly "
                              "(BIC difference " +
                                  std::to_string(bic_gap) + " < " + std::to_string(in.strong_bic) + ")";
        return;
      }
    }
    s.kind = VerdictKind::named;
    s.effects = {best->index};
    s.reason = "one candidate fits within the noise with an admissible value and wins by BIC (chi2 drop " +
               std::to_string(s.beyond_drop) + ", critical " + std::to_string(s.beyond_critical) + ")";
    return;
  }
  if (s.existing_fits) {
    // A candidate improves the fit significantly but does not itself fit within the noise, while
    // the re-tuned existing parameters do: the simpler, adequate model.
    s.kind = VerdictKind::calibration_drift;
    s.reason = "re-fitting the existing parameters closes the gap; the significantly better candidate does not fit";
    return;
  }
  s.kind = VerdictKind::unexplained;
  s.reason = best && best->fits
                 ? "the re-tuned existing parameters do not fit within the noise and the best candidate, which does, "
                   "does not improve on them significantly (chi2 drop " +
                       std::to_string(s.beyond_drop) + " <= " + std::to_string(s.beyond_critical) + ")"
                 : "no candidate (or pair) with an admissible value fits the gap within the noise";
}

}  // namespace

Selection select_model(const SelectionInput& in) {
  Selection s;
  const SelectionScale k = selection_scale(in);
  test_gap_and_existing(in, k, s);
  const double fit_single = chi2_quantile(k.n - k.p_e - 1, in.level);
  for (std::size_t c = 0; c < k.m; ++c) s.singles.push_back(score_single(in, k, s, c, fit_single));
  score_pairs(in, k, s);
  std::sort(s.singles.begin(), s.singles.end(), [](const CandidateScore& x, const CandidateScore& y) {
    if (x.admissible != y.admissible) return x.admissible;
    return x.bic < y.bic;
  });
  std::sort(s.pairs.begin(), s.pairs.end(), [](const PairScore& x, const PairScore& y) { return x.bic < y.bic; });
  decide_verdict(in, s);
  return s;
}

}  // namespace scree::calibrate
