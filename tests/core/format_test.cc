// SPDX-License-Identifier: MIT
// Numbers to and from text (core/format.h, core/parse.h) and the constants
// (core/constants.h): the forms every message and CSV reader relies on.
#include "railid/core/format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "railid/core/constants.h"
#include "railid/core/parse.h"

namespace railid {
namespace format_test {

TEST(FormatNumber, IsPercentGWithTheGivenDigits) {
  EXPECT_EQ(FormatNumber(9.4e7), "9.4e+07");
  EXPECT_EQ(FormatNumber(1024.0), "1024");
  EXPECT_EQ(FormatNumber(0.1, 17), "0.10000000000000001");
  EXPECT_EQ(FormatNumber(1.0 / 3.0, 9), "0.333333333");
  EXPECT_EQ(FormatMetres(-2.5), "-2.5 m");
  EXPECT_EQ(FormatMetres(1234.56789012, 10), "1234.56789 m");
}

TEST(FormatNumber, MatchesAnOstreamWithThatPrecision) {
  for (const double x : {0.0, -0.0, 1e-300, 123456.789, 6.02214076e23,
                         std::numeric_limits<double>::infinity()}) {
    for (const int digits : {3, 6, 10, 17}) {
      std::ostringstream s;
      s.precision(digits);
      s << x;
      EXPECT_EQ(FormatNumber(x, digits), s.str()) << x << " " << digits;
    }
  }
}

TEST(ParseDouble, TakesTheWholeFieldOrNothing) {
  double x = 0.0;
  bool out_of_range = true;
  EXPECT_TRUE(ParseDouble("+1.5e3", &x, &out_of_range));
  EXPECT_EQ(x, 1500.0);
  EXPECT_FALSE(out_of_range);
  EXPECT_TRUE(ParseDouble("-0.25", &x, &out_of_range));
  EXPECT_EQ(x, -0.25);
  EXPECT_TRUE(ParseDouble("inf", &x, &out_of_range));
  EXPECT_TRUE(std::isinf(x));
  for (const char* bad : {"", "+", "5 m", " 5", "1,5", "--1", "0x"}) {
    EXPECT_FALSE(ParseDouble(bad, &x, &out_of_range)) << bad;
    EXPECT_FALSE(out_of_range) << bad;
  }
  EXPECT_FALSE(ParseDouble("1e999", &x, &out_of_range));
  EXPECT_TRUE(out_of_range);
}

TEST(Constants, ArePiAndItsDouble) {
  EXPECT_EQ(kPi, std::acos(-1.0));
  EXPECT_EQ(kTwoPi, 2.0 * kPi);
  EXPECT_EQ(FormatNumber(kTwoPi, 17), "6.2831853071795862");
}

}  // namespace format_test
}  // namespace railid
