// The legend box: one row per labelled series with a sample of its line, band and marker.
#include <algorithm>

#include "report/svg_canvas.hpp"
#include "report/svg_text.hpp"

namespace scree::svg::detail {

namespace {

constexpr double kRowHeightPx = 17.0;
constexpr double kSampleWidthPx = 26.0;
constexpr double kPaddingPx = 6.0;
constexpr double kGapPx = 6.0;

}  // namespace

Rect legend_size(const std::vector<Series>& series) {
  double text_width_px = 0.0;
  std::size_t rows = 0;
  for (const Series& s : series) {
    if (s.label.empty()) continue;
    ++rows;
    text_width_px = std::max(text_width_px, estimate_text_width_px(s.label, kSmallFontSizePx));
  }
  if (rows == 0) return {};
  return {0.0, 0.0, 2.0 * kPaddingPx + kSampleWidthPx + kGapPx + text_width_px,
          2.0 * kPaddingPx + kRowHeightPx * static_cast<double>(rows)};
}

void draw_legend(const std::vector<Series>& series, double left_px, double top_px, std::string& out) {
  const Rect size = legend_size(series);
  if (size.height_px == 0.0) return;
  out += "<g class=\"legend\">\n<rect x=\"" + coord(left_px) + "\" y=\"" + coord(top_px) + "\" width=\"" +
         coord(size.width_px) + "\" height=\"" + coord(size.height_px) +
         "\" fill=\"#ffffff\" fill-opacity=\"0.88\" stroke=\"#bbbbbb\" stroke-width=\"0.8\" rx=\"3\"/>\n";
  double row_top_px = top_px + kPaddingPx;
  for (std::size_t index = 0; index < series.size(); ++index) {
    const Series& s = series[index];
    if (s.label.empty()) continue;
    const std::string color = series_color(s, index);
    const double mid_px = row_top_px + kRowHeightPx / 2.0;
    const double x0_px = left_px + kPaddingPx, x1_px = x0_px + kSampleWidthPx;
    if (!s.band_low.empty() && !s.band_high.empty())
      out += "<rect x=\"" + coord(x0_px) + "\" y=\"" + coord(mid_px - 5.0) + "\" width=\"" + coord(kSampleWidthPx) +
             "\" height=\"10\" fill=\"" + escape_xml(color) + "\" fill-opacity=\"" +
             format_fixed(s.style.band_opacity, 3) + "\" stroke=\"none\"/>\n";
    if (s.style.line) {
      out += "<line x1=\"" + coord(x0_px) + "\" y1=\"" + coord(mid_px) + "\" x2=\"" + coord(x1_px) + "\" y2=\"" +
             coord(mid_px) + "\" stroke=\"" + escape_xml(color) + "\" stroke-width=\"" +
             format_fixed(s.style.line_width_px, 2) + "\"";
      const std::string_view dashes = dash_array(s.style.dash);
      if (!dashes.empty()) out += " stroke-dasharray=\"" + std::string(dashes) + "\"";
      out += "/>\n";
    }
    if (!s.y_error.empty())
      out += "<path d=\"M" + coord((x0_px + x1_px) / 2.0) + " " + coord(mid_px - 5.0) + "V" + coord(mid_px + 5.0) +
             "\" stroke=\"" + escape_xml(color) + "\" stroke-width=\"1\"/>\n";
    draw_marker(s.style.marker, (x0_px + x1_px) / 2.0, mid_px, s.style, color, out);
    out += "<text x=\"" + coord(x1_px + kGapPx) + "\" y=\"" + coord(mid_px + 4.0) + "\" font-size=\"" +
           format_fixed(kSmallFontSizePx, 1) + "\" fill=\"" + std::string(kTextColor) + "\">" +
           rich_text(s.label, kSmallFontSizePx) + "</text>\n";
    row_top_px += kRowHeightPx;
  }
  out += "</g>\n";
}

}  // namespace scree::svg::detail
