#pragma once
// The derived sizes of the angle-of-repose test (spec/job_spec.hpp, ReposeSpec): what a size of 0
// stands for. Shared by the spec parser (its cross-field checks) and the run, so both read one rule.
//
// Why these factors: the heap must be many grains wide for its surface to have a slope at all and
// for the fit to have points on the flank. A cylinder of 10 x the largest grain diameter (13 mean
// diameters for the paper's small class 10-20 mm, 12 for the large class 40-60 mm) filled about as
// high as it is wide spreads into a cone of radius about 1.1 cylinder diameters at 30-35 deg
// (volume balance), so the flank spans 7-9 mean diameters: 7-9 radial bins of one diameter each.
// Wall effects on the packing reach 2-3 grain diameters (Zhou et al. 2001, Phys. Rev. E 64:021301,
// on the container thickness), small against that. A plate of 4 cylinder diameters holds the
// cone down to about 10 deg (R = (3 R_c^2 H / tan a)^(1/3) for a settled fill of height H ~ 2 R_c:
// 1.6 cylinder diameters at 10 deg); flatter heaps lose their toe over its edge (counted). With 3
// the paper's large grains at 17 deg reached the edge.
#include <algorithm>
#include <vector>

#include "spec/job_spec.hpp"

namespace scree::repose {

inline constexpr double kCylinderPerLargestGrain = 10.0;
inline constexpr double kPlatePerCylinder = 4.0;

// The largest diameter any species can produce (m); 0 without species.
inline double largest_grain_diameter_m(const std::vector<SpeciesSpec>& species) {
  double d = 0.0;
  for (const SpeciesSpec& s : species) d = std::max(d, s.diameter_max_m);
  return d;
}

// Distance between opposite faces of the cylinder (m).
inline double cylinder_diameter_m(const JobSpec& spec) {
  return spec.repose.cylinder_diameter_m > 0.0 ? spec.repose.cylinder_diameter_m
                                               : kCylinderPerLargestGrain * largest_grain_diameter_m(spec.species);
}

inline double plate_diameter_m(const JobSpec& spec) {
  return spec.repose.plate_diameter_m > 0.0 ? spec.repose.plate_diameter_m
                                            : kPlatePerCylinder * cylinder_diameter_m(spec);
}

}  // namespace scree::repose
