// Drawing of one series: shaded band, lines broken at gaps, error bars, markers.
#include <algorithm>
#include <cmath>

#include "report/svg_canvas.hpp"
#include "report/svg_text.hpp"

namespace scree::svg::detail {

namespace {

constexpr double kPixelLimit = 1.0e6;  // coordinates are clamped to ±this (far outside any plot)
constexpr double kErrorCapPx = 3.0;

double clamp_px(double value) { return std::clamp(value, -kPixelLimit, kPixelLimit); }

// Runs of consecutive indices at which `valid(i)` holds.
template <typename Valid>
std::vector<std::vector<std::size_t>> runs(std::size_t n, Valid valid) {
  std::vector<std::vector<std::size_t>> result;
  std::vector<std::size_t> current;
  for (std::size_t i = 0; i < n; ++i) {
    if (valid(i)) {
      current.push_back(i);
    } else if (!current.empty()) {
      result.push_back(std::move(current));
      current.clear();
    }
  }
  if (!current.empty()) result.push_back(std::move(current));
  return result;
}

std::optional<std::pair<double, double>> point(const Series& series, const PlotArea& area, std::size_t i) {
  const std::optional<double> y = value_at(series.y, i);
  if (!y || !area.accepts(series.x[i], *y)) return std::nullopt;
  return std::pair{clamp_px(area.px(series.x[i])), clamp_px(area.py(*y))};
}

std::size_t point_count(const Series& series) { return std::min(series.x.size(), series.y.size()); }

void append_points(const std::vector<std::pair<double, double>>& points, std::string& out) {
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (k > 0) out += ' ';
    out += coord(points[k].first) + "," + coord(points[k].second);
  }
}

void stroke_attributes(const Style& style, std::string_view color, std::string& out) {
  out += " fill=\"none\" stroke=\"" + escape_xml(color) + "\" stroke-width=\"" + format_fixed(style.line_width_px, 2) +
         "\" stroke-linejoin=\"round\"";
  const std::string_view dashes = dash_array(style.dash);
  if (!dashes.empty()) out += " stroke-dasharray=\"" + std::string(dashes) + "\"";
  if (style.dash == Dash::dotted) out += " stroke-linecap=\"round\"";
}

void draw_error_bars(const Series& series, const PlotArea& area, std::string_view color, std::string& out) {
  if (series.y_error.empty()) return;
  const std::size_t n = std::min(point_count(series), series.y_error.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::optional<double> y = value_at(series.y, i);
    const std::optional<double> e = value_at(series.y_error, i);
    if (!y || !e || !area.accepts(series.x[i], *y)) continue;
    const double half = std::abs(*e);
    double low = *y - half;
    if (!area.y.accepts(low)) low = area.y.min;  // a log axis cannot show values <= 0
    const double x_px = clamp_px(area.px(series.x[i]));
    const double top_px = clamp_px(area.py(*y + half)), bottom_px = clamp_px(area.py(low));
    out += "<path d=\"M" + coord(x_px) + " " + coord(top_px) + "V" + coord(bottom_px) + "M" +
           coord(x_px - kErrorCapPx) + " " + coord(top_px) + "H" + coord(x_px + kErrorCapPx) + "M" +
           coord(x_px - kErrorCapPx) + " " + coord(bottom_px) + "H" + coord(x_px + kErrorCapPx) +
           "\" fill=\"none\" stroke=\"" + escape_xml(color) + "\" stroke-width=\"1\"/>\n";
  }
}

}  // namespace

std::optional<double> value_at(const Values& values, std::size_t i) {
  if (i >= values.size() || !values[i] || !std::isfinite(*values[i])) return std::nullopt;
  return values[i];
}

std::string series_color(const Series& series, std::size_t index) {
  return series.style.color.empty() ? std::string(palette_color(index)) : series.style.color;
}

std::string_view dash_array(Dash dash) {
  switch (dash) {
    case Dash::solid:
      return "";
    case Dash::dashed:
      return "7 4";
    case Dash::dotted:
      return "1.5 3.5";
    case Dash::dash_dot:
      return "8 3 1.5 3";
  }
  return "";
}

std::string coord(double value_px) { return format_fixed(value_px, 2); }

void draw_band(const Series& series, std::size_t index, const PlotArea& area, std::string& out) {
  if (series.band_low.empty() || series.band_high.empty()) return;
  const std::size_t n = std::min({series.x.size(), series.band_low.size(), series.band_high.size()});
  auto valid = [&](std::size_t i) {
    const auto lo = value_at(series.band_low, i), hi = value_at(series.band_high, i);
    return lo && hi && area.accepts(series.x[i], *lo) && area.accepts(series.x[i], *hi);
  };
  const std::string color = series_color(series, index);
  out += "<g class=\"band\" data-index=\"" + std::to_string(index) + "\">\n";
  for (const auto& run : runs(n, valid)) {
    if (run.size() < 2) continue;
    std::vector<std::pair<double, double>> outline;
    for (const std::size_t i : run)
      outline.emplace_back(clamp_px(area.px(series.x[i])), clamp_px(area.py(*value_at(series.band_high, i))));
    for (auto it = run.rbegin(); it != run.rend(); ++it)
      outline.emplace_back(clamp_px(area.px(series.x[*it])), clamp_px(area.py(*value_at(series.band_low, *it))));
    out += "<polygon points=\"";
    append_points(outline, out);
    out += "\" fill=\"" + escape_xml(color) + "\" fill-opacity=\"" + format_fixed(series.style.band_opacity, 3) +
           "\" stroke=\"none\"/>\n";
  }
  out += "</g>\n";
}

void draw_series(const Series& series, std::size_t index, const PlotArea& area, std::string_view clip_url,
                 std::string& out) {
  const std::size_t n = point_count(series);
  const std::string color = series_color(series, index);
  const auto segments = runs(n, [&](std::size_t i) { return point(series, area, i).has_value(); });
  out += "<g class=\"series\" data-index=\"" + std::to_string(index) + "\">\n";
  if (!series.label.empty()) out += "<title>" + escape_xml(series.label) + "</title>\n";
  out += "<g clip-path=\"" + std::string(clip_url) + "\">\n";
  if (series.style.line) {
    for (const auto& run : segments) {
      std::vector<std::pair<double, double>> points;
      for (const std::size_t i : run) points.push_back(*point(series, area, i));
      if (points.size() == 1 && series.style.marker == Marker::none) {
        // An isolated point between gaps would vanish as a one-point line: draw it as a dot.
        out += "<circle cx=\"" + coord(points[0].first) + "\" cy=\"" + coord(points[0].second) + "\" r=\"" +
               format_fixed(series.style.line_width_px, 2) + "\" fill=\"" + escape_xml(color) + "\"/>\n";
        continue;
      }
      out += "<polyline points=\"";
      append_points(points, out);
      out += "\"";
      stroke_attributes(series.style, color, out);
      out += "/>\n";
    }
  }
  draw_error_bars(series, area, color, out);
  out += "</g>\n";
  if (series.style.marker != Marker::none) {
    for (const auto& run : segments)
      for (const std::size_t i : run) {
        const double y = *value_at(series.y, i);
        if (!area.inside(series.x[i], y)) continue;  // markers are not clipped, so skip outside ones
        const auto [x_px, y_px] = *point(series, area, i);
        draw_marker(series.style.marker, x_px, y_px, series.style, color, out);
      }
  }
  out += "</g>\n";
}

void draw_marker(Marker marker, double x_px, double y_px, const Style& style, std::string_view color,
                 std::string& out) {
  const double r = style.marker_size_px / 2.0;
  const std::string paint =
      style.marker_filled
          ? "fill=\"" + escape_xml(color) + "\" stroke=\"" + escape_xml(color) + "\" stroke-width=\"0.8\""
          : "fill=\"#ffffff\" stroke=\"" + escape_xml(color) + "\" stroke-width=\"1.4\"";
  auto polygon = [&](const std::vector<std::pair<double, double>>& corners) {
    out += "<polygon points=\"";
    std::vector<std::pair<double, double>> absolute;
    for (const auto& [dx, dy] : corners) absolute.emplace_back(x_px + dx, y_px + dy);
    append_points(absolute, out);
    out += "\" " + paint + "/>\n";
  };
  switch (marker) {
    case Marker::none:
      return;
    case Marker::circle:
      out += "<circle cx=\"" + coord(x_px) + "\" cy=\"" + coord(y_px) + "\" r=\"" + coord(r) + "\" " + paint + "/>\n";
      return;
    case Marker::square:
      polygon({{-r * 0.9, -r * 0.9}, {r * 0.9, -r * 0.9}, {r * 0.9, r * 0.9}, {-r * 0.9, r * 0.9}});
      return;
    case Marker::triangle:
      polygon({{0.0, -r * 1.1}, {r * 1.05, r * 0.75}, {-r * 1.05, r * 0.75}});
      return;
    case Marker::diamond:
      polygon({{0.0, -r * 1.2}, {r, 0.0}, {0.0, r * 1.2}, {-r, 0.0}});
      return;
    case Marker::cross:
    case Marker::plus: {
      const double d = marker == Marker::cross ? r * 0.8 : r;
      const std::string path = marker == Marker::cross
                                   ? "M" + coord(x_px - d) + " " + coord(y_px - d) + "L" + coord(x_px + d) + " " +
                                         coord(y_px + d) + "M" + coord(x_px - d) + " " + coord(y_px + d) + "L" +
                                         coord(x_px + d) + " " + coord(y_px - d)
                                   : "M" + coord(x_px - d) + " " + coord(y_px) + "H" + coord(x_px + d) + "M" +
                                         coord(x_px) + " " + coord(y_px - d) + "V" + coord(y_px + d);
      out += "<path d=\"" + path + "\" fill=\"none\" stroke=\"" + escape_xml(color) + "\" stroke-width=\"1.6\"/>\n";
      return;
    }
  }
}

std::vector<std::pair<double, double>> sample_pixels(const std::vector<Series>& series, const PlotArea& area) {
  constexpr double kSpacingPx = 4.0;
  std::vector<std::pair<double, double>> samples;
  for (const Series& s : series) {
    bool has_previous = false;
    std::pair<double, double> previous{0.0, 0.0};
    for (std::size_t i = 0; i < point_count(s); ++i) {
      const auto p = point(s, area, i);
      if (p && has_previous && s.style.line) {
        const double dx = p->first - previous.first, dy = p->second - previous.second;
        const int steps = static_cast<int>(std::min(2000.0, std::ceil(std::hypot(dx, dy) / kSpacingPx)));
        for (int k = 1; k < steps; ++k) {
          const double f = static_cast<double>(k) / steps;
          samples.emplace_back(previous.first + f * dx, previous.second + f * dy);
        }
      }
      has_previous = p.has_value();
      if (p) {
        samples.push_back(*p);
        previous = *p;
      }
    }
  }
  return samples;
}

}  // namespace scree::svg::detail
