// SPDX-License-Identifier: MIT
// A force record with what is known about it: the parameters it was measured
// (or made) with, the rail irregularity under the wheels, the known truth of
// a synthetic record, fit settings and how it was generated. The file form is
// io/dataset_json.h (railid-dataset/1, docs/dataset-format.md).
#ifndef RAILID_DATA_DATASET_H_
#define RAILID_DATA_DATASET_H_

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "railid/irregularity/irregularity.h"
#include "railid/params/parameters.h"

namespace railid {

/// The measured (or synthesised) wheel-rail forces.
struct ForceRecord {
  double sample_rate = 0.0;  ///< [Hz], > 0
  double x0 = 0.0;  ///< carbody-centre position at the first sample [m]
  /// Total contact force of wheels 1..4 (wheel 1 leading), compression
  /// positive, equal lengths >= 2 [N].
  std::array<std::vector<double>, 4> contact_force;

  std::size_t size() const { return contact_force[0].size(); }
  /// Duration covered by the samples, (n - 1) / sample_rate [s].
  double duration() const;
};

/// The optional "fit" block: which parameters to free, their bounds and the
/// frequency band of the residual.
struct FitSettings {
  std::vector<std::string> free;  ///< paper names (ParameterTable)
  /// Per-parameter [lower, upper] in the parameter's SI unit, lower < upper.
  std::vector<std::pair<std::string, std::array<double, 2>>> bounds;
  std::optional<std::array<double, 2>> band_hz;  ///< [f_lo, f_hi], 0 <= lo < hi
};

/// Where the contact force of a record is smallest.
struct ContactMinimum {
  double force = 0.0;  ///< [N], compression positive
  int wheel = 1;       ///< 1..4 (1 leading)
  double t = 0.0;      ///< time of the sample, n / sample_rate [s]
};

/// The smallest sample over the four wheels (the first one on ties).
/// Negative: the wheel pulls on the rail, which the linear contact spring
/// allows and a real contact does not (it lifts off).
ContactMinimum SmallestContactForce(
    const std::array<std::vector<double>, 4>& contact_force,
    double sample_rate);

/// The optional "generator" block of a synthetic dataset: what made it,
/// with every seed, so that anyone can make the same record again.
struct GeneratorInfo {
  std::string program;       ///< "identify simulate"
  std::string engine;        ///< "exact" or "fe"
  double noise_sigma = 0.0;  ///< standard deviation of the added noise [N]
  uint64_t noise_seed = 0;   ///< seed of the noise
  /// Seed of a generated irregularity (absent for a sampled profile).
  std::optional<uint64_t> irregularity_seed;
  /// Metres of lead-in before a sampled profile taken as r = 0 (absent:
  /// none).
  std::optional<double> zero_filled_m;
  /// The noise-free record's smallest contact force where it is tensile
  /// (absent: compressive throughout).
  std::optional<ContactMinimum> tensile_contact;
};

struct Dataset {
  std::string file;         ///< where it was loaded from ("" if built)
  std::string description;  ///< free text
  Parameters<double> params;
  ForceRecord record;
  std::optional<SampledProfile> irregularity;
  /// Known true values of parameters (synthetic data), by paper name.
  std::vector<std::pair<std::string, double>> truth;
  std::optional<FitSettings> fit;
  std::optional<GeneratorInfo> generator;
};

/// Throws InputError (dataset.file, "/irregularity", ...) unless the
/// irregularity covers every wheel position x0 + v t + L_i for t in
/// [-lead_in, duration] [s], naming the shortfall in metres at either end.
/// The end is the leading wheel at the last sample: the forces are causal,
/// and record synthesis holds the input past what is covered
/// (SynthesisOptions::coverage_end in response/record.h). Throws too when
/// there is no irregularity, saying that `purpose` ("record synthesis", "the
/// frequency-response fit") needs one.
void RequireIrregularityCoverage(const Dataset& dataset,
                                 double lead_in,
                                 const std::string& purpose);

/// One line for people about what the dataset allows: "" when it is
/// complete, otherwise what is missing and what can still be done ("no
/// irregularity: the record can be plotted ..."). For the CLI's stderr.
std::string DescribeDatasetCapabilities(const Dataset& dataset);

}  // namespace railid

#endif  // RAILID_DATA_DATASET_H_
