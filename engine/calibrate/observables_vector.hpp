#pragma once
// The observables the workflow fits (issue 6, method step 1): per curve ("all" and each species)
// the deposit quantiles x(p) of the cumulative mass curve on the measuring grid, the runout, and
// a front-tail feature (share of the coarsest species' mass beyond the 95 % point of all mass).
// A quantile level that the measured curve reaches only near the grid's end, or not at all (mass
// that left the channel or lies beyond the last bin), is censored: x(p) is then the grid's end in
// the measurement and in most runs, a value without spread that a default sigma of 1-2 cm turns
// into the fit's strongest observable. Such levels are left out, and the curve's share on the grid
// (its cumulative percent at the last edge, never censored) is observed instead (censor_levels).
// Simulation-only series (energy, coordination, segregation) are never fitted.
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "calibrate/simulator.hpp"

namespace scree::calibrate {

// The observables of one experiment of a fit. A joint fit over several experiments (joint_cases.hpp)
// has one case per experiment, each with its label; one experiment has one case, label "".
struct LayoutCase {
  std::string label;                // "" for a single experiment; else its curves are "label/name"
  std::vector<std::string> curves;  // curve names without the label, "all" first
  std::string coarse_species;       // empty: no front-tail feature (one species)
  std::size_t observables = 0;      // how many (set by make_layout)
  // Per curve (parallel to `curves`; empty: none censored): the number of the layout's quantile
  // levels observed, the lowest first; a curve with fewer than all observes its share on the grid.
  std::vector<std::size_t> levels = {};
};

enum class ObservableKind { quantile, runout, front_tail, share_on_grid };

struct ObservableLayout {
  std::vector<double> grid_x_m;       // the measuring grid: right edges of the bins (m)
  std::vector<LayoutCase> cases;      // one per experiment, in order
  std::vector<std::string> curves;    // every case's curve names as the deposit names them
  std::vector<double> probabilities;  // quantile levels p in (0, 1)
  std::vector<std::string> names;     // one per observable, e.g. "x50_small_m", "phi_0/runout_m"
  std::vector<std::string> units;     // "m" or "%"
  std::vector<ObservableKind> kinds;  // one per observable

  std::size_t size() const { return names.size(); }
  // The noise model's independent blocks (noise_model.hpp): one per case of a joint fit; none
  // for one experiment.
  std::vector<Eigen::Index> noise_blocks() const;
};

// Fills lc.levels: a curve keeps the levels p that every one of `deposits` reaches (100 p %) at
// or before the grid edge `margin_bins` bins before the last one. The workflow passes the measured
// deposit and the baseline's runs, the two ends of every fit: a level censored in the baseline's
// runs has no seed spread there, and its default sigma would make a measured value below the
// grid's end a gap of many sigma. `prefix` is the case's curve-name prefix in the deposits (a
// joint fit's merged deposits name their curves "label/curve"; case_prefix).
void censor_levels(LayoutCase& lc, const std::vector<double>& grid_x_m,
                   const std::vector<const DepositCurves*>& deposits, const std::string& prefix = "",
                   const std::vector<double>& probabilities = {0.05, 0.25, 0.5, 0.75, 0.95},
                   std::size_t margin_bins = 1);

// The label's prefix of a case's curve and observable names: "" or "label/".
std::string case_prefix(const std::string& label);

// One experiment. curves: the experiment's curve names that the simulation also reports ("all"
// first).
ObservableLayout make_layout(std::vector<double> grid_x_m, std::vector<std::string> curves, std::string coarse_species,
                             std::vector<double> probabilities = {0.05, 0.25, 0.5, 0.75, 0.95});
// Several experiments on one grid, the observables of each case in turn.
ObservableLayout make_layout(std::vector<double> grid_x_m, std::vector<LayoutCase> cases,
                             std::vector<double> probabilities = {0.05, 0.25, 0.5, 0.75, 0.95});

// The curve `values` (on `x_m`) at the points `grid_x_m`, linear in between, held constant
// outside (a cumulative curve is flat beyond the deposit).
std::vector<double> resample(const std::vector<double>& x_m, const std::vector<double>& values,
                             const std::vector<double>& grid_x_m);

// x where a cumulative curve on the measuring grid (values at the right bin edges) reaches
// 100 p %, linear within a bin; the first bin's left edge (one bin width before grid_x_m[0]) is
// taken as 0 %. Beyond the last value it returns the last edge.
double curve_quantile_m(const std::vector<double>& grid_x_m, const std::vector<double>& percent, double p);

// The observable vector of one deposit (simulated or measured) in the layout. Censored values: a
// curve the deposit lacks (no mass left on the channel) gives its quantiles at the grid's last
// edge, as does a quantile its curve does not reach there (mass that left the channel); a missing
// runout is the last edge; a missing coarse curve puts all its mass beyond x95 (100 %), and a
// missing curve's share on the grid is 0 %. A case
// with a label reads its curves "label/name" and its runout from deposit.case_runout_m.
Eigen::VectorXd observe(const ObservableLayout& layout, const DepositCurves& deposit);

}  // namespace scree::calibrate
