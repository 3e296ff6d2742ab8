// SPDX-License-Identifier: MIT
// A short synthetic record for identification tests: the Manchester coach on
// ballasted track with k_H = 5e4 N s/m (as the bundled datasets), German low
// profile plus rail roughness, exact engine.
#ifndef RAILID_TESTING_SYNTHETIC_DATASET_H_
#define RAILID_TESTING_SYNTHETIC_DATASET_H_

#include <cstdint>

#include "railid/io/params_json.h"
#include "railid/workflows/simulate.h"

namespace railid {
namespace testing {

inline Parameters<double> SyntheticTruth() {
  Parameters<double> p = LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json");
  p.contact.kH = 5e4;
  return p;
}

inline Dataset SyntheticDataset(double duration,
                                double noise_relative = 0.0,
                                uint64_t seed = 1) {
  IrregularitySpec spec;
  SpectrumComponent german;
  german.spectrum = IrregularitySpectrum::kGermanLow;
  spec.components.push_back(german);
  SpectrumComponent rough;
  rough.spectrum = IrregularitySpectrum::kRailRoughness;
  rough.harmonics = 20000;
  spec.components.push_back(rough);
  SimulateOptions o;
  o.duration = duration;
  o.noise_relative = noise_relative;
  o.noise_seed = seed;
  return Simulate(SyntheticTruth(), "P.json", spec, "", o).dataset;
}

}  // namespace testing
}  // namespace railid

#endif  // RAILID_TESTING_SYNTHETIC_DATASET_H_
