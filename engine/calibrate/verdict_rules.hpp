#pragma once
// The rules a `named` verdict must pass before it is reported (issue 15, docs/calibration.md):
//   effect_off_value           the calibrated value is not the effect's off value;
//   interval_covers_off_value  its 95 % profile interval does not contain the off value;
//   range_bound                it is not pinned at a bound of its physical range;
//   gap_shrank                 W1 of all mass (seed mean) is smaller after the calibration than
//                              before by more than the seed band (gap_shrank, gap_metrics.hpp).
// A name failing any rule is refused (moved to refused_effects): when the data are consistent
// with the effect being absent and the gap did not shrink the verdict becomes no_discrepancy,
// else unexplained; the reason lists the failed rules with their numbers.
#include <vector>

#include "calibrate/candidates.hpp"
#include "calibrate/workflow.hpp"

namespace scree::calibrate {

// Checks rep (rep.kind, effects, calibrated, gap_before/after, gap_shrank) and rewrites its
// verdict when a rule fails; appends every rule's outcome to rep.rules. Other verdicts: untouched.
void apply_verdict_rules(const std::vector<Candidate>& library, CalibrationReport& rep);

}  // namespace scree::calibrate
