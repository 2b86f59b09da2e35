#include "core/utf8.hpp"

#include <gtest/gtest.h>

#include <string>

namespace scree {
namespace {

TEST(Utf8, CountsCodePoints) {
  EXPECT_EQ(utf8_length(""), 0u);
  EXPECT_EQ(utf8_length("large"), 5u);
  EXPECT_EQ(utf8_length("Φ_L"), 3u);               // Φ is two bytes
  EXPECT_EQ(utf8_length("⟨E_k⟩ µ"), 7u);           // ⟨ ⟩ are three bytes each
  EXPECT_EQ(utf8_length("\xF0\x9F\x98\x80"), 1u);  // one four-byte emoji
}

TEST(Utf8, SequenceLengthsOfWellFormedText) {
  const std::string text = "aΦ⟨\xF0\x9F\x98\x80";
  EXPECT_EQ(utf8_sequence_at(text, 0), 1u);
  EXPECT_EQ(utf8_sequence_at(text, 1), 2u);
  EXPECT_EQ(utf8_sequence_at(text, 3), 3u);
  EXPECT_EQ(utf8_sequence_at(text, 6), 4u);
  EXPECT_EQ(utf8_sequence_at(text, 10), 0u);  // past the end
}

TEST(Utf8, MalformedSequencesAreZero) {
  EXPECT_EQ(utf8_sequence_at("\xFF", 0), 0u);              // never a lead byte
  EXPECT_EQ(utf8_sequence_at("\xC0\xAF", 0), 0u);          // overlong lead
  EXPECT_EQ(utf8_sequence_at("\x80", 0), 0u);              // a lone continuation byte
  EXPECT_EQ(utf8_sequence_at("\xCE", 0), 0u);              // truncated at the end
  EXPECT_EQ(utf8_sequence_at("\xE2\x88x", 0), 0u);         // a continuation byte missing
  EXPECT_EQ(utf8_sequence_at("\xF5\x80\x80\x80", 0), 0u);  // beyond U+10FFFF
}

// Found by the UTF-8 fuzz target (fuzz/utf8_fuzz.cpp): lead and continuation bytes of the
// right kinds that the Unicode standard still rules out (table 3-7) were taken as one character.
TEST(Utf8, OverlongFormsSurrogatesAndBeyondU10FFFFAreZero) {
  EXPECT_EQ(utf8_sequence_at("\xE0\x80\xAF", 0), 0u);      // overlong '/' in three bytes
  EXPECT_EQ(utf8_sequence_at("\xF0\x80\x80\xAF", 0), 0u);  // overlong '/' in four bytes
  EXPECT_EQ(utf8_sequence_at("\xED\xA0\x80", 0), 0u);      // U+D800, a UTF-16 surrogate
  EXPECT_EQ(utf8_sequence_at("\xED\xBF\xBF", 0), 0u);      // U+DFFF
  EXPECT_EQ(utf8_sequence_at("\xF4\x90\x80\x80", 0), 0u);  // U+110000
  // Their neighbours are well-formed.
  EXPECT_EQ(utf8_sequence_at("\xE0\xA0\x80", 0), 3u);      // U+0800
  EXPECT_EQ(utf8_sequence_at("\xED\x9F\xBF", 0), 3u);      // U+D7FF
  EXPECT_EQ(utf8_sequence_at("\xEE\x80\x80", 0), 3u);      // U+E000
  EXPECT_EQ(utf8_sequence_at("\xF0\x90\x80\x80", 0), 4u);  // U+10000
  EXPECT_EQ(utf8_sequence_at("\xF4\x8F\xBF\xBF", 0), 4u);  // U+10FFFF
  EXPECT_EQ(utf8_code_points("\xED\xA0\x80"), std::u32string(3, U'\uFFFD'));
}

TEST(Utf8, DecodesCodePoints) {
  EXPECT_EQ(utf8_code_points("aΦ⟨\xF0\x9F\x98\x80"), std::u32string({U'a', U'\u03A6', U'\u27E8', U'\U0001F600'}));
  EXPECT_EQ(utf8_code_points("µ"), std::u32string(1, U'\u00B5'));
  EXPECT_EQ(utf8_code_points("x\xFFy\xCE"), std::u32string({U'x', U'\uFFFD', U'y', U'\uFFFD'}));
  EXPECT_TRUE(utf8_code_points("").empty());
}

}  // namespace
}  // namespace scree
