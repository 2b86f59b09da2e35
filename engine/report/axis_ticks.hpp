#pragma once
// Axis ranges and tick marks: "nice" linear ticks (steps of 1, 2 or 5 × 10^k) and decade ticks
// for log10 axes.
#include <optional>
#include <string>
#include <vector>

namespace scree::svg {

enum class Scale { linear, log10 };

struct Tick {
  double value = 0.0;    // in data units (not log10 of them)
  std::string text;      // label; for a log10 axis the base "10"
  std::string exponent;  // superscript (log10 axes: the power); empty on linear axes
};

struct AxisLayout {
  Scale scale = Scale::linear;
  double min = 0.0;  // domain in data units; min < max (both > 0 on a log10 axis)
  double max = 1.0;
  std::vector<Tick> major;    // ascending, inside [min, max]
  std::vector<double> minor;  // ascending, inside [min, max]; log10 axes only

  // Position of `value` in the domain, 0 at min and 1 at max (log10 axes: in log space).
  double fraction(double value) const;
  // Whether `value` can be placed on this axis (finite; > 0 on a log10 axis).
  bool accepts(double value) const;
};

// Heckbert's nice number: a value of 1, 2, 5 or 10 × 10^k close to `x` (> 0); rounded to the
// nearest when `round`, else the smallest not below x (P. Heckbert, "Nice numbers for graph
// labels", Graphics Gems, 1990).
double nice_number(double x, bool round);

// Axis over the data range [data_min, data_max] (NaN when there is no data), with limits the
// caller fixed overriding either end. Linear: about `target_ticks` ticks, the free ends widened
// to a tick. Log10: the free ends widened to whole decades, a major tick at each power of ten
// (every n-th power when there are more than 8 decades), minor ticks at 2..9 × 10^k when the
// axis spans at most 4 decades. Degenerate ranges widen to a unit interval (a decade).
AxisLayout make_axis(Scale scale, double data_min, double data_max, std::optional<double> fixed_min = std::nullopt,
                     std::optional<double> fixed_max = std::nullopt, int target_ticks = 6);

}  // namespace scree::svg
