// One panel: data ranges → axes, grid, guides, series, frame, tick labels, legend, title.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "report/svg_canvas.hpp"
#include "report/svg_text.hpp"

namespace scree::svg::detail {

namespace {

constexpr double kMarginLeftPx = 66.0;
constexpr double kMarginRightPx = 16.0;
constexpr double kMarginTopPx = 30.0;
constexpr double kMarginBottomPx = 46.0;
constexpr double kTickPx = 5.0;
constexpr double kMinorTickPx = 3.0;
constexpr double kLegendInsetPx = 8.0;
constexpr double kDomainTolerance = 1e-9;
constexpr double kGuideFontSizePx = 10.0;

struct Range {
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
  void add(double value) {
    if (std::isnan(min) || value < min) min = value;
    if (std::isnan(max) || value > max) max = value;
  }
};

bool acceptable(Scale scale, double value) { return std::isfinite(value) && (scale == Scale::linear || value > 0.0); }

// The y values a series draws at i: the point, its error bar ends and its band edges.
std::vector<double> y_values_at(const Series& s, std::size_t i) {
  std::vector<double> values;
  if (const auto y = value_at(s.y, i)) {
    values.push_back(*y);
    if (const auto e = value_at(s.y_error, i)) {
      values.push_back(*y + std::abs(*e));
      values.push_back(*y - std::abs(*e));
    }
  }
  if (const auto lo = value_at(s.band_low, i)) values.push_back(*lo);
  if (const auto hi = value_at(s.band_high, i)) values.push_back(*hi);
  return values;
}

bool x_inside_fixed(const Axis& axis, double x) {
  return (!axis.min || x >= *axis.min) && (!axis.max || x <= *axis.max);
}

PlotArea make_area(const Panel& panel, const Rect& plot) {
  Range x_range, y_range;
  for (const Series& s : panel.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!acceptable(panel.x.scale, s.x[i])) continue;
      bool any_y = false;
      for (const double y : y_values_at(s, i)) {
        if (!acceptable(panel.y.scale, y)) continue;
        any_y = true;
        if (x_inside_fixed(panel.x, s.x[i])) y_range.add(y);
      }
      if (any_y) x_range.add(s.x[i]);
    }
  for (const Guide& guide : panel.guides)
    if (acceptable(guide.vertical ? panel.x.scale : panel.y.scale, guide.value))
      (guide.vertical ? x_range : y_range).add(guide.value);
  PlotArea area;
  area.left_px = plot.left_px;
  area.top_px = plot.top_px;
  area.width_px = plot.width_px;
  area.height_px = plot.height_px;
  area.x = make_axis(panel.x.scale, x_range.min, x_range.max, panel.x.min, panel.x.max, 7);
  area.y = make_axis(panel.y.scale, y_range.min, y_range.max, panel.y.min, panel.y.max, 6);
  return area;
}

bool has_points(const Panel& panel, const PlotArea& area) {
  for (const Series& s : panel.series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (const auto y = value_at(s.y, i); y && area.accepts(s.x[i], *y)) return true;
  return false;
}

std::string text_element(double x_px, double y_px, std::string_view anchor, double size_px,
                         std::string_view content_xml, std::string_view extra = {}) {
  std::string out = "<text x=\"" + coord(x_px) + "\" y=\"" + coord(y_px) + "\" font-size=\"" +
                    format_fixed(size_px, 1) + "\" fill=\"" + std::string(kTextColor) + "\"";
  if (!anchor.empty()) {
    out += " text-anchor=\"";
    out += anchor;
    out += '"';
  }
  if (!extra.empty()) {
    out += ' ';
    out += extra;
  }
  out += '>';
  out += content_xml;
  out += "</text>\n";
  return out;
}

std::string tick_text(const Tick& tick) {
  if (tick.exponent.empty()) return escape_xml(tick.text);
  return rich_text(tick.text + "^{" + tick.exponent + "}", kSmallFontSizePx);
}

void draw_grid(const Panel& panel, const PlotArea& a, std::string& out) {
  if (!panel.grid) return;
  out += "<g class=\"grid\" stroke=\"#e3e3e3\" stroke-width=\"0.8\">\n";
  for (const Tick& t : a.x.major)
    out += "<line x1=\"" + coord(a.px(t.value)) + "\" y1=\"" + coord(a.top_px) + "\" x2=\"" + coord(a.px(t.value)) +
           "\" y2=\"" + coord(a.top_px + a.height_px) + "\"/>\n";
  for (const Tick& t : a.y.major)
    out += "<line x1=\"" + coord(a.left_px) + "\" y1=\"" + coord(a.py(t.value)) + "\" x2=\"" +
           coord(a.left_px + a.width_px) + "\" y2=\"" + coord(a.py(t.value)) + "\"/>\n";
  out += "</g>\n";
}

bool guide_visible(const Guide& g, const PlotArea& a) {
  const AxisLayout& axis = g.vertical ? a.x : a.y;
  return axis.accepts(g.value) && axis.fraction(g.value) >= -kDomainTolerance &&
         axis.fraction(g.value) <= 1.0 + kDomainTolerance;
}

// Baseline start (vertical guides) or end (horizontal guides) of a guide's label: beside the
// line near the top or right end of the plot, on the side that stays inside the frame.
std::pair<double, double> guide_label_position(const Guide& g, const PlotArea& a) {
  if (g.vertical) return {a.px(g.value) + 3.0, a.top_px + 12.0};
  const double at_px = a.py(g.value);
  const double y_px = at_px - a.top_px < 14.0 ? at_px + 12.0 : at_px - 3.0;
  return {a.left_px + a.width_px - 3.0, y_px};
}

// Pixel positions along the guides and their labels (the legend avoids them too).
void add_guide_pixels(const Panel& panel, const PlotArea& a, std::vector<std::pair<double, double>>& samples) {
  constexpr double kSpacingPx = 4.0;
  for (const Guide& g : panel.guides) {
    if (!guide_visible(g, a)) continue;
    const double length_px = g.vertical ? a.height_px : a.width_px;
    for (double s = 0.0; s <= length_px; s += kSpacingPx)
      samples.push_back(g.vertical ? std::pair{a.px(g.value), a.top_px + s} : std::pair{a.left_px + s, a.py(g.value)});
    if (g.label.empty()) continue;
    const auto [x_px, y_px] = guide_label_position(g, a);
    const double width_px = estimate_text_width_px(g.label, kGuideFontSizePx);
    const double start_px = g.vertical ? x_px : x_px - width_px;
    for (double s = 0.0; s <= width_px; s += kSpacingPx) {
      samples.emplace_back(start_px + s, y_px);
      samples.emplace_back(start_px + s, y_px - kGuideFontSizePx * 0.7);
    }
  }
}

void draw_guides(const Panel& panel, const PlotArea& a, std::string& out) {
  for (const Guide& g : panel.guides) {
    if (!guide_visible(g, a)) continue;
    const double at_px = g.vertical ? a.px(g.value) : a.py(g.value);
    out += g.vertical ? "<line x1=\"" + coord(at_px) + "\" y1=\"" + coord(a.top_px) + "\" x2=\"" + coord(at_px) +
                            "\" y2=\"" + coord(a.top_px + a.height_px) + "\""
                      : "<line x1=\"" + coord(a.left_px) + "\" y1=\"" + coord(at_px) + "\" x2=\"" +
                            coord(a.left_px + a.width_px) + "\" y2=\"" + coord(at_px) + "\"";
    out += " class=\"guide\" stroke=\"#888888\" stroke-width=\"1\" stroke-dasharray=\"4 3\"/>\n";
    if (g.label.empty()) continue;
    const auto [x_px, y_px] = guide_label_position(g, a);
    out += text_element(x_px, y_px, g.vertical ? "start" : "end", kGuideFontSizePx,
                        rich_text(g.label, kGuideFontSizePx), "fill-opacity=\"0.8\"");
  }
}

void draw_axes(const Panel& panel, const PlotArea& a, std::string& out) {
  const double bottom_px = a.top_px + a.height_px;
  out += "<rect class=\"frame\" x=\"" + coord(a.left_px) + "\" y=\"" + coord(a.top_px) + "\" width=\"" +
         coord(a.width_px) + "\" height=\"" + coord(a.height_px) +
         "\" fill=\"none\" stroke=\"#444444\" stroke-width=\"1\"/>\n";
  std::string ticks = "<g class=\"ticks\" stroke=\"#444444\" stroke-width=\"1\">\n";
  std::string labels;
  for (const Tick& t : a.x.major) {
    const double x_px = a.px(t.value);
    ticks += "<line x1=\"" + coord(x_px) + "\" y1=\"" + coord(bottom_px) + "\" x2=\"" + coord(x_px) + "\" y2=\"" +
             coord(bottom_px + kTickPx) + "\"/>\n";
    labels +=
        text_element(x_px, bottom_px + kTickPx + 12.0, "middle", kSmallFontSizePx, tick_text(t), "class=\"tick-x\"");
  }
  for (const Tick& t : a.y.major) {
    const double y_px = a.py(t.value);
    ticks += "<line x1=\"" + coord(a.left_px - kTickPx) + "\" y1=\"" + coord(y_px) + "\" x2=\"" + coord(a.left_px) +
             "\" y2=\"" + coord(y_px) + "\"/>\n";
    labels +=
        text_element(a.left_px - kTickPx - 3.0, y_px + 4.0, "end", kSmallFontSizePx, tick_text(t), "class=\"tick-y\"");
  }
  for (const double v : a.x.minor)
    ticks += "<line x1=\"" + coord(a.px(v)) + "\" y1=\"" + coord(bottom_px) + "\" x2=\"" + coord(a.px(v)) + "\" y2=\"" +
             coord(bottom_px + kMinorTickPx) + "\"/>\n";
  for (const double v : a.y.minor)
    ticks += "<line x1=\"" + coord(a.left_px - kMinorTickPx) + "\" y1=\"" + coord(a.py(v)) + "\" x2=\"" +
             coord(a.left_px) + "\" y2=\"" + coord(a.py(v)) + "\"/>\n";
  out += ticks + "</g>\n" + labels;
  if (!panel.x.label.empty())
    out += text_element(a.left_px + a.width_px / 2.0, bottom_px + kTickPx + 32.0, "middle", kFontSizePx,
                        rich_text(panel.x.label, kFontSizePx), "class=\"axis-label\"");
  if (!panel.y.label.empty()) {
    const double x_px = a.left_px - kMarginLeftPx + 16.0, y_px = a.top_px + a.height_px / 2.0;
    out += text_element(x_px, y_px, "middle", kFontSizePx, rich_text(panel.y.label, kFontSizePx),
                        "class=\"axis-label\" transform=\"rotate(-90 " + coord(x_px) + " " + coord(y_px) + ")\"");
  }
}

// Top-left corner of the legend box inside the plot area at the chosen (or least crowded) corner.
std::pair<double, double> legend_corner(const Panel& panel, const PlotArea& a, const Rect& size) {
  const double left = a.left_px + kLegendInsetPx, right = a.left_px + a.width_px - kLegendInsetPx - size.width_px;
  const double top = a.top_px + kLegendInsetPx, bottom = a.top_px + a.height_px - kLegendInsetPx - size.height_px;
  const std::array<std::pair<LegendPlacement, std::pair<double, double>>, 4> corners{{
      {LegendPlacement::top_right, {right, top}},
      {LegendPlacement::top_left, {left, top}},
      {LegendPlacement::bottom_right, {right, bottom}},
      {LegendPlacement::bottom_left, {left, bottom}},
  }};
  if (panel.legend != LegendPlacement::best) {
    for (const auto& [placement, corner] : corners)
      if (placement == panel.legend) return corner;
  }
  auto samples = sample_pixels(panel.series, a);
  add_guide_pixels(panel, a, samples);
  std::size_t best_count = std::numeric_limits<std::size_t>::max();
  std::pair<double, double> best = corners[0].second;
  for (const auto& [placement, corner] : corners) {
    const Rect box{corner.first - 2.0, corner.second - 2.0, size.width_px + 4.0, size.height_px + 4.0};
    const auto count = static_cast<std::size_t>(
        std::count_if(samples.begin(), samples.end(), [&](const auto& p) { return box.contains(p.first, p.second); }));
    if (count < best_count) {
      best_count = count;
      best = corner;
    }
  }
  return best;
}

}  // namespace

double PlotArea::px(double value_x) const { return left_px + x.fraction(value_x) * width_px; }
double PlotArea::py(double value_y) const { return top_px + (1.0 - y.fraction(value_y)) * height_px; }
bool PlotArea::inside(double value_x, double value_y) const {
  if (!accepts(value_x, value_y)) return false;
  const double fx = x.fraction(value_x), fy = y.fraction(value_y);
  return fx >= -kDomainTolerance && fx <= 1.0 + kDomainTolerance && fy >= -kDomainTolerance &&
         fy <= 1.0 + kDomainTolerance;
}

void draw_panel(const Panel& panel, const Rect& box, std::string_view clip_id, std::string& out) {
  const Rect legend = panel.legend == LegendPlacement::none ? Rect{} : legend_size(panel.series);
  const bool outside = panel.legend == LegendPlacement::outside_right && legend.width_px > 0.0;
  const double right_px = kMarginRightPx + (outside ? legend.width_px + kLegendInsetPx : 0.0);
  const Rect plot{box.left_px + kMarginLeftPx, box.top_px + kMarginTopPx,
                  std::max(10.0, box.width_px - kMarginLeftPx - right_px),
                  std::max(10.0, box.height_px - kMarginTopPx - kMarginBottomPx)};
  const PlotArea area = make_area(panel, plot);
  out += "<g class=\"panel\">\n";
  out += "<clipPath id=\"" + escape_xml(clip_id) + "\"><rect x=\"" + coord(plot.left_px) + "\" y=\"" +
         coord(plot.top_px) + "\" width=\"" + coord(plot.width_px) + "\" height=\"" + coord(plot.height_px) +
         "\"/></clipPath>\n";
  draw_grid(panel, area, out);
  draw_guides(panel, area, out);
  for (std::size_t i = 0; i < panel.series.size(); ++i) draw_band(panel.series[i], i, area, out);
  const std::string clip_url = "url(#" + escape_xml(clip_id) + ")";
  for (std::size_t i = 0; i < panel.series.size(); ++i) draw_series(panel.series[i], i, area, clip_url, out);
  if (!has_points(panel, area) && !panel.empty_message.empty())
    out += text_element(plot.left_px + plot.width_px / 2.0, plot.top_px + plot.height_px / 2.0, "middle", kFontSizePx,
                        escape_xml(panel.empty_message), "fill-opacity=\"0.6\"");
  draw_axes(panel, area, out);
  if (!panel.title.empty())
    out += text_element(plot.left_px + plot.width_px / 2.0, box.top_px + 19.0, "middle", 13.0,
                        rich_text(panel.title, 13.0), "font-weight=\"bold\" class=\"panel-title\"");
  if (legend.width_px > 0.0) {
    const auto [left_px, top_px] = outside ? std::pair{plot.left_px + plot.width_px + kLegendInsetPx, plot.top_px}
                                           : legend_corner(panel, area, legend);
    draw_legend(panel.series, left_px, top_px, out);
  }
  out += "</g>\n";
}

}  // namespace scree::svg::detail
