#include "core/numbers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/rng.h"

namespace adam::core {
namespace {

TEST(Numbers, ShortestForms) {
  EXPECT_EQ(format_double(1.0), "1");
  EXPECT_EQ(format_double(-30.0), "-30");
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(-0.0), "-0");
  EXPECT_EQ(format_double(35.5), "35.5");
  EXPECT_EQ(format_double(0.0005), "0.0005");
  EXPECT_EQ(format_double(1e-7), "1e-07");
  EXPECT_EQ(format_double(1e300), "1e+300");
}

TEST(Numbers, RandomDoublesRoundTripBitForBit) {
  Rng r(5);
  for (int i = 0; i < 100000; ++i) {
    double v;
    const std::uint64_t bits = r.next_u64();
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    const auto back = parse_double(format_double(v));
    ASSERT_TRUE(back.has_value()) << format_double(v);
    ASSERT_EQ(std::memcmp(&v, &*back, sizeof v), 0) << format_double(v);
  }
}

TEST(Numbers, ParseAcceptsTheGrammarsForms) {
  EXPECT_EQ(parse_double("+1.5"), 1.5);
  EXPECT_EQ(parse_double("-2e3"), -2000.0);
  EXPECT_EQ(parse_double("1E-2"), 0.01);
}

TEST(Numbers, ParseRejectsNonNumbers) {
  EXPECT_FALSE(parse_double(""));
  EXPECT_FALSE(parse_double("abc"));
  EXPECT_FALSE(parse_double("1.5x"));
  EXPECT_FALSE(parse_double("+-1"));
  EXPECT_FALSE(parse_double("1e999"));
  EXPECT_FALSE(parse_double("inf"));
  EXPECT_FALSE(parse_double("nan"));
}

TEST(Numbers, Fixed) { EXPECT_EQ(format_fixed(0.25449, 3), "0.254"); }

}  // namespace
}  // namespace adam::core
