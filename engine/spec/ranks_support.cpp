#include "spec/ranks_support.hpp"

#include <string>

namespace scree {

FieldErrors ranks_refusal(const JobSpec& spec) {
  FieldErrors errors;
  if (spec.scenario != "flume")
    errors.push_back({"/scenario", "a " + spec.scenario + " job runs in one process: run it without --ranks"});
  for (std::size_t i = 0; i < spec.species.size(); ++i)
    if (spec.species[i].shape)
      errors.push_back({"/species/" + std::to_string(i) + "/shape",
                        "clumps cannot yet run over several ranks: run the job without --ranks"});
  for (std::size_t k = 0; k < spec.flume.meshes.size(); ++k) {
    const std::string& role = spec.flume.meshes[k].role;
    if (role == "barrier" || role == "plate")
      errors.push_back({"/flume/meshes/" + std::to_string(k) + "/role",
                        "the loads on a " + role + " (summed every step) cannot yet run over several ranks"});
  }
  // The implicit-damping predictor starts each step from the last one's v* and dashpot rates,
  // which a grain migrating to another rank does not carry.
  if (spec.run.integrator == "synchronized_implicit_damping")
    errors.push_back({"/run/integrator",
                      "\"synchronized_implicit_damping\" cannot yet run over several ranks: run the job without "
                      "--ranks, or choose another integrator"});
  return errors;
}

}  // namespace scree
