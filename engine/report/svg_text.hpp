#pragma once
// Text helpers for the SVG writer: XML escaping and locale-independent number formatting, so
// that the same figure always gives the same bytes.
#include <cstddef>
#include <string>
#include <string_view>

namespace scree::svg {

// Escapes & < > " ' for XML text and attribute values; drops control characters that XML 1.0
// forbids (tab, newline and carriage return are kept) and invalid UTF-8 bytes (replaced by '?').
std::string escape_xml(std::string_view text);

// Fixed-point text with `decimals` digits after the point; never "-0". Non-finite values give "0"
// (callers skip them before formatting; this only keeps the output well formed).
std::string format_fixed(double value, int decimals);

// As format_fixed, with the ASCII hyphen replaced by the typographic minus (U+2212) for labels.
std::string format_label(double value, int decimals);

// Estimated width of text drawn in a sans-serif font (px): code points × 0.6 × font size; rich
// text markup (below) does not count and sub/superscripts count at their smaller size.
double estimate_text_width_px(std::string_view text, double font_size_px);

// Escaped content for a <text> element, with a small markup: "_{...}" is set as a subscript and
// "^{...}" as a superscript (e.g. "E_{k}", "10^{-3}"). No nesting; anything else is literal.
std::string rich_text(std::string_view text, double font_size_px);

// The text of rich text markup without its braces, for plain-text uses ("E_{k}" → "E_k").
std::string plain_text(std::string_view text);

}  // namespace scree::svg
