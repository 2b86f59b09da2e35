#pragma once
// Checks the reference study's findings (§3.1-3.2, Figs. 4-7) on a set of result documents and
// says which hold, each with the numbers behind the verdict.
#include <string>
#include <vector>

#include "report/result_view.hpp"

namespace scree::report {

struct Finding {
  std::string id;         // stable key, e.g. "runout_grows_with_phi"
  std::string statement;  // the paper's claim, as checked here
  bool holds = false;
  bool checked = false;  // false: the cases cannot decide it (then holds is false too)
  std::string detail;    // the numbers behind the verdict
};

// Thresholds of the checks (defaults follow the paper's wording; see each check).
struct FindingCriteria {
  double early_window_s = 2.0;          // (s) "early stage (t < 2 s)" (§3.1)
  double energy_ratio_min = 10.0;       // paper: "a factor of 50-100"; 10 is "far above"
  double initial_z_min = 4.0;           // "In the initial state, all cases have Z > 4"
  double flowing_z_max = 1.0;           // "drops dramatically towards zero": min Z below this
  double z_rise_min = 0.5;              // Z must rise by at least this from its minimum to the end
  double final_z_max_large_only = 2.0;  // "Z only increases to a value below 2 in Φ_L = 100 %"
  double final_alpha_min = 0.8;         // "the later stage where α is close to 1"
  double alpha_rise_min = 0.05;         // α must grow by at least this from its first value
  double pure_large_min = 0.999;        // Φ_L at or above this is the "100 %" case
};

// (1) runout x95 grows with Φ_L: strictly increasing over the cases ordered by Φ_L.
Finding check_runout_grows(const std::vector<ResultCase>& cases);
// (2) in every mixture the large grains' cumulative curve lies downstream of the small
// grains': x at 50 % of the large grains' mass beyond that of the small grains'.
Finding check_large_downstream(const std::vector<ResultCase>& cases);
// (3) mean ⟨E_k⟩ over the early window (t < window, window = min(early_window_s, half of the
// shortest run)) of Φ_L = 100 % is at least energy_ratio_min × that of every other case.
Finding check_early_energy(const std::vector<ResultCase>& cases, const FindingCriteria& criteria = {});
// (4) grain–grain Z starts above initial_z_min, falls below flowing_z_max and rises again by
// z_rise_min towards the end, in every case; for Φ_L = 100 % the final Z stays below
// final_z_max_large_only.
Finding check_coordination(const std::vector<ResultCase>& cases, const FindingCriteria& criteria = {});
// (5) in every mixture α grows (by alpha_rise_min from its first value) and ends at or above
// final_alpha_min.
Finding check_segregation(const std::vector<ResultCase>& cases, const FindingCriteria& criteria = {});

// All five, in the order above.
std::vector<Finding> check_paper_findings(const std::vector<ResultCase>& cases, const FindingCriteria& criteria = {});

}  // namespace scree::report
