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

}  // namespace
}  // namespace hexbench
