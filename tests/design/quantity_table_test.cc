// SPDX-License-Identifier: MIT
// The registry of design quantities (quantity_table.h): every row is
// distinct, named as QuantityName names it, and evaluable.
#include "railid/design/quantity_table.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "railid/design/quantities.h"
#include "railid/design/quantity_functions.h"

namespace railid {
namespace quantity_table_test {

QuantitySpec SpecOf(const QuantityInfo& info) {
  QuantitySpec q;
  q.name = info.name;
  q.kind = info.kind;
  q.mode_name = info.mode_name;
  return q;
}

TEST(QuantityTable, RowsAreDistinctAndNamedAsInMessages) {
  std::set<std::string> names;
  for (const QuantityInfo& info : QuantityTable()) {
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
    const QuantitySpec q = SpecOf(info);
    EXPECT_EQ(QuantityName(q), info.name);
    EXPECT_EQ(&QuantityInfoOf(q), &info);
    EXPECT_EQ(FindQuantity(info.name), &info);
    EXPECT_NE(EvaluationFunction(info.kind), nullptr) << info.name;
    EXPECT_NE(std::string(info.unit), "") << info.name;
    EXPECT_EQ(UsesSpectrum(q),
              info.evaluation == QuantityEvaluation::kSpectrum);
    EXPECT_EQ(info.kind == QuantityKind::kModalFrequency,
              std::string(info.mode_name) + "_hz" == info.name)
        << info.name;
  }
  EXPECT_EQ(FindQuantity("happiness"), nullptr);
}

TEST(QuantityTable, ListsTheQuantitiesInTheOrderMessagesGive) {
  // "expected one of ..." of the study loader (docs/study-format.md).
  std::string list;
  for (const QuantityInfo& info : QuantityTable())
    list += (list.empty() ? "" : ", ") + std::string(info.name);
  EXPECT_EQ(list,
            "min_damping_ratio, critical_speed, wheel_force_rms, "
            "wheel_force_max_rms, carbody_acceleration_rms, "
            "static_suspension_deflection, carbody_bounce_hz, "
            "carbody_pitch_hz, bogie_bounce_hz, bogie_pitch_hz, "
            "wheelset_bounce_hz");
}

TEST(QuantityTable, SpeedIndependentEvaluationsAreOnce) {
  EXPECT_TRUE(SpeedDependent(QuantityEvaluation::kSpectrum));
  EXPECT_TRUE(SpeedDependent(QuantityEvaluation::kForcedResponse));
  EXPECT_FALSE(SpeedDependent(QuantityEvaluation::kStatics));
  EXPECT_FALSE(SpeedDependent(QuantityEvaluation::kSpeedScan));
}

}  // namespace quantity_table_test
}  // namespace railid
