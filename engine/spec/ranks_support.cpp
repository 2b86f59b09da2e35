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
  return errors;
}

}  // namespace scree
