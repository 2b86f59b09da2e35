#pragma once
// The angle of repose of a conical heap, fitted to its surface.
//
// Method (docs/repose.md): the plane around the heap's axis is cut into S equal azimuthal sectors
// and, in each, into radial bins of width w (bin k holds centres at k w <= rho < (k+1) w). A
// bin's surface height is the top of its highest grain, z_i + r_i - z_plate (0 when the bin is
// empty: the plate). H is the heap's height, the highest grain top of all. In each sector the walk
// starts at the bin of the sector's highest point (no nearer the axis than the first bin whose
// wedge is at least w wide at its centre: nearer in, a bin may hold no grain and read too low) and
// goes outward: the crest ends at the first bin below f_high H, the flank then runs up to the last
// bin before the first one below f_low H.
// A least-squares line h = a + b rho through the flank's bins (rho at bin centres) gives the
// sector's angle atan(-b); a sector with fewer than 3 flank bins has none. The heap's angle is the
// mean over the sectors that have one, with their sample standard deviation as its spread.
// Walking outward from the top, rather than taking every bin between the two heights, keeps the
// grains that rolled away from the heap's foot (isolated, one grain high) out of the fit; taking
// the window in radius, rather than selecting points by their height, keeps the least-squares
// slope free of the bias that truncating the dependent variable causes.
// DEM studies of heaps of coarse spheres read the angle off the free surface (Zhou et al. 2001,
// Phys. Rev. E 64:021301; Zhou et al. 2002, Powder Technol. 125:45; Li, Xu & Thornton 2005,
// Powder Technol. 160:219); Itasca's PFC verification example "Rolling Resistance Linear Contact
// Model: Repose Angle" lifts a filled container and estimates the angle by script. This fit is
// one explicit, repeatable version of that reading.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "core/field_error.hpp"
#include "core/vec3.hpp"

namespace scree::repose {

struct HeapFitSettings {
  std::size_t sectors = 8;
  double bin_width_m = 0.01;          // > 0
  double flank_low_fraction = 0.15;   // in [0, 1)
  double flank_high_fraction = 0.85;  // in (flank_low_fraction, 1]
  double plate_surface_m = 0.0;       // z of the plate's surface (heights are above it)
  double max_radius_m = 1.0;          // grains beyond this distance from the axis are ignored (> 0)

  FieldErrors validate() const;
};

struct SectorFit {
  std::optional<double> angle_deg;  // atan(-slope); empty when the flank had fewer than 3 bins
  double slope = 0.0;               // dh/drho of the line (dimensionless)
  double intercept_m = 0.0;         // h of the line at rho = 0 (m)
  double flank_start_m = 0.0;       // centre of the flank's innermost bin (m)
  double flank_end_m = 0.0;         // centre of its outermost bin (m)
  std::size_t points = 0;           // bins in the fit
};

struct HeapAngle {
  std::optional<double> angle_deg;      // mean over the fitted sectors
  std::optional<double> angle_std_deg;  // their sample standard deviation (needs 2 sectors)
  std::vector<SectorFit> sectors;       // sector s spans azimuths [s, s+1) x 360 / S deg from +x
  double heap_height_m = 0.0;           // H
  // Mean over the fitted sectors of where their line meets the plate (h = 0); empty unless every
  // fitted sector's line falls to the plate within max_radius_m.
  std::optional<double> heap_radius_m;
  // The surface averaged over the sectors (an empty bin counts as 0), at the bin centres.
  std::vector<double> profile_r_m, profile_height_m;
  double bin_width_m = 0.0;
  double flank_low_m = 0.0, flank_high_m = 0.0;  // f_low H and f_high H
};

// positions/radii of the grains (any order; the result does not depend on it). Throws
// InvalidInput when settings.validate() is not empty or the spans differ in length.
HeapAngle fit_heap_angle(std::span<const Vec3> positions_m, std::span<const double> radii_m,
                         const HeapFitSettings& settings);

}  // namespace scree::repose
