// Strict number parsing: the whole text is one number, independent of the locale, and what fmt
// writes reads back exactly.
#include "rpb/worlds/parse.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace rpb {
namespace {

TEST(ParseNumber, AcceptsExactlyOneDecimalNumber) {
  EXPECT_EQ(parse_number("0.5"), 0.5);
  EXPECT_EQ(parse_number("-3"), -3.0);
  EXPECT_EQ(parse_number("+2"), 2.0);
  EXPECT_EQ(parse_number("1e-3"), 1e-3);
  EXPECT_TRUE(std::isinf(*parse_number("inf")));
  EXPECT_TRUE(std::isnan(*parse_number("nan")));
  for (const char* bad :
       {"", " 0.5", "0.5 ", "0.5x", "0x10", "++1", "+-1", "--1", "1,5", "1e999", "-", "+", "."})
    EXPECT_FALSE(parse_number(bad).has_value()) << "'" << bad << "'";
}

TEST(ParseNumber, WhatFmtWritesReadsBackExactly) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 1e300, 0.66, std::numeric_limits<double>::denorm_min(),
                   std::numeric_limits<double>::max(), -0.0})
    EXPECT_EQ(*parse_number(fmt::format("{}", v)), v) << fmt::format("{}", v);
}

TEST(ParseCount, AcceptsDigitsUpToTheLargest64BitValue) {
  EXPECT_EQ(parse_count("0"), 0u);
  EXPECT_EQ(parse_count("007"), 7u);
  EXPECT_EQ(parse_count("18446744073709551615"), std::numeric_limits<std::uint64_t>::max());
  for (const char* bad : {"", "18446744073709551616", "-1", "+1", " 1", "1 ", "1.0", "1e3"})
    EXPECT_FALSE(parse_count(bad).has_value()) << "'" << bad << "'";
}

}  // namespace
}  // namespace rpb
