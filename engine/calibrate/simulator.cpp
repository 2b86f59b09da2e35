#include "calibrate/simulator.hpp"

#include <exception>

namespace scree::calibrate {

std::vector<DepositCurves> run_batch(const Simulator& simulator, const std::vector<JobSpec>& specs, int threads) {
  std::vector<DepositCurves> out(specs.size());
  std::vector<std::exception_ptr> failures(specs.size());
  const int n = static_cast<int>(specs.size());
  const int team = threads > 0 ? threads : 1;
#pragma omp parallel for schedule(dynamic, 1) num_threads(team) if(team > 1)
  for (int k = 0; k < n; ++k) {
    try {
      out[static_cast<std::size_t>(k)] = simulator(specs[static_cast<std::size_t>(k)]);
    } catch (...) {
      failures[static_cast<std::size_t>(k)] = std::current_exception();
    }
  }
  for (const auto& f : failures)
    if (f) std::rethrow_exception(f);
  return out;
}

BatchSimulator batch_simulator(Simulator simulator, int threads) {
  return [simulator = std::move(simulator), threads](const std::vector<JobSpec>& specs) {
    return run_batch(simulator, specs, threads);
  };
}

}  // namespace scree::calibrate
