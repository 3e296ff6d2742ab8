// SPDX-License-Identifier: MIT
// "Did you mean": SuggestName over the paper's parameter names and the
// subcommands (core/names.h), ParameterNameHint (params/parameters.h).
#include "railid/core/names.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "railid/params/parameters.h"

namespace railid {
namespace names_test {

std::vector<std::string> PaperNames() {
  std::vector<std::string> names;
  for (const ParameterInfo& info : ParameterTable()) names.push_back(info.name);
  return names;
}

TEST(SuggestName, ATypoGivesTheClosestName) {
  EXPECT_EQ(SuggestName("kh", PaperNames()), "kH");
  EXPECT_EQ(SuggestName("Thtea2", PaperNames()), "Theta2");
  const std::vector<std::string> commands = {"static",
                                             "modes",
                                             "stability",
                                             "free",
                                             "frf",
                                             "simulate",
                                             "fit",
                                             "batch",
                                             "profile",
                                             "import",
                                             "tune",
                                             "sweep"};
  EXPECT_EQ(SuggestName("fitt", commands), "fit");
  EXPECT_EQ(SuggestName("simulte", commands), "simulate");
  EXPECT_EQ(SuggestName("xyzzy", commands), "");
}

TEST(SuggestName, TwoNamesRunTogetherGiveBoth) {
  // EI and rhoA are the products the paper writes; the parameters are the
  // factors.
  EXPECT_EQ(SuggestName("EI", PaperNames()), "E and I");
  EXPECT_EQ(SuggestName("rhoA", PaperNames()), "rho and A");
}

TEST(SuggestName, TiedNearMissesAreListed) {
  // "m5": m1..m4 are one substitution away, and so are M1..M3 (case is
  // ignored), s5 and k5: too many to list.
  EXPECT_EQ(SuggestName("m5", PaperNames()), "");
  EXPECT_EQ(SuggestName("xH", {"sH", "kH"}), "sH or kH");
  EXPECT_EQ(SuggestName("q1", {"a1", "h1", "k1"}), "a1, h1 or k1");
}

TEST(ParameterNameHint, IsASentenceOrNothing) {
  EXPECT_EQ(ParameterNameHint("EI"), " (did you mean E and I?)");
  EXPECT_EQ(ParameterNameHint("dx_irregularty", {"dx_irregularity"}),
            " (did you mean dx_irregularity?)");
  EXPECT_EQ(ParameterNameHint("stiffness"), "");
}

}  // namespace names_test
}  // namespace railid
