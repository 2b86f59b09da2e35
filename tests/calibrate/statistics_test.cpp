// The workflow's statistical pieces against known answers: chi-square quantiles, covariance
// shrinkage, whitening, bounded least squares, the model selection rules on hand-made vectors,
// curve quantiles and the experiment parser's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "calibrate/experiment.hpp"
#include "calibrate/model_selection.hpp"
#include "calibrate/noise_model.hpp"
#include "calibrate/observables_vector.hpp"
#include "calibrate/response_surface.hpp"
#include "synthetic_experiment.hpp"
#include "trial_runner.hpp"

namespace scree::calibrate {
namespace {

// A run whose grains all left the channel, or whose coarse species did, still gives observations:
// the missing quantiles and runout censored at the grid's last edge, the front-tail share 100 %
// (issue 15: such runs stopped the workflow with "deposit has no curve 'all'").
TEST(Observables, RunsThatLostTheirGrainsAreCensoredNotErrors) {
  const ObservableLayout layout = make_layout({0.5, 1.0, 1.5, 2.0}, {"all", "small", "large"}, "large");
  DepositCurves nothing_left;  // no curves, no runout
  const Eigen::VectorXd y0 = observe(layout, nothing_left);
  ASSERT_EQ(static_cast<std::size_t>(y0.size()), layout.size());
  for (Eigen::Index i = 0; i + 1 < y0.size(); ++i)
    EXPECT_DOUBLE_EQ(y0[i], 2.0) << layout.names[static_cast<std::size_t>(i)];
  EXPECT_DOUBLE_EQ(y0[y0.size() - 1], 100.0);

  // The small grains stayed (all by 1.0 m), the large left: their quantiles at the last edge.
  DepositCurves small_only{{0.5, 1.0, 1.5, 2.0}, {{"all", {20, 40, 40, 40}}, {"small", {50, 100, 100, 100}}}, 0.9, {}};
  const Eigen::VectorXd y = observe(layout, small_only);
  for (std::size_t i = 0; i < layout.size(); ++i) {
    EXPECT_TRUE(std::isfinite(y[static_cast<Eigen::Index>(i)])) << layout.names[i];
    if (layout.names[i].find("_large_") != std::string::npos) {
      EXPECT_DOUBLE_EQ(y[static_cast<Eigen::Index>(i)], 2.0) << layout.names[i];
    }
  }
  EXPECT_DOUBLE_EQ(y[2], 2.0);  // x50 of all: only 40 % of the released mass stayed, censored
  EXPECT_LE(y[7], 1.0);         // x50 of the small grains: within the first metre
  EXPECT_DOUBLE_EQ(y[static_cast<Eigen::Index>(layout.size()) - 2], 0.9);  // the runout as measured
}

// A measured curve that reaches 95 % only in the last bins (grains rolled off the channel's end)
// has its x95 censored: the layout drops that level and observes the curve's share on the grid
// instead, which runs that lost more or fewer grains than the measurement give without a bound.
TEST(Observables, LevelsTheMeasurementReachesOnlyAtTheGridsEndAreReplacedByTheShareOnTheGrid) {
  const std::vector<double> grid = {0.2, 0.4, 0.6, 0.8, 1.0};
  // 96 % of the released mass on the grid, 95 % reached in the last bin: x95 censored.
  DepositCurves measured{grid, {{"all", {30, 60, 80, 90, 96}}}, 0.7, {}};
  LayoutCase lc{"", {"all"}, "", 0, {}};
  censor_levels(lc, grid, {&measured});
  ASSERT_EQ(lc.levels, std::vector<std::size_t>{4});  // x05, x25, x50, x75 (75 % by 0.6 m)
  const ObservableLayout layout = make_layout(grid, std::vector<LayoutCase>{lc});
  ASSERT_EQ(layout.names, (std::vector<std::string>{"x05_all_m", "x25_all_m", "x50_all_m", "x75_all_m",
                                                    "all_on_grid_percent", "runout_m"}));
  EXPECT_EQ(layout.kinds[4], ObservableKind::share_on_grid);
  EXPECT_EQ(layout.units[4], "%");
  const Eigen::VectorXd y = observe(layout, measured);
  EXPECT_NEAR(y[2], 0.2 + 0.2 * 20.0 / 30.0, 1e-12);  // x50 within the second bin
  EXPECT_DOUBLE_EQ(y[4], 96.0);
  // A run that lost more grains: its share is lower, not pinned at the grid's end as its x95 was.
  const DepositCurves lossy{grid, {{"all", {30, 60, 80, 88, 91}}}, 0.7, {}};
  EXPECT_DOUBLE_EQ(observe(layout, lossy)[4], 91.0);
  // A curve the run lacks has nothing on the grid.
  EXPECT_DOUBLE_EQ(observe(layout, DepositCurves{})[4], 0.0);

  // A measurement that holds all its mass well within the grid keeps every level, and no share.
  DepositCurves inside{grid, {{"all", {50, 100, 100, 100, 100}}}, 0.3, {}};
  LayoutCase all_levels{"", {"all"}, "", 0, {}};
  censor_levels(all_levels, grid, {&inside});
  // ... unless a baseline run reaches 95 % only in the last bin: then the level is censored there.
  LayoutCase with_run{"", {"all"}, "", 0, {}};
  censor_levels(with_run, grid, {&inside, &measured});
  EXPECT_EQ(with_run.levels, std::vector<std::size_t>{4});
  EXPECT_EQ(all_levels.levels, std::vector<std::size_t>{5});
  EXPECT_EQ(make_layout(grid, std::vector<LayoutCase>{all_levels}).size(), 6u);
}

TEST(Chi2Quantile, MatchesTables) {
  // Abramowitz & Stegun table 26.8.
  EXPECT_NEAR(chi2_quantile(1, 0.95), 3.841, 0.001);  // Wilson-Hilferty gave 3.747
  EXPECT_NEAR(chi2_quantile(10, 0.95), 18.307, 0.001);
  EXPECT_NEAR(chi2_quantile(17, 0.95), 27.587, 0.001);
  EXPECT_NEAR(chi2_quantile(30, 0.99), 50.892, 0.001);
  EXPECT_NEAR(normal_quantile(0.975), 1.959964, 1e-6);
}

TEST(NoiseModel, WhitenedResidualsOfTheNullHaveUnitVariance) {
  // Correlated 4-d Gaussian noise: the whitened residual of new draws has E|z|^2 ~ n.
  Rng rng(5);
  const Eigen::Index n = 4;
  Eigen::MatrixXd mix(n, n);
  mix << 1, 0, 0, 0, 0.9, 0.4, 0, 0, 0.5, 0.5, 0.5, 0, 0, 0, 0, 2;
  auto draw = [&] {
    Eigen::VectorXd g(n);
    for (Eigen::Index i = 0; i < n; ++i) g[i] = testing::normal(rng);
    return Eigen::VectorXd(mix * g);
  };
  // Many seeds: the shrinkage intensity goes to 0 and C to the true covariance (with few seeds
  // the shrunk C over-states the variance across correlated directions: a conservative test).
  Eigen::MatrixXd base(400, n);
  for (Eigen::Index k = 0; k < 400; ++k) base.row(k) = draw().transpose();
  const NoiseModel m = make_noise_model(base, Eigen::MatrixXd(0, n), Eigen::VectorXd::Zero(n));
  EXPECT_EQ(m.source, "seeds+default");
  EXPECT_GE(m.shrinkage, 0.0);
  EXPECT_LE(m.shrinkage, 1.0);
  double sum = 0.0;
  for (int k = 0; k < 2000; ++k) sum += m.whiten(Eigen::VectorXd(draw() - m.mean)).squaredNorm();
  EXPECT_LT(m.shrinkage, 0.05);
  // A new draw minus the K-seed mean has covariance S (1 + 1/K), which C holds: E|z|^2 = n.
  EXPECT_NEAR(sum / 2000.0, static_cast<double>(n), 0.35);
}

TEST(Shrinkage, IsStrongForFewSamplesOfIndependentNoise) {
  Rng rng(9);
  Eigen::MatrixXd x(5, 12);
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (Eigen::Index j = 0; j < x.cols(); ++j) x(i, j) = testing::normal(rng);
  double lambda = 0.0;
  shrunk_covariance(x, &lambda);
  EXPECT_GT(lambda, 0.5) << "5 samples of 12 independent values: the correlations are mostly noise";
}

TEST(BoundedLeastSquares, ClampsAtTheBoundAndRefitsTheRest) {
  Eigen::MatrixXd x(3, 2);
  x << 1, 0, 0, 1, 1, 1;
  const Eigen::VectorXd z = (Eigen::VectorXd(3) << 2.0, 1.0, 3.0).finished();
  const LinearFit free = bounded_least_squares(x, z, {{-10, 10}, {-10, 10}});
  EXPECT_NEAR(free.change[0], 2.0, 1e-12);
  EXPECT_NEAR(free.change[1], 1.0, 1e-12);
  EXPECT_FALSE(free.clamped);
  const LinearFit bounded = bounded_least_squares(x, z, {{0, 1}, {-10, 10}});
  EXPECT_DOUBLE_EQ(bounded.change[0], 1.0);
  EXPECT_NEAR(bounded.change[1], 1.5, 1e-12);  // min (1-b)^2 + (2-b)^2
  EXPECT_TRUE(bounded.clamped);
}

// Hand-made whitened signatures in 12 dimensions.
struct Toy {
  Eigen::VectorXd e1, c1, c2, c3;
  Toy() : e1(12), c1(12), c2(12), c3(12) {
    for (int i = 0; i < 12; ++i) {
      e1[i] = 1.0;
      c1[i] = i < 6 ? 1.0 : -1.0;
      c2[i] = std::sin(0.7 * i);
      c3[i] = c1[i] + 0.15 * std::cos(2.1 * i);  // near-parallel to c1
    }
  }
  static CandidateResponse linear(const Eigen::VectorXd& a) { return {{1.0, 3.0, 9.0}, {a, 3.0 * a, 9.0 * a}}; }
  SelectionInput input(const Eigen::VectorXd& z, bool with_c3) const {
    SelectionInput in;
    in.z = z;
    in.existing = Eigen::MatrixXd(e1);
    in.existing_bounds = {{-100, 100}};
    in.candidates = {linear(c1), linear(c2)};
    in.candidate_bounds = {{0, 100}, {0, 100}};
    if (with_c3) {
      in.candidates.push_back(linear(c3));
      in.candidate_bounds.push_back({0, 100});
    }
    return in;
  }
  Eigen::VectorXd small_noise() const {
    Eigen::VectorXd n(12);
    for (int i = 0; i < 12; ++i) n[i] = 0.3 * std::cos(1.3 * i + 0.4);
    return n;
  }
};

TEST(ModelSelection, VerdictsOnHandMadeSignatures) {
  const Toy t;
  EXPECT_EQ(select_model(t.input(t.small_noise(), false)).kind, VerdictKind::no_discrepancy);
  EXPECT_EQ(select_model(t.input(t.small_noise() + 3.0 * t.e1, false)).kind, VerdictKind::calibration_drift);
  const Selection named = select_model(t.input(t.small_noise() + 0.5 * t.e1 + 2.0 * t.c2, false));
  ASSERT_EQ(named.kind, VerdictKind::named);
  ASSERT_EQ(named.effects.size(), 1u);
  EXPECT_EQ(named.effects[0], 1u);
  const Selection amb = select_model(t.input(t.small_noise() + 2.0 * t.c1, true));
  ASSERT_EQ(amb.kind, VerdictKind::ambiguous);
  EXPECT_GT(amb.cosine_of_pair, 0.9);
  // A negative value of a candidate that only exists >= 0 is inadmissible: nothing explains it.
  Eigen::VectorXd odd(12);
  for (int i = 0; i < 12; ++i) odd[i] = (i % 3 == 0 ? 4.0 : -2.0);
  EXPECT_EQ(select_model(t.input(t.small_noise() - 2.5 * t.c2 + odd, false)).kind, VerdictKind::unexplained);
}

TEST(ModelSelection, ARivalThatAlsoFitsAndIsNotBeatenStronglyMakesTheAnswerAmbiguous) {
  // The truth is c2. A rival c4 whose signature is not near-parallel to it (cosine 0.88 < 0.9
  // after removing the existing e1) fits the gap within the noise too: with a gap of chi2 23 its
  // own chi2 is (1 - 0.88^2) 23 = 5.2, below the fit's critical value (chi2_10 at 95 %: 18.3), and
  // c2 beats it by BIC 5.2 < 6 only ("positive", not "strong"): ambiguous, not named. With a
  // gap of chi2 60 the rival still fits (13.5) but loses strongly: c2 is named.
  const Toy t;
  const Eigen::MatrixXd e(t.e1);
  const Eigen::VectorXd u = remove_span(e, t.c2).normalized();
  Eigen::VectorXd q = remove_span(e, t.c1);
  q -= q.dot(u) * u;
  q.normalize();
  const double cosine = 0.88;
  const Eigen::VectorXd c4 = cosine * u + std::sqrt(1.0 - cosine * cosine) * q;
  SelectionInput in;
  in.existing = e;
  in.existing_bounds = {{-100, 100}};
  in.candidates = {Toy::linear(t.c2), Toy::linear(c4)};
  in.candidate_bounds = {{0, 100}, {0, 100}};
  in.z = std::sqrt(23.0) * u;
  const Selection close = select_model(in);
  ASSERT_TRUE(close.gap);
  ASSERT_EQ(close.singles.size(), 2u);
  EXPECT_EQ(close.singles[0].index, 0u);
  EXPECT_TRUE(close.singles[1].fits);
  EXPECT_GT(close.singles[1].chi2_drop, close.beyond_critical);
  EXPECT_LT(close.singles[1].bic - close.singles[0].bic, in.strong_bic);
  EXPECT_GT(close.singles[1].bic - close.singles[0].bic, in.near_bic);
  ASSERT_EQ(close.kind, VerdictKind::ambiguous);
  EXPECT_EQ(close.effects, (std::vector<std::size_t>{0u, 1u}));
  EXPECT_NEAR(close.cosine_of_pair, cosine, 1e-9);
  EXPECT_NE(close.reason.find("each fit within the noise"), std::string::npos) << close.reason;
  in.z = std::sqrt(60.0) * u;
  const Selection clear = select_model(in);
  EXPECT_TRUE(clear.singles[1].fits);
  EXPECT_GT(clear.singles[1].bic - clear.singles[0].bic, in.strong_bic);
  ASSERT_EQ(clear.kind, VerdictKind::named);
  EXPECT_EQ(clear.effects, std::vector<std::size_t>{0u});
}

TEST(ModelSelection, ACandidateSignificantlyBeyondDriftIsNamedEvenWhenDriftFits) {
  // Existing-only fits within the noise, but c2 lowers chi2 by 7: beyond the family-wise critical
  // value of the nested test (2 one-sided candidates, Bonferroni: 3.84), short of the old rule's
  // "strong" BIC evidence (6 + ln 12 = 8.5). A pure drift (3 e1) stays drift.
  const Toy t;
  const Eigen::VectorXd c2_perp = remove_span(Eigen::MatrixXd(t.e1), t.c2);
  const double beta = std::sqrt(7.0) / c2_perp.norm();
  const Selection s = select_model(t.input(t.small_noise() + 3.0 * t.e1 + beta * t.c2, false));
  EXPECT_TRUE(s.existing_fits);
  EXPECT_NEAR(s.beyond_critical, 3.84, 0.01);
  EXPECT_GT(s.beyond_drop, s.beyond_critical);
  EXPECT_LT(s.beyond_drop, 6.0 + std::log(12.0));
  ASSERT_EQ(s.kind, VerdictKind::named);
  EXPECT_EQ(s.effects, std::vector<std::size_t>{1u});
  const Selection d = select_model(t.input(t.small_noise() + 3.0 * t.e1, false));
  EXPECT_EQ(d.kind, VerdictKind::calibration_drift);
  EXPECT_LT(d.beyond_drop, d.beyond_critical);
}

TEST(ModelSelection, UsesTheCalibratedCriticalValuesWhenGiven) {
  const Toy t;
  SelectionInput in = t.input(t.small_noise() + 0.5 * t.e1 + 2.0 * t.c2, false);
  in.null.replicates = 1;
  in.null.gap_critical = 1e6;  // a null under which this residual is ordinary
  in.null.existing_critical = 1e6;
  in.null.single_critical = {1e6, 1e6};
  in.null.pair_critical = Eigen::MatrixXd::Constant(2, 2, 1e6);
  in.null.beyond_critical = 1e6;
  const Selection s = select_model(in);
  EXPECT_TRUE(s.calibrated_null);
  EXPECT_EQ(s.kind, VerdictKind::no_discrepancy);
  EXPECT_DOUBLE_EQ(s.chi2_gap_critical, 1e6);
}

// The gap test's size when C is estimated from K = 6 seeds and the seed part dominates it: each
// observable's variance then has 5 degrees of freedom and z_i^2 the tail of F(1, 5) rather than
// chi2_1, so the chi2_n quantile rejects far too often; the bootstrap-calibrated critical value
// brings the size back to about the level. (A mild common mode is included.)
TEST(NullCalibration, RestoresTheGapTestSizeWithFewSeeds) {
  Rng rng(17);
  const Eigen::Index n = 8;
  const std::size_t k_seeds = 6;
  Eigen::VectorXd common(n), own(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    common[i] = 0.005;
    own[i] = 0.02 * (1.0 + 0.1 * static_cast<double>(i));
  }
  const Eigen::VectorXd meas_sd = Eigen::VectorXd::Constant(n, 0.005);
  auto seed_draw = [&] {
    const double g = testing::normal(rng);
    Eigen::VectorXd y(n);
    for (Eigen::Index i = 0; i < n; ++i) y[i] = common[i] * g + own[i] * testing::normal(rng);
    return y;
  };
  const int experiments = 300;
  int reject_nominal = 0, reject_calibrated = 0;
  double sum_critical = 0.0;
  for (int e = 0; e < experiments; ++e) {
    Eigen::MatrixXd base(static_cast<Eigen::Index>(k_seeds), n);
    for (std::size_t k = 0; k < k_seeds; ++k) base.row(static_cast<Eigen::Index>(k)) = seed_draw().transpose();
    Eigen::VectorXd measured = seed_draw();
    for (Eigen::Index i = 0; i < n; ++i) measured[i] += meas_sd[i] * testing::normal(rng);
    const NoiseModel m = make_noise_model(base, Eigen::MatrixXd(0, n), meas_sd);
    const double t0 = m.whiten(Eigen::VectorXd(measured - m.mean)).squaredNorm();
    NullModelInput in;
    in.existing = Eigen::MatrixXd(n, 0);
    in.candidates = Eigen::MatrixXd(n, 0);
    in.replicates = 400;
    in.seed = static_cast<std::uint64_t>(e + 1);
    const NullCalibration c = calibrate_null(m, in);
    ASSERT_EQ(c.replicates, 400u);
    sum_critical += c.gap_critical;
    reject_nominal += t0 > chi2_quantile(static_cast<double>(n), 0.95);
    reject_calibrated += t0 > c.gap_critical;
  }
  const double nominal = reject_nominal / static_cast<double>(experiments);
  const double calibrated = reject_calibrated / static_cast<double>(experiments);
  SCOPED_TRACE("size nominal " + std::to_string(nominal) + ", calibrated " + std::to_string(calibrated) +
               ", mean calibrated critical " + std::to_string(sum_critical / experiments));
  EXPECT_GT(sum_critical / experiments, chi2_quantile(static_cast<double>(n), 0.95));
  EXPECT_GT(nominal, 0.09);
  EXPECT_LT(calibrated, 0.09);
  EXPECT_LT(calibrated, nominal);
  std::cout << "gap test size with K = 6 seeds: chi2_n " << nominal << ", calibrated " << calibrated << "\n";
}

TEST(NullCalibration, MatchesChiSquareWhenTheNoiseIsKnown) {
  // Many seeds of independent noise: C is nearly exact and every statistic is nearly chi2 (the
  // existing fit removes 1 dof, a one-sided candidate beyond it is chi-bar-square).
  Rng rng(3);
  const Eigen::Index n = 10;
  Eigen::MatrixXd base(200, n);
  for (Eigen::Index k = 0; k < base.rows(); ++k)
    for (Eigen::Index i = 0; i < n; ++i) base(k, i) = 0.1 * testing::normal(rng);
  const NoiseModel m = make_noise_model(base, Eigen::MatrixXd(0, n), Eigen::VectorXd::Constant(n, 0.1));
  NullModelInput in;
  in.existing = Eigen::MatrixXd::Constant(n, 1, 1.0);
  in.candidates = Eigen::MatrixXd(n, 1);
  for (Eigen::Index i = 0; i < n; ++i) in.candidates(i, 0) = static_cast<double>(i);
  in.candidate_lo = {0.0};
  in.candidate_hi = {1.0};
  in.replicates = 2000;
  const NullCalibration c = calibrate_null(m, in);
  EXPECT_NEAR(c.gap_critical, chi2_quantile(10, 0.95), 1.0);
  EXPECT_NEAR(c.gap_mean, 10.0, 0.3);
  EXPECT_NEAR(c.existing_critical, chi2_quantile(9, 0.95), 1.0);
  EXPECT_NEAR(c.beyond_critical, 2.71, 0.4);                       // chi-bar-square: chi2_1 at 0.90
  EXPECT_NEAR(c.interval_delta[0], 3.84, 0.5);                     // two-sided chi2_1
  EXPECT_NEAR(c.single_critical[0], chi2_quantile(9, 0.95), 1.2);  // one-sided: between 8 and 9 dof
}

TEST(CandidateResponse, ShapePreservingCubicFollowsACurvedResponse) {
  // y = c^2 probed at 1, 2, 4, 8: at c = 3 straight lines give 10, pchip 9.04 (hand-computed
  // Fritsch-Butland slopes 3.857 at 2 and 7.714 at 4), the truth 9.
  CandidateResponse r;
  for (double c : {1.0, 2.0, 4.0, 8.0}) {
    r.changes.push_back(c);
    r.deltas.push_back(Eigen::VectorXd::Constant(1, c * c));
  }
  EXPECT_NEAR(r.at(3.0)[0], 9.036, 0.001);
  EXPECT_DOUBLE_EQ(r.at(4.0)[0], 16.0);
  EXPECT_DOUBLE_EQ(r.at(20.0)[0], 64.0);  // held beyond the probes
  r.linear = true;
  EXPECT_DOUBLE_EQ(r.at(3.0)[0], 10.0);
  // Monotone data with a plateau: no overshoot.
  CandidateResponse step;
  step.changes = {1.0, 2.0, 3.0};
  for (double y : {1.0, 1.0, 5.0}) step.deltas.push_back(Eigen::VectorXd::Constant(1, y));
  for (double c = 0.0; c <= 3.0; c += 0.05) {
    EXPECT_GE(step.at(c)[0], -1e-12) << c;
    EXPECT_LE(step.at(c)[0], 5.0 + 1e-12) << c;
    if (c >= 1.0 && c <= 2.0) {
      EXPECT_NEAR(step.at(c)[0], 1.0, 1e-12) << c;
    }
  }
}

TEST(ClopperPearson, MatchesPublishedIntervals) {
  // Exact binomial intervals (e.g. the tables of Collett, Modelling Binary Data, 2003, or
  // R's binom.test).
  auto [lo, hi] = testing::clopper_pearson(2, 30);
  EXPECT_NEAR(lo, 0.0082, 0.0002);
  EXPECT_NEAR(hi, 0.2207, 0.0002);
  std::tie(lo, hi) = testing::clopper_pearson(0, 30);
  EXPECT_EQ(lo, 0.0);
  EXPECT_NEAR(hi, 0.1157, 0.0002);
  std::tie(lo, hi) = testing::clopper_pearson(5, 100);
  EXPECT_NEAR(lo, 0.0164, 0.0002);
  EXPECT_NEAR(hi, 0.1128, 0.0002);
}

TEST(CurveQuantile, InterpolatesLinearlyWithinTheWeighingBin) {
  const std::vector<double> x = {0.2, 0.4, 0.6, 0.8};
  const std::vector<double> p = {25, 50, 75, 100};  // uniform mass on [0, 0.8]
  EXPECT_NEAR(curve_quantile_m(x, p, 0.5), 0.4, 1e-12);
  EXPECT_NEAR(curve_quantile_m(x, p, 0.1), 0.08, 1e-12);
  EXPECT_NEAR(curve_quantile_m(x, p, 0.95), 0.76, 1e-12);
  const std::vector<double> r = resample({0.0, 1.0}, {0.0, 100.0}, {-1.0, 0.25, 2.0});
  EXPECT_DOUBLE_EQ(r[0], 0.0);
  EXPECT_DOUBLE_EQ(r[1], 25.0);
  EXPECT_DOUBLE_EQ(r[2], 100.0);
}

TEST(ResponseSurface, FindsTheMinimumOfAQuadraticResponseAndItsInterval) {
  // One observable y = 2u + u^2 measured 1.25 (u* = 0.5) with sigma 0.1.
  NoiseModel noise;
  noise.mean = Eigen::VectorXd::Zero(1);
  noise.covariance = Eigen::MatrixXd::Constant(1, 1, 0.01);
  noise.cholesky_l = Eigen::MatrixXd::Constant(1, 1, 0.1);
  std::vector<std::vector<double>> design;
  Eigen::MatrixXd means(5, 1);
  for (int i = 0; i < 5; ++i) {
    const double u = 0.25 * i;
    design.push_back({u});
    means(i, 0) = 2 * u + u * u;
  }
  const SurfaceFit f = fit_response_surface(design, means, {0.0}, {1.0}, Eigen::VectorXd::Constant(1, 1.25), noise);
  EXPECT_NEAR(f.optimum[0], 0.5, 0.005);
  // chi2 = ((y - 1.25)/0.1)^2 <= 3.84  <=>  |y - 1.25| <= 0.196, dy/du = 3 at u* -> +-0.065.
  EXPECT_NEAR(f.interval_lo, 0.5 - 0.0653, 0.006);
  EXPECT_NEAR(f.interval_hi, 0.5 + 0.0653, 0.006);
}

TEST(ExperimentParse, ReportsEveryProblemAtItsPointer) {
  const nlohmann::json doc = nlohmann::json::parse(R"({
    "name": "bad",
    "deposit": {"x_m": [0.2, 0.2, 0.6], "cumulative_percent": {"all": [10, 5, 120], "small": [1, 2]}},
    "repeats": [{"x_m": [0.2, 0.4], "cumulative_percent": {}}]
  })");
  const ExperimentParse p = parse_experiment(doc);
  EXPECT_FALSE(p.experiment);
  std::vector<std::string> pointers;
  for (const FieldError& e : p.errors) pointers.push_back(e.pointer);
  for (const char* want : {"/deposit/x_m/1", "/deposit/cumulative_percent/all/1", "/deposit/cumulative_percent/all/2",
                           "/deposit/cumulative_percent/small", "/runout_m", "/repeats/0/cumulative_percent/all"})
    EXPECT_NE(std::find(pointers.begin(), pointers.end(), want), pointers.end()) << want;
}

}  // namespace
}  // namespace scree::calibrate
