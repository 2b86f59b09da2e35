#include "repose/heap_angle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace scree::repose {

FieldErrors HeapFitSettings::validate() const {
  FieldErrors errors;
  if (sectors < 1) errors.push_back({"sectors", "must be >= 1"});
  if (!(bin_width_m > 0.0) || !std::isfinite(bin_width_m)) errors.push_back({"bin_width_m", "must be > 0"});
  if (!(flank_low_fraction >= 0.0 && flank_low_fraction < 1.0))
    errors.push_back({"flank_low_fraction", "must be in [0, 1)"});
  if (!(flank_high_fraction > flank_low_fraction && flank_high_fraction <= 1.0))
    errors.push_back({"flank_high_fraction", "must be in (flank_low_fraction, 1]"});
  if (!(max_radius_m > 0.0) || !std::isfinite(max_radius_m)) errors.push_back({"max_radius_m", "must be > 0"});
  if (!std::isfinite(plate_surface_m)) errors.push_back({"plate_surface_m", "must be finite"});
  return errors;
}

namespace {

// Least-squares line through (x_k, y_k): y = a + b x.
void fit_line(const std::vector<double>& x, const std::vector<double>& y, double& a, double& b) {
  const double n = static_cast<double>(x.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    mx += x[k];
    my += y[k];
  }
  mx /= n;
  my /= n;
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
  }
  b = sxx > 0.0 ? sxy / sxx : 0.0;
  a = my - b * mx;
}

}  // namespace

HeapAngle fit_heap_angle(std::span<const Vec3> positions_m, std::span<const double> radii_m,
                         const HeapFitSettings& settings) {
  FieldErrors errors = settings.validate();
  if (positions_m.size() != radii_m.size()) errors.push_back({"radii_m", "must have one radius per position"});
  throw_if_any(std::move(errors));

  const std::size_t sectors = settings.sectors;
  const double w = settings.bin_width_m;
  const auto bins = static_cast<std::size_t>(std::ceil(settings.max_radius_m / w));
  // surface[s * bins + k]: top of the highest grain in bin k of sector s above the plate (0: empty).
  // A maximum does not depend on the order the grains come in.
  std::vector<double> surface(sectors * bins, 0.0);
  HeapAngle out;
  out.bin_width_m = w;
  const double two_pi = 2.0 * std::numbers::pi;
  for (std::size_t i = 0; i < positions_m.size(); ++i) {
    const Vec3& p = positions_m[i];
    const double rho = std::hypot(p.x(), p.y());
    if (!(rho < settings.max_radius_m)) continue;
    const double top = p.z() + radii_m[i] - settings.plate_surface_m;
    double phi = std::atan2(p.y(), p.x());
    if (phi < 0.0) phi += two_pi;
    const auto s = std::min(sectors - 1, static_cast<std::size_t>(phi / two_pi * static_cast<double>(sectors)));
    const auto k = std::min(bins - 1, static_cast<std::size_t>(rho / w));
    double& cell = surface[s * bins + k];
    cell = std::max(cell, top);
    out.heap_height_m = std::max(out.heap_height_m, top);
  }
  const double H = out.heap_height_m;
  out.flank_low_m = settings.flank_low_fraction * H;
  out.flank_high_m = settings.flank_high_fraction * H;

  out.profile_r_m.resize(bins);
  out.profile_height_m.assign(bins, 0.0);
  for (std::size_t k = 0; k < bins; ++k) {
    out.profile_r_m[k] = (static_cast<double>(k) + 0.5) * w;
    for (std::size_t s = 0; s < sectors; ++s) out.profile_height_m[k] += surface[s * bins + k];
    out.profile_height_m[k] /= static_cast<double>(sectors);
  }

  // Near the axis a sector's wedge is narrower than a bin is wide, so a bin there may hold no grain
  // centre at all and read too low: the walk starts no nearer than the first bin whose arc at its
  // centre, (k + 1/2) w 2 pi / S, is at least w.
  const auto first_full_bin =
      static_cast<std::size_t>(std::max(0.0, std::ceil(static_cast<double>(sectors) / two_pi - 0.5)));
  std::vector<double> angles, toes, r_fit, h_fit;
  for (std::size_t s = 0; s < sectors; ++s) {
    const double* h = &surface[s * bins];
    SectorFit fit;
    const std::size_t top_bin =
        std::min(bins - 1, std::max(first_full_bin, static_cast<std::size_t>(std::max_element(h, h + bins) - h)));
    std::size_t first = top_bin;
    while (first < bins && h[first] >= out.flank_high_m && H > 0.0) ++first;  // past the crest
    std::size_t last = first;
    while (last < bins && h[last] >= out.flank_low_m && H > 0.0) ++last;  // up to the toe (exclusive)
    r_fit.clear();
    h_fit.clear();
    for (std::size_t k = first; k < last; ++k) {
      r_fit.push_back(out.profile_r_m[k]);
      h_fit.push_back(h[k]);
    }
    fit.points = r_fit.size();
    if (fit.points >= 3) {
      fit_line(r_fit, h_fit, fit.intercept_m, fit.slope);
      fit.flank_start_m = r_fit.front();
      fit.flank_end_m = r_fit.back();
      fit.angle_deg = std::atan(-fit.slope) * 180.0 / std::numbers::pi;
      angles.push_back(*fit.angle_deg);
      if (fit.slope < 0.0) {
        const double toe = -fit.intercept_m / fit.slope;
        if (toe > 0.0 && toe <= settings.max_radius_m) toes.push_back(toe);
      }
    }
    out.sectors.push_back(fit);
  }
  if (!angles.empty()) {
    double mean = 0.0;
    for (double a : angles) mean += a;
    mean /= static_cast<double>(angles.size());
    out.angle_deg = mean;
    if (angles.size() >= 2) {
      double ss = 0.0;
      for (double a : angles) ss += (a - mean) * (a - mean);
      out.angle_std_deg = std::sqrt(ss / static_cast<double>(angles.size() - 1));
    }
  }
  // Every sector's line must reach the plate for the radius to mean the heap's radius.
  if (!toes.empty() && toes.size() == angles.size()) {
    double sum = 0.0;
    for (double r : toes) sum += r;
    out.heap_radius_m = sum / static_cast<double>(toes.size());
  }
  return out;
}

}  // namespace scree::repose
