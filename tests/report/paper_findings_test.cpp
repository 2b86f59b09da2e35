#include "report/paper_findings.hpp"

#include <gtest/gtest.h>

#include "synthetic_results.hpp"

namespace scree::report {
namespace {

std::vector<ResultCase> cases_of(const std::vector<test::SyntheticCase>& synthetic) {
  return make_cases(test::documents(synthetic));
}

TEST(PaperFindings, AllHoldOnPaperLikeCases) {
  const auto findings = check_paper_findings(cases_of(test::paper_like_cases()));
  ASSERT_EQ(findings.size(), 5u);
  for (const Finding& f : findings) {
    EXPECT_TRUE(f.checked) << f.id;
    EXPECT_TRUE(f.holds) << f.id << ": " << f.detail;
    EXPECT_FALSE(f.detail.empty());
  }
  EXPECT_EQ(findings[0].id, "runout_grows_with_phi");
  EXPECT_NE(findings[0].detail.find("Φ_L = 0 %: 1.000 m → Φ_L = 33.3 %: 1.400 m"), std::string::npos)
      << findings[0].detail;
  // Early energy: 1.0 J against the highest other, 0.02 J: ratio 50.
  EXPECT_NE(findings[2].detail.find("= 50.0"), std::string::npos) << findings[2].detail;
  EXPECT_NE(findings[2].detail.find("mean over t < 2.00 s"), std::string::npos);
  // x50 of the large grains at 1.5 m, of the small ones at 0.8 m.
  EXPECT_NE(findings[1].detail.find("x50 large 1.500 m vs small 0.800 m"), std::string::npos) << findings[1].detail;
}

TEST(PaperFindings, OrderOfTheInputDoesNotMatter) {
  auto synthetic = test::paper_like_cases();
  std::swap(synthetic[0], synthetic[3]);
  for (const Finding& f : check_paper_findings(cases_of(synthetic))) EXPECT_TRUE(f.holds) << f.id;
}

TEST(PaperFindings, RunoutThatShrinksFails) {
  auto synthetic = test::paper_like_cases();
  synthetic[2].x95_m = 1.2;  // Φ_L = 66.7 % below Φ_L = 33.3 %
  const Finding f = check_runout_grows(cases_of(synthetic));
  EXPECT_TRUE(f.checked);
  EXPECT_FALSE(f.holds);
  EXPECT_NE(f.detail.find("1.200 m (not above the previous)"), std::string::npos) << f.detail;
}

TEST(PaperFindings, MissingRunoutCannotBeChecked) {
  auto synthetic = test::paper_like_cases();
  synthetic[3].x95_m.reset();
  const Finding f = check_runout_grows(cases_of(synthetic));
  EXPECT_FALSE(f.checked);
  EXPECT_FALSE(f.holds);
  EXPECT_NE(f.detail.find("no x95 for Φ_L = 100 %"), std::string::npos) << f.detail;
}

TEST(PaperFindings, LargeUpstreamOfSmallFails) {
  auto synthetic = test::paper_like_cases();
  synthetic[1].x50_large_m = 0.5;  // Φ_L = 33.3 %: large grains behind the small ones
  const Finding f = check_large_downstream(cases_of(synthetic));
  EXPECT_TRUE(f.checked);
  EXPECT_FALSE(f.holds);
  EXPECT_NE(f.detail.find("not downstream"), std::string::npos) << f.detail;
}

TEST(PaperFindings, NoMixtureCannotCheckSegregation) {
  auto synthetic = test::paper_like_cases();
  synthetic.erase(synthetic.begin() + 1, synthetic.begin() + 3);
  const auto cases = cases_of(synthetic);
  EXPECT_FALSE(check_large_downstream(cases).checked);
  EXPECT_FALSE(check_segregation(cases).checked);
  EXPECT_TRUE(check_early_energy(cases).holds);
}

TEST(PaperFindings, SmallEnergyRatioFails) {
  auto synthetic = test::paper_like_cases();
  synthetic[3].early_energy_j = 0.1;  // 5 × the highest other
  const Finding f = check_early_energy(cases_of(synthetic));
  EXPECT_TRUE(f.checked);
  EXPECT_FALSE(f.holds);
  EXPECT_NE(f.detail.find("= 5.0"), std::string::npos) << f.detail;
}

TEST(PaperFindings, EarlyWindowShrinksForShortRuns) {
  auto docs = test::documents(test::paper_like_cases());
  // Cut every series to t <= 1.0 s: the window becomes 0.5 s.
  for (auto& doc : docs)
    for (auto& [key, values] : doc["series"].items()) values.erase(values.begin() + 11, values.end());
  const Finding f = check_early_energy(make_cases(docs));
  EXPECT_NE(f.detail.find("mean over t < 0.50 s"), std::string::npos) << f.detail;
}

TEST(PaperFindings, EnergyNeedsTheLargeOnlyCase) {
  auto synthetic = test::paper_like_cases();
  synthetic.pop_back();
  const Finding f = check_early_energy(cases_of(synthetic));
  EXPECT_FALSE(f.checked);
  EXPECT_NE(f.detail.find("no Φ_L = 100 % case"), std::string::npos) << f.detail;
}

TEST(PaperFindings, CoordinationFailures) {
  auto low_start = test::paper_like_cases();
  low_start[0].z_start = 3.0;
  Finding f = check_coordination(cases_of(low_start));
  EXPECT_FALSE(f.holds);
  EXPECT_NE(f.detail.find("[start ≤ 4]"), std::string::npos) << f.detail;

  auto dense_large = test::paper_like_cases();
  dense_large[3].z_end = 2.5;  // Φ_L = 100 % ends dense
  f = check_coordination(cases_of(dense_large));
  EXPECT_FALSE(f.holds);
  EXPECT_NE(f.detail.find("[final ≥ 2]"), std::string::npos) << f.detail;

  auto no_drop = test::paper_like_cases();
  no_drop[1].z_min = 1.5;
  f = check_coordination(cases_of(no_drop));
  EXPECT_FALSE(f.holds);
  EXPECT_NE(f.detail.find("min ≥ 1"), std::string::npos) << f.detail;
}

TEST(PaperFindings, SegregationFailures) {
  auto weak = test::paper_like_cases();
  weak[2].alpha_end = 0.7;
  Finding f = check_segregation(cases_of(weak));
  EXPECT_TRUE(f.checked);
  EXPECT_FALSE(f.holds);
  EXPECT_NE(f.detail.find("final < 0.8"), std::string::npos) << f.detail;

  auto flat = test::paper_like_cases();
  flat[1].alpha_start = 0.88;  // ends at 0.9: no rise to speak of
  f = check_segregation(cases_of(flat));
  EXPECT_FALSE(f.holds);
  EXPECT_NE(f.detail.find("rise < 0.05"), std::string::npos) << f.detail;
}

TEST(PaperFindings, FailingSetFailsEveryFinding) {
  auto synthetic = test::paper_like_cases();
  synthetic[3].x95_m = 0.9;
  synthetic[1].x50_large_m = 0.5;
  synthetic[3].early_energy_j = 0.05;
  synthetic[0].z_start = 3.0;
  synthetic[2].alpha_end = 0.6;
  for (const Finding& f : check_paper_findings(cases_of(synthetic))) {
    EXPECT_TRUE(f.checked) << f.id;
    EXPECT_FALSE(f.holds) << f.id << ": " << f.detail;
  }
}

}  // namespace
}  // namespace scree::report
