#include "calibrate/simulator.hpp"

#include <exception>
#include <stdexcept>
#include <string>

namespace scree::calibrate {

std::vector<DepositCurves> run_batch(const Simulator& simulator, const std::vector<JobSpec>& specs, int threads) {
  std::vector<DepositCurves> out(specs.size());
  std::vector<std::exception_ptr> failures(specs.size());
  const int n = static_cast<int>(specs.size());
  const int team = threads > 0 ? threads : 1;
#pragma omp parallel for schedule(dynamic, 1) num_threads(team) if (team > 1)
  for (int k = 0; k < n; ++k) {
    const JobSpec& spec = specs[static_cast<std::size_t>(k)];
    try {
      out[static_cast<std::size_t>(k)] = simulator(spec);
    } catch (const std::exception& first) {
      // A run that fails (an unlucky packing, a blow-up) is retried once with another seed
      // (kRetrySeedOffset, so the retry is reproducible); a second failure stops the workflow
      // with both messages.
      JobSpec retry = spec;
      retry.run.seed = spec.run.seed + kRetrySeedOffset;
      try {
        out[static_cast<std::size_t>(k)] = simulator(retry);
      } catch (const std::exception& second) {
        failures[static_cast<std::size_t>(k)] = std::make_exception_ptr(std::runtime_error(
            "simulation '" + spec.name + "' failed with seed " + std::to_string(spec.run.seed) + " (" + first.what() +
            ") and again with seed " + std::to_string(retry.run.seed) + " (" + second.what() + ")"));
      }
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
