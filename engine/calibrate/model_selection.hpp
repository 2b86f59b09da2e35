#pragma once
// Ranking the candidates and the verdict (issue 6, method steps 3 and 5).
//
// Model of the whitened residual z = L^{-1}(y_meas - y_base) around the baseline:
//   z = A_e b_e + sum_c D_c(b_c) + noise,  noise ~ N(0, I),
// A_e the whitened signatures (per unit of parameter) of the existing parameters (linear: they
// are re-tuned by small changes), D_c the whitened response of candidate c to a change b_c,
// interpolated piecewise linearly between paired runs at a few probe changes (so an effect far
// beyond the first probe is still fitted), each change bounded by its range. A model's fit is
// chi^2 = min_b |z - ...|^2: the candidates' changes by a grid search over their probed range,
// the existing ones by bounded least squares (clamping, Lawson & Hanson 1974, ch. 23);
// models are compared by the Bayesian information criterion BIC = chi^2 + k ln n (Schwarz 1978,
// Ann. Stat. 6:461; -2 ln L = chi^2 + const for Gaussian noise of known covariance), with the
// evidence scale of Kass & Raftery (1995, JASA 90:773): a BIC difference above 6 is "strong".
//
// Drift or a missing effect is a nested-model question: "existing only" is "existing +
// candidate" with the candidate's change 0, so it is decided by the likelihood-ratio statistic
// D_c = chi2(existing) - chi2(existing + c) (Wilks 1938, Ann. Math. Stat. 9:60; with the change
// bounded at 0 the null distribution is the chi-bar-square mixture 0.5 chi2_0 + 0.5 chi2_1, Self &
// Liang 1987, JASA 82:605), maximised over the library and compared with its family-wise level
// quantile. That quantile, and every "fits within the noise" threshold, come from the calibrated
// null of noise_model.hpp (calibrate_null) when it is given; without it, chi2 quantiles with
// n - k degrees of freedom and, for max_c D_c, the Bonferroni bound on the chi-bar-square
// (Bonferroni 1936; Holm 1979, Scand. J. Stat. 6:65).
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "calibrate/noise_model.hpp"

namespace scree::calibrate {

struct Bounds1 {
  double lo = 0.0, hi = 0.0;  // allowed parameter change (b) range
};

struct LinearFit {
  Eigen::VectorXd change;  // fitted parameter changes b, one per column
  double chi2 = 0.0;
  bool clamped = false;  // a bound was active: the unconstrained optimum is inadmissible
};

// min |z - X b|^2 with lo <= b <= hi (X may have zero columns).
LinearFit bounded_least_squares(const Eigen::MatrixXd& x, const Eigen::VectorXd& z, const std::vector<Bounds1>& bounds);

// Whitened response of one candidate: deltas[k] at changes[k] (no zero change; the response at
// 0 is 0). The first entry is the smallest probe (its slope is the linear signature).
// Between the probes the response is interpolated per observable by the shape-preserving
// piecewise cubic Hermite interpolant (Fritsch & Carlson 1980, SIAM J. Numer. Anal. 17:238; the
// slopes of Fritsch & Butland 1984, SIAM J. Sci. Stat. Comput. 5:300, as in Moler, Numerical
// Computing with MATLAB, 2004, sec. 3.4 "pchip"): it follows a curved response (cohesion's
// threshold-like stopping) more closely than straight lines between probes a factor 2 apart and
// never overshoots monotone data. `linear` keeps straight lines.
struct CandidateResponse {
  std::vector<double> changes;
  std::vector<Eigen::VectorXd> deltas;
  bool linear = false;

  Eigen::VectorXd at(double change) const;  // through (0, 0); held beyond the probed range
  Eigen::VectorXd slope() const { return deltas.front() / changes.front(); }
  double lowest() const;  // the probed range, 0 included
  double highest() const;
};

struct SelectionInput {
  Eigen::VectorXd z;                     // whitened residual
  Eigen::MatrixXd existing;              // n x p_e whitened existing signatures
  std::vector<Bounds1> existing_bounds;  // p_e
  std::vector<CandidateResponse> candidates;
  std::vector<Bounds1> candidate_bounds;
  double level = 0.95;                   // of the gap and fit-within-noise tests
  double strong_bic = 6.0;               // Kass & Raftery "strong"
  double near_bic = 2.0;                 // "not worth more than a bare mention"
  double parallel_cosine = 0.9;          // near-parallel signatures (after removing A_e)
  int grid_single = 81, grid_pair = 25;  // grid points of the candidates' change searches
  NullCalibration null;                  // calibrated critical values (replicates 0: chi2 quantiles)
};

struct CandidateScore {
  std::size_t index = 0;
  double chi2 = 0.0;       // existing + this candidate
  double chi2_drop = 0.0;  // chi2(existing only) - chi2
  double bic = 0.0;
  double change = 0.0;          // fitted parameter change
  bool admissible = true;       // not clamped at a bound, and the signature is not zero
  bool fits = false;            // chi2 within the noise (chi2 <= its critical value)
  double critical = 0.0;        // the level quantile of chi2(existing + this candidate) under the null
  double signature_norm = 0.0;  // |a_c| after removing what A_e explains (whitened, per unit)
};

struct PairScore {
  std::size_t first = 0, second = 0;
  double chi2 = 0.0, bic = 0.0;
  double change_first = 0.0, change_second = 0.0;
  bool admissible = true, fits = false;
};

enum class VerdictKind { named, ambiguous, unexplained, no_discrepancy, calibration_drift };
std::string to_string(VerdictKind kind);

struct Selection {
  std::size_t observables = 0;
  double chi2_baseline = 0.0;  // |z|^2
  double chi2_gap_critical = 0.0;
  bool gap = false;
  LinearFit existing_fit;
  double bic_existing = 0.0;
  bool existing_fits = false;
  double existing_critical = 0.0;
  // Nested test of the best single candidate against the existing-only fit: its chi2 drop D and
  // the family-wise critical value of max_c D_c; `beyond` when D exceeds it.
  double beyond_drop = 0.0, beyond_critical = 0.0;
  bool beyond = false;
  bool calibrated_null = false;         // the critical values come from calibrate_null
  std::vector<CandidateScore> singles;  // ranked: best BIC first
  std::vector<PairScore> pairs;         // ranked: best BIC first (admissible ones)
  VerdictKind kind = VerdictKind::no_discrepancy;
  std::vector<std::size_t> effects;  // candidate indices named (or the ambiguous pair)
  double cosine_of_pair = 0.0;       // ambiguous: |cos| of the two signatures
  std::string reason;                // one line, for people
};

// |cos| of the angle between u and v after projecting out the columns of `a`.
double residual_cosine(const Eigen::MatrixXd& a, const Eigen::VectorXd& u, const Eigen::VectorXd& v);
// v minus its least-squares projection on the columns of `a`.
Eigen::VectorXd remove_span(const Eigen::MatrixXd& a, const Eigen::VectorXd& v);

Selection select_model(const SelectionInput& in);

}  // namespace scree::calibrate
