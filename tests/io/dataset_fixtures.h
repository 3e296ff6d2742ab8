// SPDX-License-Identifier: MIT
// Datasets built in code for the dataset-file and coverage tests: the
// Manchester coach at 50 m/s, 101 samples at 200 Hz from x0 = 5 m, so the
// wheels span [5 - 10.78, 5 + 25 + 10.78] = [-5.78, 40.78] m over the record.
#ifndef RAILID_TESTS_IO_DATASET_FIXTURES_H_
#define RAILID_TESTS_IO_DATASET_FIXTURES_H_

#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "railid/data/dataset.h"
#include "railid/io/dataset_json.h"
#include "railid/io/params_json.h"

namespace railid {
namespace testing {

inline const std::string kManchester =
    std::string(RAILID_SOURCE_DIR) +
    "/datasets/params/manchester_ballasted.json";

inline constexpr double kSampleRate = 200.0;  // [Hz]
inline constexpr std::size_t kSamples = 101;  // duration 0.5 s
inline constexpr double kX0 = 5.0;            // [m]

inline std::string Number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

// Manchester (v = 50 m/s, L = +-10.78, +-8.22 m): the wheels span
// [5 - 10.78, 5 + 25 + 10.78] = [-5.78, 40.78] m over the record.
inline Dataset MinimalDataset() {
  Dataset d;
  d.params = LoadParametersFile(kManchester);
  d.record.sample_rate = kSampleRate;
  d.record.x0 = kX0;
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t n = 0; n < kSamples; ++n) {
      const double t = static_cast<double>(n) / kSampleRate;
      d.record.contact_force[i].push_back(
          8.9e4 + 3e3 * std::sin(2.0 * M_PI * 17.0 * t + 0.3 * i));
    }
  }
  return d;
}

inline SampledProfile Profile(double x_start, double dx, std::size_t n) {
  SampledProfile profile{x_start, dx, {}};
  for (std::size_t j = 0; j < n; ++j) {
    profile.values.push_back(1e-3 * std::cos(0.7 * static_cast<double>(j)));
  }
  return profile;
}

inline Dataset FullDataset() {
  Dataset d = MinimalDataset();
  d.description = "synthetic: Manchester coach, \"harmonic\" profile";
  d.irregularity = Profile(-10.0, 0.25, 221);  // [-10, 45] m
  d.truth = {{"s", 9.4e7}, {"k", 53000.0}, {"sH", 2.22e9}};
  d.fit = FitSettings{{"sH", "s", "k"},
                      {{"s", {1e7, 1e9}}, {"sH", {1e8, 1e10}}},
                      std::array<double, 2>{2.0, 80.0}};
  d.generator = GeneratorInfo{"identify simulate",
                              "fe",
                              150.0,
                              11,
                              3,
                              12.5,
                              ContactMinimum{-2.2e4, 2, 5.11083984375}};
  return d;
}

// The dataset text of `d`, parsed back as a loader input.
inline nlohmann::json AsInput(const Dataset& d) {
  return nlohmann::json::parse(DatasetToJson(d).dump());
}

}  // namespace testing
}  // namespace railid

#endif  // RAILID_TESTS_IO_DATASET_FIXTURES_H_
