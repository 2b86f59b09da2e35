#include "calibrate/dem_simulator.hpp"

#include "calibrate/result_curves.hpp"
#include "scenario/run_flume_job.hpp"

namespace scree::calibrate {

Simulator dem_simulator() {
  return [](const JobSpec& spec) {
    RunHooks hooks;
    hooks.threads = 1;
    const ResultDocument doc = run_flume_job(spec, hooks);
    return deposit_curves_from_result(to_json(doc));
  };
}

}  // namespace scree::calibrate
