// UTF-8 decoding (core/utf8.hpp) on any bytes, against a reference decoder written from the
// Unicode standard's table of well-formed byte sequences (Unicode 15, table 3-7). Invariants: the
// sequence lengths agree with the reference at every position; utf8_code_points gives one code
// point per well-formed sequence and U+FFFD per other byte, as the reference does; utf8_length
// counts the bytes that are not continuation bytes.
#include <string>

#include "core/utf8.hpp"
#include "fuzz_check.hpp"
#include "targets.hpp"

namespace scree::fuzz {

namespace {

// Length of the well-formed sequence at text[at] (1..4), 0 if none; its code point in `cp`.
std::size_t reference_sequence(std::string_view text, std::size_t at, char32_t& cp) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[at + k]); };
  const unsigned char b0 = byte(0);
  const std::size_t left = text.size() - at;
  const auto in = [](unsigned char b, unsigned lo, unsigned hi) { return b >= lo && b <= hi; };
  if (b0 <= 0x7F) {
    cp = b0;
    return 1;
  }
  if (in(b0, 0xC2, 0xDF)) {
    if (left < 2 || !in(byte(1), 0x80, 0xBF)) return 0;
    cp = (char32_t{b0} & 0x1F) << 6 | (byte(1) & 0x3F);
    return 2;
  }
  if (in(b0, 0xE0, 0xEF)) {
    const unsigned lo = b0 == 0xE0 ? 0xA0 : 0x80, hi = b0 == 0xED ? 0x9F : 0xBF;
    if (left < 3 || !in(byte(1), lo, hi) || !in(byte(2), 0x80, 0xBF)) return 0;
    cp = (char32_t{b0} & 0x0F) << 12 | char32_t(byte(1) & 0x3F) << 6 | (byte(2) & 0x3F);
    return 3;
  }
  if (in(b0, 0xF0, 0xF4)) {
    const unsigned lo = b0 == 0xF0 ? 0x90 : 0x80, hi = b0 == 0xF4 ? 0x8F : 0xBF;
    if (left < 4 || !in(byte(1), lo, hi) || !in(byte(2), 0x80, 0xBF) || !in(byte(3), 0x80, 0xBF)) return 0;
    cp =
        (char32_t{b0} & 0x07) << 18 | char32_t(byte(1) & 0x3F) << 12 | char32_t(byte(2) & 0x3F) << 6 | (byte(3) & 0x3F);
    return 4;
  }
  return 0;
}

}  // namespace

int utf8(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = as_text(data, size);
  std::u32string expected;
  std::size_t non_continuation = 0;
  for (std::size_t at = 0; at < text.size(); ++at) {
    char32_t cp = 0;
    const std::size_t n = reference_sequence(text, at, cp);
    check(utf8_sequence_at(text, at) == n, "utf8_sequence_at disagrees with the reference at byte " +
                                               std::to_string(at) + " (reference " + std::to_string(n) + ", got " +
                                               std::to_string(utf8_sequence_at(text, at)) + ")");
    if ((static_cast<unsigned char>(text[at]) & 0xC0) != 0x80) ++non_continuation;
  }
  for (std::size_t at = 0; at < text.size();) {
    char32_t cp = 0;
    const std::size_t n = reference_sequence(text, at, cp);
    expected.push_back(n == 0 ? U'\uFFFD' : cp);
    at += n == 0 ? 1 : n;
  }
  check(utf8_code_points(text) == expected, "utf8_code_points disagrees with the reference decoder");
  check(utf8_length(text) == non_continuation, "utf8_length is not the number of non-continuation bytes");
  return 0;
}

}  // namespace scree::fuzz
