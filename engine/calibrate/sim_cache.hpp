#pragma once
// Runs simulations through the workflow's simulator with a cache keyed by the full spec (seed
// included), so a point shared by several steps (the baseline is every signature's reference)
// runs once. Counts the distinct runs for the report's provenance.
#include <map>
#include <string>
#include <vector>

#include "calibrate/simulator.hpp"

namespace scree::calibrate {

class SimulationCache {
 public:
  SimulationCache(Simulator simulator, int threads) : batch_(batch_simulator(std::move(simulator), threads)) {}
  explicit SimulationCache(BatchSimulator batch) : batch_(std::move(batch)) {}
  // One result per spec, in order; only the specs not seen before are simulated.
  std::vector<DepositCurves> run(const std::vector<JobSpec>& specs);
  std::size_t runs() const { return cache_.size(); }

 private:
  BatchSimulator batch_;
  std::map<std::string, DepositCurves> cache_;
};

// `spec` with seeds `seeds` (one copy per seed).
std::vector<JobSpec> with_seeds(const JobSpec& spec, const std::vector<std::uint64_t>& seeds);

}  // namespace scree::calibrate
