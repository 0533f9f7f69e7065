// The report's numbers read the way a person expects.

#include "report/format.h"

#include <gtest/gtest.h>

namespace adam::report {
namespace {

TEST(Format, Durations) {
  EXPECT_EQ(format_duration(0.117), "0.12 s");
  EXPECT_EQ(format_duration(11.74), "11.7 s");
  EXPECT_EQ(format_duration(192.2), "3 min 12 s");
  EXPECT_EQ(format_duration(7500.0), "2 h 05 min");
  EXPECT_EQ(format_duration(-1.0), "0.00 s");
}

TEST(Format, CountsGroupThousands) {
  EXPECT_EQ(format_count(987), "987");
  EXPECT_EQ(format_count(2440), "2\u202f440");
  EXPECT_EQ(format_count(1234567), "1\u202f234\u202f567");
  EXPECT_EQ(format_count(-1000), "-1\u202f000");
}

TEST(Format, Measures) { EXPECT_EQ(format_measure(0.24798, 3, "m"), "0.248 m"); }

TEST(Format, UtcTimes) {
  EXPECT_EQ(format_utc("2026-12-12T10:20:25Z"), "2026-12-12 10:20:25 UTC");
  EXPECT_EQ(format_utc("yesterday"), "yesterday");
  EXPECT_EQ(format_utc(""), "");
}

}  // namespace
}  // namespace adam::report
