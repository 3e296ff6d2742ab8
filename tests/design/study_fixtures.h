// SPDX-License-Identifier: MIT
// Small studies shared by the design tests (built in code, not loaded, so
// that the library tests do not depend on the loader).
#ifndef RAILID_TESTS_DESIGN_STUDY_FIXTURES_H_
#define RAILID_TESTS_DESIGN_STUDY_FIXTURES_H_

#include <string>

#include "railid/design/study.h"
#include "railid/io/params_json.h"

namespace railid {
namespace testing {

/// Maximise the least damping ratio of the carbody modes (0-3 Hz) at 50 m/s
/// over the secondary damping k5 = k6 (log scale) and stiffness s5 = s6 of
/// the Manchester coach on ballasted track.
inline Study SecondaryDampingStudy() {
  Study s;
  s.file = "secondary_damping (test fixture)";
  s.params = LoadParametersFile(RAILID_SOURCE_DIR
                                "/datasets/params/manchester_ballasted.json");
  DesignVariable k;
  k.name = "secondary_k";
  k.parameters = {ParameterIndex("k5"), ParameterIndex("k6")};
  // Log scale: the optimum damping of the carbody modes (the secondary
  // damper between the carbody and the primary springs is a Zener element:
  // too little damps nothing, too much locks it) is interior in k5, near
  // 2.3e5 N s/m; the best secondary stiffness is the softest. Softer
  // secondaries than 1.5e6 N/m overdamp the carbody modes over a range of
  // k5 (damping ratio 1 on a plateau, no unique optimum).
  k.bounds = {5e4, 1.5e6};
  k.log_scale = true;
  k.start = 1e5;
  k.unit = "N s/m";
  DesignVariable st;
  st.name = "secondary_s";
  st.parameters = {ParameterIndex("s5"), ParameterIndex("s6")};
  st.bounds = {1.5e6, 4e6};
  st.start = 2e6;
  st.unit = "N/m";
  s.variables = {k, st};
  QuantitySpec q;
  q.kind = QuantityKind::kMinDampingRatio;
  q.band_hz = {0.0, 3.0};
  s.objective.maximize = true;
  s.objective.terms = {{q, 1.0}};
  s.speeds = {50.0};
  s.algorithm.name = "GN_DIRECT_L";
  s.algorithm.max_evaluations = 300;
  s.algorithm.refine = "LN_BOBYQA";
  s.algorithm.refine_evaluations = 100;
  return s;
}

}  // namespace testing
}  // namespace railid

#endif  // RAILID_TESTS_DESIGN_STUDY_FIXTURES_H_
