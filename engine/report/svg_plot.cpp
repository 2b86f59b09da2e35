// Figure layout: panels on a grid, the document header and title.
#include "report/svg_plot.hpp"

#include <array>
#include <cmath>

#include "report/svg_canvas.hpp"
#include "report/svg_text.hpp"

namespace scree::svg {

namespace {

constexpr double kFigureTitleHeightPx = 34.0;
constexpr std::string_view kFontFamily = "DejaVu Sans, Helvetica, Arial, sans-serif";

}  // namespace

std::string_view palette_color(std::size_t index) {
  // Okabe & Ito (2008): blue, vermillion, bluish green, reddish purple, orange, sky blue, black.
  static constexpr std::array<std::string_view, 7> kColors{"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                           "#E69F00", "#56B4E9", "#000000"};
  return kColors[index % kColors.size()];
}

Values to_values(const std::vector<double>& values) { return Values(values.begin(), values.end()); }

Series line(std::string label, std::vector<double> x, Values y, Style style) {
  Series series;
  series.label = std::move(label);
  series.x = std::move(x);
  series.y = std::move(y);
  series.style = std::move(style);
  return series;
}

Series line(std::string label, std::vector<double> x, const std::vector<double>& y, Style style) {
  return line(std::move(label), std::move(x), to_values(y), std::move(style));
}

Series scatter(std::string label, std::vector<double> x, Values y, Marker marker, std::string color) {
  Style style;
  style.line = false;
  style.marker = marker;
  style.color = std::move(color);
  return line(std::move(label), std::move(x), std::move(y), std::move(style));
}

std::string render_svg(const Figure& figure) {
  const std::size_t count = figure.panels.size();
  const std::size_t columns = figure.columns == 0 ? std::max<std::size_t>(count, 1) : figure.columns;
  const std::size_t rows = count == 0 ? 1 : (count + columns - 1) / columns;
  const double title_px = figure.title.empty() ? 0.0 : kFigureTitleHeightPx;
  const double width_px =
      figure.panel_width_px * static_cast<double>(std::min(columns, std::max<std::size_t>(count, 1)));
  const double height_px = title_px + figure.panel_height_px * static_cast<double>(rows);
  const std::string w = detail::coord(width_px), h = detail::coord(height_px);

  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + w + "\" height=\"" + h +
         "\" viewBox=\"0 0 " + w + " " + h + "\" font-family=\"" + std::string(kFontFamily) + "\">\n";
  if (!figure.title.empty()) out += "<title>" + escape_xml(figure.title) + "</title>\n";
  if (!figure.description.empty()) out += "<desc>" + escape_xml(figure.description) + "</desc>\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  if (!figure.title.empty())
    out += "<text x=\"" + detail::coord(width_px / 2.0) +
           "\" y=\"23\" font-size=\"15\" font-weight=\"bold\" "
           "text-anchor=\"middle\" fill=\"" +
           std::string(detail::kTextColor) + "\" class=\"figure-title\">" + rich_text(figure.title, 15.0) + "</text>\n";
  for (std::size_t p = 0; p < count; ++p) {
    const detail::Rect box{figure.panel_width_px * static_cast<double>(p % columns),
                           title_px + figure.panel_height_px * static_cast<double>(p / columns), figure.panel_width_px,
                           figure.panel_height_px};
    detail::draw_panel(figure.panels[p], box, figure.id_prefix + "-clip-" + std::to_string(p), out);
  }
  out += "</svg>\n";
  return out;
}

}  // namespace scree::svg
