#include "common/text.h"

#include <gtest/gtest.h>

namespace hexbench {
namespace {

TEST(Text, FormatNumberKeepsSignificantDigitsAndNonFiniteValues) {
  EXPECT_EQ(formatNumber(0.55), "0.55");
  EXPECT_EQ(formatNumber(3.15e8), "3.15e+08");
  EXPECT_EQ(formatNumber(139.7049, 4), "139.7");
  EXPECT_EQ(formatQuantity(0.55, 1e-3, "mm"), "550 mm");
}

TEST(Text, InvalidUtf8IsFoundByTheRulesOfRfc3629) {
  EXPECT_EQ(firstInvalidUtf8("plain"), std::string::npos);
  EXPECT_EQ(firstInvalidUtf8("r\xc3\xa9sum\xc3\xa9 \xe2\x82\xac \xf0\x9f\x94\xad"), std::string::npos);
  EXPECT_EQ(firstInvalidUtf8("ab\xff"), 2u);
  EXPECT_EQ(firstInvalidUtf8("a\xc0\xaf"), 1u);          // overlong '/'
  EXPECT_EQ(firstInvalidUtf8("a\xed\xa0\x80"), 1u);      // a UTF-16 surrogate
  EXPECT_EQ(firstInvalidUtf8("a\xf4\x90\x80\x80"), 1u);  // above U+10FFFF
  EXPECT_EQ(firstInvalidUtf8("a\xe2\x82"), 1u);          // cut short
}

TEST(Text, Utf8EscapedWritesEachBadByteAsHexAndKeepsTheRest) {
  EXPECT_EQ(utf8Escaped("r\xc3\xa9sultat-\xff\xfe-\xe2\x82"), "r\xc3\xa9sultat-\\xFF\\xFE-\\xE2\\x82");
  EXPECT_EQ(utf8Escaped("\xed\xa0\x80"), "\\xED\\xA0\\x80");
  EXPECT_EQ(utf8Escaped("\xf0\x9f\x94\xad"), "\xf0\x9f\x94\xad");
}

// What reaches a terminal: no escape sequence, no carriage return that overwrites a line, no C1
// control (CSI is U+009B), no byte that is not UTF-8; line feeds and tabs only when asked.
TEST(Text, TerminalEscapedShowsEveryControlCharacter) {
  EXPECT_EQ(terminalEscaped("name\x1b[31mred\x1b]0;title\x07"), "name\\e[31mred\\e]0;title\\x07");
  EXPECT_EQ(terminalEscaped("a\rb\nc\td\x7f"), "a\\rb\\nc\\td\\x7F");
  EXPECT_EQ(terminalEscaped("a\rb\nc\td", true), "a\\rb\nc\td");
  EXPECT_EQ(terminalEscaped("csi\xc2\x9b" "31m nbsp\xc2\xa0 \xff"), "csi\\xC2\\x9B31m nbsp\xc2\xa0 \\xFF");
  EXPECT_EQ(terminalEscaped("r\xc3\xa9sultat \xf0\x9f\x94\xad"), "r\xc3\xa9sultat \xf0\x9f\x94\xad");
  EXPECT_EQ(terminalEscaped("a\\nb"), "a\\\\nb");  // a backslash is told from an escape
}

}  // namespace
}  // namespace hexbench
