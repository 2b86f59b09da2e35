#include "report/axis_ticks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "report/svg_text.hpp"

namespace scree::svg {

namespace {

constexpr double kRelativeTolerance = 1e-9;

double nan() { return std::numeric_limits<double>::quiet_NaN(); }

// Decimals needed to tell ticks `step` apart.
int decimals_for_step(double step) {
  const double exponent = std::floor(std::log10(step) + kRelativeTolerance);
  return exponent >= 0.0 ? 0 : static_cast<int>(-exponent);
}

AxisLayout linear_axis(double lo, double hi, std::optional<double> fixed_min, std::optional<double> fixed_max,
                       int target_ticks) {
  if (fixed_min) lo = *fixed_min;
  if (fixed_max) hi = *fixed_max;
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = std::isfinite(lo) ? lo : (std::isfinite(hi) ? hi - 1.0 : 0.0);
    hi = std::isfinite(hi) ? hi : lo + 1.0;
  }
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo <= std::abs(hi) * kRelativeTolerance) {  // one value: widen the free end(s)
    const double half = lo == 0.0 ? 0.5 : std::abs(lo) * 0.1;
    if (fixed_min && !fixed_max) {
      hi = lo + 2.0 * half;
    } else if (fixed_max && !fixed_min) {
      lo = hi - 2.0 * half;
    } else {
      lo -= half;
      hi += half;
    }
  }
  const double step = nice_number(nice_number(hi - lo, false) / std::max(1, target_ticks - 1), true);
  AxisLayout axis;
  axis.scale = Scale::linear;
  axis.min = fixed_min ? lo : std::floor(lo / step + kRelativeTolerance) * step;
  axis.max = fixed_max ? hi : std::ceil(hi / step - kRelativeTolerance) * step;
  const int decimals = decimals_for_step(step);
  const double first = std::ceil(axis.min / step - kRelativeTolerance);
  const double last = std::floor(axis.max / step + kRelativeTolerance);
  for (double k = first; k <= last; k += 1.0) {
    double value = k * step;
    if (std::abs(value) < step * kRelativeTolerance) value = 0.0;
    axis.major.push_back({value, format_label(value, decimals), {}});
  }
  return axis;
}

AxisLayout log_axis(double lo, double hi, std::optional<double> fixed_min, std::optional<double> fixed_max) {
  if (fixed_min && *fixed_min > 0.0)
    lo = *fixed_min;
  else
    fixed_min.reset();
  if (fixed_max && *fixed_max > 0.0)
    hi = *fixed_max;
  else
    fixed_max.reset();
  if (!(lo > 0.0) || !std::isfinite(lo)) lo = nan();
  if (!(hi > 0.0) || !std::isfinite(hi)) hi = nan();
  if (std::isnan(lo) && std::isnan(hi)) {
    lo = 1.0;
    hi = 10.0;
  } else if (std::isnan(lo)) {
    lo = hi / 10.0;
  } else if (std::isnan(hi)) {
    hi = lo * 10.0;
  }
  if (hi < lo) std::swap(lo, hi);
  double lo_exp = std::log10(lo), hi_exp = std::log10(hi);
  if (!fixed_min) lo_exp = std::floor(lo_exp + kRelativeTolerance);
  if (!fixed_max) hi_exp = std::ceil(hi_exp - kRelativeTolerance);
  if (hi_exp - lo_exp < kRelativeTolerance) {
    if (fixed_max && !fixed_min)
      lo_exp = hi_exp - 1.0;
    else
      hi_exp = lo_exp + 1.0;
  }
  AxisLayout axis;
  axis.scale = Scale::log10;
  axis.min = std::pow(10.0, lo_exp);
  axis.max = std::pow(10.0, hi_exp);
  const double first = std::ceil(lo_exp - kRelativeTolerance);
  const double last = std::floor(hi_exp + kRelativeTolerance);
  const double decades = last - first;
  const double stride = decades > 8.0 ? std::ceil(decades / 8.0) : 1.0;
  for (double e = first; e <= last; e += stride) {
    const double value = std::pow(10.0, e);
    axis.major.push_back({value, "10", format_label(e, 0)});
  }
  if (hi_exp - lo_exp <= 4.0 + kRelativeTolerance) {
    for (double e = std::floor(lo_exp); e < hi_exp; e += 1.0)
      for (int m = 2; m <= 9; ++m) {
        const double value = m * std::pow(10.0, e);
        const double position = std::log10(value);
        if (position >= lo_exp - kRelativeTolerance && position <= hi_exp + kRelativeTolerance)
          axis.minor.push_back(value);
      }
  }
  return axis;
}

}  // namespace

double nice_number(double x, bool round) {
  const double exponent = std::floor(std::log10(x));
  const double power = std::pow(10.0, exponent);
  const double fraction = x / power;
  double nice = 10.0;
  if (round) {
    if (fraction < 1.5)
      nice = 1.0;
    else if (fraction < 3.0)
      nice = 2.0;
    else if (fraction < 7.0)
      nice = 5.0;
  } else {
    if (fraction <= 1.0 + kRelativeTolerance)
      nice = 1.0;
    else if (fraction <= 2.0 + kRelativeTolerance)
      nice = 2.0;
    else if (fraction <= 5.0 + kRelativeTolerance)
      nice = 5.0;
  }
  return nice * power;
}

double AxisLayout::fraction(double value) const {
  if (scale == Scale::log10) {
    const double lo = std::log10(min);
    return (std::log10(value) - lo) / (std::log10(max) - lo);
  }
  return (value - min) / (max - min);
}

bool AxisLayout::accepts(double value) const { return std::isfinite(value) && (scale == Scale::linear || value > 0.0); }

AxisLayout make_axis(Scale scale, double data_min, double data_max, std::optional<double> fixed_min,
                     std::optional<double> fixed_max, int target_ticks) {
  if (scale == Scale::log10) return log_axis(data_min, data_max, fixed_min, fixed_max);
  return linear_axis(data_min, data_max, fixed_min, fixed_max, target_ticks);
}

}  // namespace scree::svg
