#pragma once
// UTF-8 as the programs meet it in names and labels: counting code points (table columns, text
// width estimates), finding where a well-formed sequence ends (escaping text for XML) and
// decoding to code points (checking a font's coverage).
#include <cstddef>
#include <string>
#include <string_view>

namespace scree {

// Bytes of the well-formed sequence that starts at text[at]: 1 to 4, or 0 when the byte there
// cannot start one, its continuation bytes are missing (truncated or invalid text), or it would
// encode an overlong form, a UTF-16 surrogate or a code point beyond U+10FFFF (Unicode table 3-7).
std::size_t utf8_sequence_at(std::string_view text, std::size_t at);

// Number of code points: every byte that is not a continuation byte counts once.
std::size_t utf8_length(std::string_view text);

// The code points of `text`; each byte that starts no well-formed sequence gives U+FFFD.
std::u32string utf8_code_points(std::string_view text);

}  // namespace scree
