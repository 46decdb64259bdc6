#include "formats/number_text.hpp"

#include <gtest/gtest.h>

namespace handgrid::formats {
namespace {

TEST(FormatsNumberText, IntegersMustFillTheWholeField) {
  EXPECT_EQ(parse_integer("16666"), 16666);
  EXPECT_EQ(parse_integer("-3"), -3);
  EXPECT_FALSE(parse_integer(""));
  EXPECT_FALSE(parse_integer("12x"));
  EXPECT_FALSE(parse_integer("1.0"));
  EXPECT_FALSE(parse_integer(" 12"));
  EXPECT_FALSE(parse_integer("99999999999999999999"));
}

TEST(FormatsNumberText, NumbersMustBeFinite) {
  EXPECT_EQ(parse_finite_number("0.25"), 0.25);
  EXPECT_EQ(parse_finite_number("-1e-3"), -0.001);
  EXPECT_FALSE(parse_finite_number("1.5x"));
  EXPECT_FALSE(parse_finite_number("nan"));
  EXPECT_FALSE(parse_finite_number("inf"));
  EXPECT_FALSE(parse_finite_number("-inf"));
  EXPECT_FALSE(parse_finite_number("1e999"));
  EXPECT_FALSE(parse_finite_number(""));
}

TEST(FormatsNumberText, FixedOutputHasNoNegativeZero) {
  EXPECT_EQ(format_fixed(0.1234564, 6), "0.123456");
  EXPECT_EQ(format_fixed(-1.5, 6), "-1.500000");
  EXPECT_EQ(format_fixed(-1e-9, 6), "0.000000");
}

TEST(FormatsNumberText, ShortestOutputReadsBackExactly) {
  EXPECT_EQ(format_shortest(0.3), "0.3");
  EXPECT_EQ(format_shortest(-0.1), "-0.1");
  const double awkward = 0.1 + 0.2;
  EXPECT_EQ(parse_finite_number(format_shortest(awkward)), awkward);
}

}  // namespace
}  // namespace handgrid::formats
