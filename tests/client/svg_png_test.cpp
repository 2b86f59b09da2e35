// The client's PNG path without a server: SVG rendered by librsvg + cairo, read back by libpng
// (png_image.cpp): colours, clipping, dashes, text where it is anchored, non-ASCII labels in a
// font that has their glyphs, and bad input.
#include "svg_png.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "font_coverage.hpp"
#include "png_image.hpp"

namespace scree::client::test {
namespace {

std::string svg(const std::string& body, int width = 40, int height = 30) {
  return "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) +
         "\" height=\"" + std::to_string(height) + "\" font-family=\"DejaVu Sans, sans-serif\">\n" + body + "</svg>\n";
}

PngImage render(const std::string& svg_text, double scale) {
  PngImage image = decode_png(svg_to_png(svg_text, scale));
  EXPECT_TRUE(image.error.empty()) << image.error;
  return image;
}

TEST(ClientPng, ShapesHaveTheirColourOpacityAndPlace) {
  const PngImage image = render(svg("<rect x=\"10\" y=\"5\" width=\"10\" height=\"10\" fill=\"#ff0000\"/>\n"
                                    "<rect x=\"25\" y=\"5\" width=\"10\" height=\"10\" fill=\"#0000ff\" "
                                    "fill-opacity=\"0.5\"/>\n"),
                                2.0);
  ASSERT_EQ(image.width_px, 80u);  // 40 x 30 SVG units at 2 pixels each
  ASSERT_EQ(image.height_px, 60u);
  EXPECT_FALSE(image.has_alpha);  // opaque RGB on white paper
  const Rgb red = image.at(30, 20);
  EXPECT_EQ(red.r, 255);
  EXPECT_EQ(red.g, 0);
  EXPECT_EQ(red.b, 0);
  const Rgb half_blue = image.at(60, 20);
  EXPECT_NEAR(half_blue.r, 128, 1);
  EXPECT_EQ(half_blue.b, 255);
  EXPECT_TRUE(image.at(5, 5).white());    // the uncovered paper is white, not transparent
  EXPECT_TRUE(image.at(30, 40).white());  // below the red square (y 10..30 in pixels)
  EXPECT_EQ(image.ink(0, 0, 79, 59), 2u * 20u * 20u);
}

TEST(ClientPng, StrokesAreClippedAndDashed) {
  const PngImage image =
      render(svg("<clipPath id=\"c\"><rect x=\"0\" y=\"0\" width=\"20\" height=\"30\"/></clipPath>\n"
                 "<g clip-path=\"url(#c)\"><polyline points=\"0,10 40,10\" fill=\"none\" stroke=\"#000000\" "
                 "stroke-width=\"2\"/></g>\n"
                 "<line x1=\"0\" y1=\"20\" x2=\"40\" y2=\"20\" stroke=\"#000000\" stroke-width=\"2\" "
                 "stroke-dasharray=\"5 5\"/>\n"),
             1.0);
  EXPECT_GT(image.ink(2, 9, 17, 10), 25u);   // the line inside the clip
  EXPECT_EQ(image.ink(21, 8, 39, 12), 0u);   // and nothing of it outside
  EXPECT_GT(image.ink(1, 19, 3, 20), 4u);    // first dash (0..5)
  EXPECT_EQ(image.ink(6, 18, 8, 22), 0u);    // first gap (5..10)
  EXPECT_GT(image.ink(11, 19, 13, 20), 4u);  // second dash (10..15)
}

TEST(ClientPng, TextIsDrawnWhereItIsAnchored) {
  // 10 px DejaVu Sans: capitals about 7 px above the baseline at y = 20, "Abcd" about 26 px wide.
  const PngImage start =
      render(svg("<text x=\"4\" y=\"20\" font-size=\"10\" fill=\"#222222\">Abcd</text>\n", 60, 30), 1.0);
  EXPECT_GT(start.ink(4, 12, 32, 20), 20u);
  EXPECT_EQ(start.ink(0, 0, 59, 10), 0u);
  EXPECT_EQ(start.ink(36, 0, 59, 29), 0u);
  const PngImage end =
      render(svg("<text x=\"56\" y=\"20\" font-size=\"10\" text-anchor=\"end\" fill=\"#222222\">A&amp;&#946;</text>\n",
                 60, 30),
             1.0);
  EXPECT_GT(end.ink(34, 12, 57, 22), 15u);
  EXPECT_EQ(end.ink(0, 0, 30, 29), 0u);
  const PngImage rotated =
      render(svg("<text x=\"20\" y=\"25\" font-size=\"10\" text-anchor=\"middle\" fill=\"#000000\" "
                 "transform=\"rotate(-90 20 25)\">HH</text>\n",
                 40, 50),
             1.0);
  EXPECT_GT(rotated.ink(12, 17, 20, 33), 20u);  // a column of text, read bottom to top
  EXPECT_EQ(rotated.ink(23, 0, 39, 49), 0u);
  EXPECT_EQ(rotated.ink(0, 0, 39, 14), 0u);
}

// Labels that a bitmap font of ASCII glyphs drew as boxes: each is drawn, in a font with a glyph
// for every character of it.
TEST(ClientPng, NonAsciiLabelsAreDrawnWithRealGlyphs) {
  for (const std::string label : {"Φ_L large", "µ", "⟨E_k⟩ (J)", "α ± std", "−0.5", "grain–grain Δ → 100 %"}) {
    SCOPED_TRACE(label);
    const FontCoverage font = font_coverage("DejaVu Sans", label);
    EXPECT_EQ(font.matched_family, "DejaVu Sans") << "fonts-dejavu-core is not installed";
    EXPECT_TRUE(font.missing.empty()) << font.missing.size() << " characters without a glyph";
    const PngImage image = render(svg("<text x=\"4\" y=\"20\" font-size=\"12\">" + label + "</text>\n", 200, 30), 1.0);
    EXPECT_GT(image.ink(4, 8, 199, 24), 15u);
    EXPECT_EQ(image.ink(0, 0, 199, 5), 0u);
  }
  // The check can fail: a private-use character is in no font.
  EXPECT_EQ(font_coverage("DejaVu Sans", "a\xEE\x80\x80").missing, std::u32string(1, U'\uE000'));
}

// Every species and job name in examples/ has its glyphs in the plots' font.
TEST(ClientPng, TheExamplesNamesHaveGlyphs) {
  std::string names;
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(SCREE_EXAMPLES_DIR)) {
    if (entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path());
    const nlohmann::json spec = nlohmann::json::parse(in);
    names += spec.value("name", std::string());
    for (const auto& species : spec.value("species", nlohmann::json::array()))
      names += species.value("name", std::string());
    ++files;
  }
  ASSERT_GE(files, 8u);
  EXPECT_TRUE(font_coverage("DejaVu Sans", names).missing.empty()) << names;
}

TEST(ClientPng, BadSvgIsRejectedWithTheReason) {
  try {
    svg_to_png("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" height=\"10\"><g></svg>", 1.0);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the plot's SVG does not parse"), std::string::npos) << e.what();
  }
  EXPECT_THROW(svg_to_png("<svg xmlns=\"http://www.w3.org/2000/svg\"></svg>", 1.0), std::runtime_error);  // no size
  EXPECT_THROW(svg_to_png("not XML at all", 1.0), std::runtime_error);
  EXPECT_THROW(svg_to_png(svg(""), 0.0), std::invalid_argument);
  EXPECT_THROW(svg_to_png(svg("", 20000, 10), 2.0), std::runtime_error);  // 40 000 pixels wide
}

}  // namespace
}  // namespace scree::client::test
