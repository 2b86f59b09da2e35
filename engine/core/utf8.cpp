#include "core/utf8.hpp"

namespace scree {

namespace {

// Length of the sequence that `lead` starts, 0 if it cannot start one (a continuation byte, an
// overlong two-byte lead C0/C1, or beyond U+10FFFF).
std::size_t sequence_length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if (lead >= 0xC2 && lead <= 0xDF) return 2;
  if (lead >= 0xE0 && lead <= 0xEF) return 3;
  if (lead >= 0xF0 && lead <= 0xF4) return 4;
  return 0;
}

bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// Whether the byte after `lead` is in the range the Unicode standard allows there (table 3-7):
// narrower than 80..BF after E0 (overlong), ED (surrogates), F0 (overlong) and F4 (> U+10FFFF).
bool second_byte_allowed(unsigned char lead, unsigned char second) {
  switch (lead) {
    case 0xE0:
      return second >= 0xA0 && second <= 0xBF;
    case 0xED:
      return second >= 0x80 && second <= 0x9F;
    case 0xF0:
      return second >= 0x90 && second <= 0xBF;
    case 0xF4:
      return second >= 0x80 && second <= 0x8F;
    default:
      return is_continuation(static_cast<char>(second));
  }
}

}  // namespace

std::size_t utf8_sequence_at(std::string_view text, std::size_t at) {
  if (at >= text.size()) return 0;
  const std::size_t length = sequence_length(static_cast<unsigned char>(text[at]));
  if (length == 0 || at + length > text.size()) return 0;
  if (length > 1 &&
      !second_byte_allowed(static_cast<unsigned char>(text[at]), static_cast<unsigned char>(text[at + 1])))
    return 0;
  for (std::size_t k = 2; k < length; ++k)
    if (!is_continuation(text[at + k])) return 0;
  return length;
}

std::size_t utf8_length(std::string_view text) {
  std::size_t count = 0;
  for (const char c : text)
    if (!is_continuation(c)) ++count;
  return count;
}

std::u32string utf8_code_points(std::string_view text) {
  // Payload bits of a lead byte, by sequence length (continuation bytes carry 6 bits each).
  static constexpr unsigned char kLeadMask[] = {0, 0x7F, 0x1F, 0x0F, 0x07};
  std::u32string out;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t length = utf8_sequence_at(text, at);
    if (length == 0) {
      out += U'\uFFFD';
      ++at;
      continue;
    }
    char32_t c = static_cast<unsigned char>(text[at]) & kLeadMask[length];
    for (std::size_t k = 1; k < length; ++k) c = (c << 6) | (static_cast<unsigned char>(text[at + k]) & 0x3F);
    out += c;
    at += length;
  }
  return out;
}

}  // namespace scree
