#include "calibrate/sim_cache.hpp"

#include <stdexcept>

#include "spec/job_spec_json.hpp"

namespace scree::calibrate {

std::vector<DepositCurves> SimulationCache::run(const std::vector<JobSpec>& specs) {
  std::vector<std::string> keys;
  std::vector<JobSpec> todo;
  std::vector<std::string> todo_keys;
  for (const JobSpec& s : specs) {
    keys.push_back(to_json(s).dump());
    if (!cache_.contains(keys.back())) {
      bool queued = false;
      for (const auto& k : todo_keys) queued = queued || k == keys.back();
      if (!queued) {
        todo.push_back(s);
        todo_keys.push_back(keys.back());
      }
    }
  }
  const std::vector<DepositCurves> results = todo.empty() ? std::vector<DepositCurves>{} : batch_(todo);
  if (results.size() != todo.size()) throw std::runtime_error("the batch simulator returned a wrong number of results");
  for (std::size_t k = 0; k < todo.size(); ++k) cache_[todo_keys[k]] = results[k];
  std::vector<DepositCurves> out;
  for (const auto& k : keys) out.push_back(cache_.at(k));
  return out;
}

std::vector<JobSpec> with_seeds(const JobSpec& spec, const std::vector<std::uint64_t>& seeds) {
  std::vector<JobSpec> out;
  for (std::uint64_t s : seeds) {
    out.push_back(spec);
    out.back().run.seed = s;
  }
  return out;
}

}  // namespace scree::calibrate
