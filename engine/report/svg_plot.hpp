#pragma once
// A small, dependency-free SVG plot library: figures of one or more panels, each with linear or
// log10 axes, line/scatter series (colours, dash styles, markers), gaps, error bars, shaded bands,
// guide lines and a legend. render_svg() gives a standalone SVG 1.1 document; the same figure
// always gives the same bytes. Sizes are in SVG user units (px).
//
//   svg::Panel panel;
//   panel.x.label = "t (s)";
//   panel.y.label = "⟨E_{k}⟩ (J)";   // "_{...}" sets a subscript
//   panel.y.scale = svg::Scale::log10;
//   panel.series.push_back(svg::line("Φ_L = 0 %", t_s, energy_j));
//   svg::Figure figure;
//   figure.panels.push_back(std::move(panel));
//   const std::string text = svg::render_svg(figure);
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "report/axis_ticks.hpp"

namespace scree::svg {

enum class Dash { solid, dashed, dotted, dash_dot };
enum class Marker { none, circle, square, triangle, diamond, cross, plus };
enum class LegendPlacement { best, top_left, top_right, bottom_left, bottom_right, outside_right, none };

// Colour of series `index` when a style names none: the Okabe–Ito palette (M. Okabe and K. Ito,
// "Color Universal Design", 2008), readable by the common colour-vision deficiencies; its yellow
// is left out (too pale on white) and black comes last. Cycles after 7 colours.
std::string_view palette_color(std::size_t index);

struct Style {
  std::string color;  // "#rrggbb" (or any SVG colour); empty: palette_color(series index)
  Dash dash = Dash::solid;
  Marker marker = Marker::none;
  bool line = true;           // draw lines between consecutive points
  bool marker_filled = true;  // filled or open markers
  double line_width_px = 1.8;
  double marker_size_px = 7.0;  // marker width
  double band_opacity = 0.2;    // fill opacity of the shaded band
};

using Values = std::vector<std::optional<double>>;  // nullopt (or a non-finite value) = gap

struct Series {
  std::string label;  // legend text; empty keeps the series out of the legend
  std::vector<double> x;
  Values y;          // one per x
  Values y_error;    // empty, or one per x: symmetric error bar half-length (y units)
  Values band_low;   // empty, or one per x: lower edge of a shaded band
  Values band_high;  // empty, or one per x: upper edge of a shaded band
  Style style;
};

struct Axis {
  std::string label;  // with its unit, e.g. "x (m)"
  Scale scale = Scale::linear;
  std::optional<double> min;  // fixed limits; from the data when empty
  std::optional<double> max;
};

// A thin grey dashed line across the plot at x = value (vertical) or y = value.
struct Guide {
  bool vertical = true;
  double value = 0.0;  // data units
  std::string label;   // optional, drawn at the line's end
};

struct Panel {
  std::string title;
  Axis x;
  Axis y;
  std::vector<Series> series;
  std::vector<Guide> guides;
  LegendPlacement legend = LegendPlacement::best;
  bool grid = true;                       // light grid lines at the major ticks
  std::string empty_message = "no data";  // shown when no series has a point
};

struct Figure {
  std::string title;  // above all panels; empty for none
  std::vector<Panel> panels;
  std::size_t columns = 0;        // panels per row; 0: all in one row
  double panel_width_px = 480.0;  // each panel, legend outside included
  double panel_height_px = 340.0;
  std::string id_prefix = "fig";  // prefix of element ids (unique ids when SVGs share a page)
  std::string description;        // <desc> text (accessibility)
};

// The standalone SVG document. Per panel: a <g class="panel">; per series with points a
// <g class="series" data-index="i"> holding one <polyline> per unbroken run of points.
std::string render_svg(const Figure& figure);

// Conveniences for building series.
Values to_values(const std::vector<double>& values);
Series line(std::string label, std::vector<double> x, Values y, Style style = {});
Series line(std::string label, std::vector<double> x, const std::vector<double>& y, Style style = {});
Series scatter(std::string label, std::vector<double> x, Values y, Marker marker = Marker::circle,
               std::string color = {});

}  // namespace scree::svg
