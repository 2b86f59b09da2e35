#pragma once
// Internal to the SVG plot library: the pixel frame of one panel's plot area and the drawing of
// series, markers and legends into it (svg_series.cpp, svg_legend.cpp).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "report/axis_ticks.hpp"
#include "report/svg_plot.hpp"

namespace scree::svg::detail {

inline constexpr double kFontSizePx = 12.0;
inline constexpr double kSmallFontSizePx = 11.0;
inline constexpr std::string_view kTextColor = "#222222";

// The plot area of a panel: data → pixel mapping (y grows downwards in SVG).
struct PlotArea {
  double left_px = 0.0, top_px = 0.0, width_px = 1.0, height_px = 1.0;
  AxisLayout x, y;

  double px(double value_x) const;
  double py(double value_y) const;
  bool accepts(double value_x, double value_y) const { return x.accepts(value_x) && y.accepts(value_y); }
  // Inside the domain (with a small tolerance for points on the frame).
  bool inside(double value_x, double value_y) const;
};

struct Rect {
  double left_px = 0.0, top_px = 0.0, width_px = 0.0, height_px = 0.0;
  bool contains(double x_px, double y_px) const {
    return x_px >= left_px && x_px <= left_px + width_px && y_px >= top_px && y_px <= top_px + height_px;
  }
};

// The value at i of optional values, when present and finite.
std::optional<double> value_at(const Values& values, std::size_t i);

// Colour of a series: its style's, or the palette's by index.
std::string series_color(const Series& series, std::size_t index);
std::string_view dash_array(Dash dash);  // SVG stroke-dasharray; empty for solid

// Shaded band of a series (nothing when it has none).
void draw_band(const Series& series, std::size_t index, const PlotArea& area, std::string& out);
// Lines, error bars and markers of a series as a <g class="series">.
void draw_series(const Series& series, std::size_t index, const PlotArea& area, std::string_view clip_url,
                 std::string& out);
void draw_marker(Marker marker, double x_px, double y_px, const Style& style, std::string_view color, std::string& out);

// Pixel positions sampled along the drawn lines and markers (to place the legend).
std::vector<std::pair<double, double>> sample_pixels(const std::vector<Series>& series, const PlotArea& area);

// Size of the legend box of these series (zero when no series has a label).
Rect legend_size(const std::vector<Series>& series);
// Draws the legend with its top-left corner at (left_px, top_px).
void draw_legend(const std::vector<Series>& series, double left_px, double top_px, std::string& out);

// Draws a whole panel (plot area, axes, series, legend, title) into the box; `clip_id` names
// its clip path (unique in the document).
void draw_panel(const Panel& panel, const Rect& box, std::string_view clip_id, std::string& out);

// Coordinates as SVG text (2 decimals).
std::string coord(double value_px);

}  // namespace scree::svg::detail
