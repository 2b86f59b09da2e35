// The workflow with a batch simulator (the server's job queue) and its stage callback: the same
// report as with the per-run simulator, every batch distinct and new, stages in order.
#include <gtest/gtest.h>

#include <set>

#include "calibrate/candidates.hpp"
#include "calibrate/report_json.hpp"
#include "calibrate/standin_model.hpp"
#include "calibrate/workflow.hpp"
#include "spec/job_spec_json.hpp"
#include "synthetic_experiment.hpp"

namespace scree::calibrate {
namespace {

TEST(BatchSimulator, GivesTheSameReportAsThePerRunSimulatorAndReportsItsStages) {
  const JobSpec base = testing::standin_base();
  JobSpec truth = normalised_for_candidates(base);
  truth.contact.flow_flow.rolling_friction = 0.15;
  truth.run.seed = 4242;
  const Simulator standin = standin_simulator();
  const MeasuredExperiment measured = testing::weigh(standin(truth), {}, 4242, "hidden rolling");
  WorkflowOptions options;
  options.candidates = {"rolling_resistance", "cohesion", "base_friction"};
  options.seeds = 3;
  const CalibrationReport direct = run_calibration(measured, base, standin, options);

  std::vector<std::size_t> batch_sizes;
  std::set<std::string> seen;
  bool repeated = false;
  const BatchSimulator batch = [&](const std::vector<JobSpec>& specs) {
    batch_sizes.push_back(specs.size());
    for (const JobSpec& s : specs) repeated = !seen.insert(to_json(s).dump()).second || repeated;
    return run_batch(standin, specs, 1);
  };
  std::vector<std::string> stages;
  options.on_stage = [&](const std::string& s) { stages.push_back(s); };
  const CalibrationReport batched = run_calibration(measured, base, batch, options);

  EXPECT_EQ(to_json(batched).dump(), to_json(direct).dump());
  EXPECT_FALSE(repeated);  // the workflow's cache never asks for a simulation twice
  std::size_t total = 0;
  for (std::size_t n : batch_sizes) total += n;
  EXPECT_EQ(total, batched.simulations);
  ASSERT_GE(stages.size(), 2u);
  EXPECT_EQ(stages[0], "baseline");
  EXPECT_EQ(stages[1], "signatures");
  const std::vector<std::string> order = {"baseline", "signatures", "calibration", "validation", "holdouts"};
  std::size_t at = 0;
  for (const std::string& s : stages) {
    while (at < order.size() && order[at] != s) ++at;
    EXPECT_LT(at, order.size()) << s << " out of order";
  }
  if (batched.validated) {
    EXPECT_EQ(stages.back(), "validation");
  }
}

TEST(BatchSimulator, ItsExceptionsReachTheCaller) {
  const JobSpec base = testing::standin_base();
  const MeasuredExperiment measured = testing::weigh(standin_simulator()(base), {}, 1, "x");
  WorkflowOptions options;
  options.candidates = {"rolling_resistance"};
  const BatchSimulator failing = [](const std::vector<JobSpec>&) -> std::vector<DepositCurves> {
    throw std::runtime_error("cancelled");
  };
  EXPECT_THROW(run_calibration(measured, base, failing, options), std::runtime_error);
}

}  // namespace
}  // namespace scree::calibrate
