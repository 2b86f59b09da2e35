#pragma once
// When a phase (settling, flow) counts as at rest, from the moving grains' speeds at successive
// check times (spec/job_spec.hpp, AtRestSpec):
//  - "speed_quantile": the q-quantile of the speeds (by number, the ceil(q n)-th smallest) is
//    below max_speed_m_s and, when cap_speed_m_s > 0, the fastest grain below the cap;
//  - "max_speed": the fastest grain below max_speed_m_s;
// held without interruption for hold_s, and not before min_time_s (times of the phase's clock).
// Why a quantile: in a deposit of thousands of grains a few rattlers, or grains dropping into a
// pocket as the pile compacts, move at 0.01-0.2 m/s for seconds after the rest has stopped
// (traced on the paper's tank: docs/performance.md); the maximum alone keeps such a run going.
// The cap keeps a flow running while an isolated grain still rolls along the channel.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "spec/job_spec.hpp"

namespace scree {

struct RestCheck {
  double time_s = 0.0;
  double quantile_speed_m_s = 0.0;  // the rule's quantile (max_speed: the maximum)
  double max_speed_m_s = 0.0;
  bool still = false;  // this check met the speed test
};

class RestDetector {
 public:
  explicit RestDetector(AtRestSpec spec) : spec_(std::move(spec)) {}

  // Records one check; true once the phase is at rest. An empty sample is at rest.
  bool update(double time_s, std::span<const double> speeds_m_s);
  void reset() { still_since_s_.reset(); }
  // Continues a detector whose state was saved (a checkpoint): the start of its still stretch.
  void resume(std::optional<double> still_since_s) { still_since_s_ = still_since_s; }

  const RestCheck& last() const { return last_; }
  // Start of the current uninterrupted still stretch, if any.
  std::optional<double> still_since_s() const { return still_since_s_; }

 private:
  AtRestSpec spec_;
  std::optional<double> still_since_s_;
  RestCheck last_;
  std::vector<double> scratch_;  // kept between checks: no allocation once grown
};

}  // namespace scree
