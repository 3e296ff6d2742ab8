// SPDX-License-Identifier: MIT
// Measured data in CSV for `identify import` (docs/dataset-format.md):
//
//   forces:       [t [s],] F1, F2, F3, F4 [N]     (wheel 1 leading,
//                                                   compression positive)
//   irregularity: x [m], r [m]                     (uniform grid, down +)
//
// Comma-separated; an optional header row (the first content line when none
// of its fields is a number); '#' starts a comment (whole lines or the rest
// of a line); blank lines, surrounding spaces, CRLF line ends and a UTF-8
// byte-order mark are ignored. The force file has a leading time column when
// it has 5 columns (a header then usually names it "t" or "time"); a 4-column
// header whose first name is "t" or "time" is an error (only three force
// columns). Every problem is an InputError naming the file, "line L, column
// C" (or "line L" for a wrong number of columns), the offending text and
// what was expected with its unit.
#ifndef RAILID_IO_CSV_IMPORT_H_
#define RAILID_IO_CSV_IMPORT_H_

#include <cstddef>
#include <string>

#include "railid/io/dataset_json.h"
#include "railid/irregularity/irregularity.h"

namespace railid {

/// Relative tolerance on the spacing of an irregularity grid: every step
/// x_j - x_{j-1} equals the first one to this fraction (plus a few units in
/// the last place of the positions, their own rounding).
inline constexpr double kCsvGridTolerance = 1e-9;

/// A time column must give t_n = t_0 + n / sample_rate to this fraction of a
/// sample period (so times printed to a few digits pass, a wrong rate not).
inline constexpr double kCsvTimeTolerance = 0.01;

/// A force CSV read into a record.
struct ForceCsv {
  ForceRecord record;         ///< sample_rate and x0 as given, 4 channels [N]
  bool has_time = false;      ///< the file had a time column
  double t_first = 0.0;       ///< its first value [s] (0 without one)
  std::size_t data_rows = 0;  ///< samples per channel
};

/// Parses the force CSV `text` (`file` labels the errors). `sample_rate`
/// [Hz] must be positive and finite (else InputError at "sample_rate"), `x0`
/// [m] finite (else at "x0"); the carbody centre is at x0 at the first
/// sample. A time column is checked against the sample rate
/// (kCsvTimeTolerance) and otherwise dropped: sample n is at t = n /
/// sample_rate (its origin is the first row). At least 2 data rows. A time
/// that does not fit names the rate as `sample_rate_name` ("expected uniform
/// sampling at sample_rate 100 Hz"; the command line passes its flag).
ForceCsv ParseForceCsv(const std::string& text,
                       const std::string& file,
                       double sample_rate,
                       double x0,
                       const std::string& sample_rate_name = "sample_rate");

/// ParseForceCsv of the file at `path` (unreadable file: InputError).
ForceCsv LoadForceCsv(const std::string& path,
                      double sample_rate,
                      double x0,
                      const std::string& sample_rate_name = "sample_rate");

/// Parses the irregularity CSV `text`: two columns x [m], r [m], at least 2
/// rows, x increasing on a uniform grid (kCsvGridTolerance; otherwise an
/// error naming the line whose step differs). The profile starts at the
/// first x; dx is the mean step (x_last - x_first) / (n - 1), written with
/// the fewest significant digits that keep it within 1e-12 of itself
/// (relative), so a grid printed from dx = 0.005 gives back 0.005 exactly.
SampledProfile ParseProfileGridCsv(const std::string& text,
                                   const std::string& file);

/// ParseProfileGridCsv of the file at `path`.
SampledProfile LoadProfileGridCsv(const std::string& path);

}  // namespace railid

#endif  // RAILID_IO_CSV_IMPORT_H_
