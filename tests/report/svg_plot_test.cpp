#include "report/svg_plot.hpp"

#include <cmath>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "xml_check.hpp"

namespace scree::svg {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// The text of the first series group with this index.
std::string series_group(const std::string& svg, std::size_t index) {
  const std::string open = "<g class=\"series\" data-index=\"" + std::to_string(index) + "\">";
  const std::size_t start = svg.find(open);
  if (start == std::string::npos) return {};
  // series groups hold one nested <g> (the clipped lines): the group ends at the second "</g>" after the nested one
  // closes
  std::size_t depth = 0, at = start;
  while (at < svg.size()) {
    const std::size_t next_open = svg.find("<g", at + 1), next_close = svg.find("</g>", at + 1);
    if (next_close == std::string::npos) return {};
    if (next_open != std::string::npos && next_open < next_close) {
      ++depth;
      at = next_open;
    } else {
      if (depth == 0) return svg.substr(start, next_close + 4 - start);
      --depth;
      at = next_close;
    }
  }
  return {};
}

// Number of "x,y" pairs in each polyline of the text.
std::vector<std::size_t> polyline_sizes(const std::string& text) {
  std::vector<std::size_t> sizes;
  const std::regex polyline("<polyline points=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), polyline); it != std::sregex_iterator(); ++it)
    sizes.push_back(count((*it)[1].str(), ","));
  return sizes;
}

Figure two_series_figure() {
  Panel panel;
  panel.title = "Test panel";
  panel.x.label = "t (s)";
  panel.y.label = "v (m/s)";
  panel.series.push_back(line("first", {0.0, 1.0, 2.0, 3.0}, std::vector<double>{1.0, 2.0, 1.5, 3.0}));
  Style dashed;
  dashed.dash = Dash::dashed;
  dashed.marker = Marker::square;
  panel.series.push_back(line("second", {0.0, 1.0, 2.0}, std::vector<double>{0.5, 0.7, 0.9}, dashed));
  Figure figure;
  figure.title = "Figure";
  figure.panels.push_back(panel);
  return figure;
}

TEST(SvgPlot, WellFormedWithOnePolylinePerSeries) {
  const std::string svg = render_svg(two_series_figure());
  const auto check = test::check_xml(svg);
  ASSERT_TRUE(check.ok) << check.problem;
  EXPECT_EQ(check.root, "svg");
  EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_EQ(polyline_sizes(series_group(svg, 0)), std::vector<std::size_t>{4});
  EXPECT_EQ(polyline_sizes(series_group(svg, 1)), std::vector<std::size_t>{3});
  EXPECT_EQ(count(series_group(svg, 1), "<polygon"), 3u);  // one square marker per point
  EXPECT_NE(series_group(svg, 1).find("stroke-dasharray"), std::string::npos);
  EXPECT_EQ(count(svg, "<g class=\"legend\">"), 1u);
}

TEST(SvgPlot, PointsMapToThePlotArea) {
  Panel panel;
  panel.x.min = 0.0;
  panel.x.max = 10.0;
  panel.y.min = 0.0;
  panel.y.max = 10.0;
  panel.series.push_back(line("", {0.0, 10.0}, std::vector<double>{0.0, 10.0}));
  Figure figure;
  figure.panels.push_back(panel);
  const std::string svg = render_svg(figure);
  // The plot area runs from (66, 30) to (480 - 16, 340 - 46): the line goes corner to corner.
  EXPECT_NE(svg.find("<polyline points=\"66.00,294.00 464.00,30.00\""), std::string::npos) << svg;
}

TEST(SvgPlot, GapsSplitTheLine) {
  Panel panel;
  panel.series.push_back(line("gappy", {0, 1, 2, 3, 4, 5}, Values{1.0, 2.0, std::nullopt, 3.0, NAN, 4.0}));
  Figure figure;
  figure.panels.push_back(panel);
  const std::string svg = render_svg(figure);
  ASSERT_TRUE(test::check_xml(svg).ok);
  const std::string group = series_group(svg, 0);
  EXPECT_EQ(polyline_sizes(group), std::vector<std::size_t>{2});
  EXPECT_EQ(count(group, "<circle"), 2u);  // the lone points at x = 3 and 5 are drawn as dots
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

TEST(SvgPlot, EmptyAndAllNullSeriesAreHandled) {
  Panel panel;
  panel.series.push_back(line("empty", {}, Values{}));
  panel.series.push_back(line("nulls", {0.0, 1.0}, Values{std::nullopt, std::nullopt}));
  Figure figure;
  figure.panels.push_back(panel);
  const std::string svg = render_svg(figure);
  const auto check = test::check_xml(svg);
  ASSERT_TRUE(check.ok) << check.problem;
  EXPECT_EQ(count(svg, "<polyline"), 0u);
  EXPECT_NE(svg.find(">no data<"), std::string::npos);
  EXPECT_NE(svg.find(">empty<"), std::string::npos);  // still in the legend

  Figure nothing;
  const std::string blank = render_svg(nothing);
  EXPECT_TRUE(test::check_xml(blank).ok);
}

TEST(SvgPlot, LogAxisTicksArePowersOfTen) {
  Panel panel;
  panel.y.scale = Scale::log10;
  panel.y.label = "E (J)";
  panel.series.push_back(line("energy", {0, 1, 2, 3, 4}, Values{0.0, 3e-4, 2e-2, 0.7, -1.0}));
  Figure figure;
  figure.panels.push_back(panel);
  const std::string svg = render_svg(figure);
  ASSERT_TRUE(test::check_xml(svg).ok);
  const std::regex tick(R"(class="tick-y">10<tspan dy="-4" font-size="8.2">([^<]*)</tspan>)");
  std::vector<std::string> exponents;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tick); it != std::sregex_iterator(); ++it)
    exponents.push_back((*it)[1].str());
  EXPECT_EQ(exponents, (std::vector<std::string>{"\xE2\x88\x92"
                                                 "4",
                                                 "\xE2\x88\x92"
                                                 "3",
                                                 "\xE2\x88\x92"
                                                 "2",
                                                 "\xE2\x88\x92"
                                                 "1",
                                                 "0"}));
  // Values <= 0 cannot be drawn on a log axis: only the three positive points form the line.
  EXPECT_EQ(polyline_sizes(series_group(svg, 0)), std::vector<std::size_t>{3});
}

TEST(SvgPlot, SameFigureSameBytes) {
  const std::string a = render_svg(two_series_figure());
  const std::string b = render_svg(two_series_figure());
  EXPECT_EQ(a, b);
}

TEST(SvgPlot, TextIsEscaped) {
  Figure figure = two_series_figure();
  figure.title = "a < b & \"c\" > 'd'";
  figure.panels[0].series[0].label = "<script>alert(1)</script>";
  figure.panels[0].x.label = "x & y (m)";
  const std::string svg = render_svg(figure);
  const auto check = test::check_xml(svg);
  ASSERT_TRUE(check.ok) << check.problem;
  EXPECT_EQ(svg.find("<script>"), std::string::npos);
  EXPECT_NE(svg.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(svg.find("a &lt; b &amp; &quot;c&quot; &gt; &apos;d&apos;"), std::string::npos);
  EXPECT_NE(svg.find("x &amp; y (m)"), std::string::npos);
}

TEST(SvgPlot, BandAndErrorBars) {
  Series s = line("alpha", {0.0, 1.0, 2.0, 3.0}, Values{0.5, 0.6, 0.7, 0.9});
  s.band_low = {0.4, 0.5, std::nullopt, 0.8};
  s.band_high = {0.6, 0.7, std::nullopt, 1.0};
  s.y_error = {0.1, std::nullopt, 0.1, 0.1};
  Panel panel;
  panel.series.push_back(s);
  Figure figure;
  figure.panels.push_back(panel);
  const std::string svg = render_svg(figure);
  ASSERT_TRUE(test::check_xml(svg).ok);
  // The band has a gap at x = 2: one polygon over x = 0..1 (4 corners); the run at x = 3 alone is too short.
  const std::regex band(R"re(<g class="band" data-index="0">\n<polygon points="([^"]*)")re");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(svg, match, band));
  EXPECT_EQ(count(match[1].str(), ","), 4u);
  EXPECT_EQ(count(svg, "<polygon"), 1u);
  EXPECT_EQ(count(series_group(svg, 0), "<path d=\"M"), 3u);  // three error bars
}

TEST(SvgPlot, PanelsOnAGrid) {
  Figure figure = two_series_figure();
  figure.panels.push_back(figure.panels[0]);
  figure.panels.push_back(figure.panels[0]);
  figure.columns = 2;
  const std::string svg = render_svg(figure);
  ASSERT_TRUE(test::check_xml(svg).ok);
  EXPECT_EQ(count(svg, "<g class=\"panel\">"), 3u);
  EXPECT_NE(svg.find("width=\"960.00\" height=\"714.00\""), std::string::npos);  // 2 × 480, 34 + 2 × 340
  EXPECT_EQ(count(svg, "id=\"fig-clip-"), 3u);
}

TEST(SvgPlot, FixedLimitsClipLinesAndDropOutsideMarkers) {
  Style style;
  style.marker = Marker::circle;
  Panel panel;
  panel.x.min = 0.0;
  panel.x.max = 1.0;
  panel.series.push_back(line("s", {0.0, 0.5, 2.0}, std::vector<double>{1.0, 2.0, 3.0}, style));
  Figure figure;
  figure.panels.push_back(panel);
  const std::string svg = render_svg(figure);
  EXPECT_EQ(count(series_group(svg, 0), "<circle"), 2u);
  EXPECT_NE(series_group(svg, 0).find("clip-path=\"url(#fig-clip-0)\""), std::string::npos);
}

TEST(SvgPlot, PaletteIsOkabeIto) {
  EXPECT_EQ(palette_color(0), "#0072B2");
  EXPECT_EQ(palette_color(1), "#D55E00");
  EXPECT_EQ(palette_color(7), palette_color(0));
}

}  // namespace
}  // namespace scree::svg
