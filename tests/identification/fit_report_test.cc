// SPDX-License-Identifier: MIT
// FitSummary::BriefReport, the fit's text on stderr: a parameter that is
// not identifiable says so and why, and never prints "nan" for its
// standard error beside an interval.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "railid/identification/fit.h"

namespace railid {
namespace fit_report_test {

using ::testing::HasSubstr;
using ::testing::Not;

FitSummary TwoParameters() {
  FitSummary s;
  FreeParameter sH;
  sH.name = "sH";
  sH.unit = "N/m";
  FreeParameter kH;
  kH.name = "kH";
  kH.unit = "N s/m";
  s.free = {sH, kH};
  s.estimate = {2.2e9, 5e4};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // What Intervals() gives: a finite interval from the covariance, the
  // standard error NaN where the parameter is not identifiable.
  s.uncertainty.std_error = {1e6, nan};
  s.uncertainty.ci95 = {{{2.198e9, 2.202e9}}, {{1.2e4, 2.1e5}}};
  s.uncertainty.identifiable = {true, false};
  s.uncertainty.identifiability_notes = {"",
                                         "standard error 73 % of the "
                                         "estimate"};
  return s;
}

TEST(FitBriefReport, NotIdentifiableSaysWhyWithoutNan) {
  const std::string report = TwoParameters().BriefReport();
  EXPECT_THAT(report, Not(HasSubstr("nan")));
  EXPECT_THAT(report,
              HasSubstr("sH     2.200000e+09 N/m  +- 1.000e+06  95% "
                        "[2.198000e+09, 2.202000e+09]\n"));
  EXPECT_THAT(report,
              HasSubstr("kH     5.000000e+04 N s/m  NOT IDENTIFIABLE from this "
                        "record (standard error 73 % of the estimate); 95% "
                        "[1.200000e+04, 2.100000e+05]\n"));
}

TEST(FitBriefReport, NoCovarianceNoInterval) {
  FitSummary s = TwoParameters();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.uncertainty.ci95[1] = {nan, nan};
  s.uncertainty.identifiability_notes[1] = "no covariance";
  const std::string report = s.BriefReport();
  EXPECT_THAT(report, Not(HasSubstr("nan")));
  EXPECT_THAT(report,
              HasSubstr("kH     5.000000e+04 N s/m  NOT IDENTIFIABLE "
                        "from this record (no covariance)\n"));
}

}  // namespace fit_report_test
}  // namespace railid
