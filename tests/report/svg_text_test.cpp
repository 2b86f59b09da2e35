#include "report/svg_text.hpp"

#include <gtest/gtest.h>

namespace scree::svg {
namespace {

TEST(SvgText, EscapesMarkupCharacters) {
  EXPECT_EQ(escape_xml("a<b>&\"c\"'"), "a&lt;b&gt;&amp;&quot;c&quot;&apos;");
  EXPECT_EQ(escape_xml("Φ_L = 33 %"), "Φ_L = 33 %");  // UTF-8 passes through
}

TEST(SvgText, DropsWhatXmlForbids) {
  EXPECT_EQ(escape_xml(std::string("a\x01"
                                   "b\tc")),
            "ab\tc");
  EXPECT_EQ(escape_xml(std::string("x\xFFy")), "x?y");  // not UTF-8
  EXPECT_EQ(escape_xml(std::string("x\xCE")), "x?");    // truncated sequence
  // A UTF-16 surrogate in UTF-8 form (ill-formed; an XML parser refuses the document) and an
  // overlong '/' (found by fuzz/utf8_fuzz.cpp: utf8_sequence_at took both as characters).
  EXPECT_EQ(escape_xml(std::string("x\xED\xA0\x80y")), "x???y");
  EXPECT_EQ(escape_xml(std::string("\xE0\x80\xAF")), "???");
}

TEST(SvgText, FixedFormatting) {
  EXPECT_EQ(format_fixed(1.23456, 2), "1.23");
  EXPECT_EQ(format_fixed(-0.0001, 2), "0.00");
  EXPECT_EQ(format_fixed(-2.5, 1), "-2.5");
  EXPECT_EQ(format_label(-2.5, 1),
            "\xE2\x88\x92"
            "2.5");
  EXPECT_EQ(format_fixed(1e300 * 1e300, 2), "0");
}

TEST(SvgText, RichTextSubAndSuperscripts) {
  EXPECT_EQ(rich_text("E_{k} (J)", 12.0), "E<tspan dy=\"4\" font-size=\"9.0\">k</tspan><tspan dy=\"-4\"> (J)</tspan>");
  EXPECT_EQ(rich_text("10^{3}", 12.0), "10<tspan dy=\"-4\" font-size=\"9.0\">3</tspan>");
  EXPECT_EQ(rich_text("a_b {c}", 12.0), "a_b {c}");  // no markup
  EXPECT_EQ(plain_text("⟨E_{k}⟩"), "⟨E_k⟩");
  EXPECT_LT(estimate_text_width_px("E_{k}", 10.0), estimate_text_width_px("E_{k}xx", 10.0));
}

}  // namespace
}  // namespace scree::svg
