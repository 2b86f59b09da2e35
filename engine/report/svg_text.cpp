#include "report/svg_text.hpp"

#include <charconv>
#include <cmath>
#include <system_error>
#include <vector>

#include "core/utf8.hpp"

namespace scree::svg {

std::string escape_xml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t length = utf8_sequence_at(text, i);
    if (length == 0) {
      out += '?';
      ++i;
      continue;
    }
    if (length > 1) {
      out.append(text.substr(i, length));
      i += length;
      continue;
    }
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        if (c >= 0x20 || c == '\t' || c == '\n' || c == '\r') out += static_cast<char>(c);
        break;
    }
    ++i;
  }
  return out;
}

std::string format_fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "0";
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  if (error != std::errc()) return "0";
  std::string text(buffer, end);
  if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

std::string format_label(double value, int decimals) {
  std::string text = format_fixed(value, decimals);
  if (!text.empty() && text.front() == '-') text.replace(0, 1, "\xE2\x88\x92");
  return text;
}

namespace {

struct TextRun {
  std::string_view text;
  int shift = 0;  // -1 subscript, 0 baseline, +1 superscript
};

std::vector<TextRun> split_markup(std::string_view text) {
  std::vector<TextRun> runs;
  std::size_t start = 0, i = 0;
  while (i + 1 < text.size()) {
    const char c = text[i];
    if ((c == '_' || c == '^') && text[i + 1] == '{') {
      const std::size_t close = text.find('}', i + 2);
      if (close != std::string_view::npos) {
        if (i > start) runs.push_back({text.substr(start, i - start), 0});
        runs.push_back({text.substr(i + 2, close - i - 2), c == '_' ? -1 : 1});
        i = start = close + 1;
        continue;
      }
    }
    ++i;
  }
  if (start < text.size()) runs.push_back({text.substr(start), 0});
  return runs;
}

constexpr double kScriptScale = 0.75;  // size of sub/superscripts relative to the text

}  // namespace

double estimate_text_width_px(std::string_view text, double font_size_px) {
  double width = 0.0;
  for (const TextRun& run : split_markup(text))
    width += 0.6 * font_size_px * (run.shift == 0 ? 1.0 : kScriptScale) * static_cast<double>(utf8_length(run.text));
  return width;
}

std::string plain_text(std::string_view text) {
  std::string out;
  for (const TextRun& run : split_markup(text)) {
    if (run.shift != 0) out += run.shift < 0 ? '_' : '^';
    out += run.text;
  }
  return out;
}

std::string rich_text(std::string_view text, double font_size_px) {
  std::string out;
  int current = 0;  // baseline shift in effect (px, down positive)
  int shift_px = 0;
  for (const TextRun& run : split_markup(text)) {
    const int target =
        run.shift == 0 ? 0 : static_cast<int>(std::lround(font_size_px * 0.35)) * (run.shift < 0 ? 1 : -1);
    shift_px = target - current;
    current = target;
    if (run.shift == 0 && shift_px == 0) {
      out += escape_xml(run.text);
      continue;
    }
    out += "<tspan";
    if (shift_px != 0) {
      out += " dy=\"";
      out += std::to_string(shift_px);
      out += '"';
    }
    if (run.shift != 0) {
      out += " font-size=\"";
      out += format_fixed(font_size_px * kScriptScale, 1);
      out += '"';
    }
    out += '>';
    out += escape_xml(run.text);
    out += "</tspan>";
  }
  return out;
}

}  // namespace scree::svg
