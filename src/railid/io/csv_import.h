// SPDX-License-Identifier: MIT
// Measured data in CSV for `identify import` (docs/import.md,
// docs/dataset-format.md):
//
//   forces:       [t [s],] F1, F2, F3, F4 [N]     (wheel 1 leading,
//                                                   compression positive)
//   irregularity: x [m], r [m]                     (uniform grid, down +)
//
// The separator is detected (tab, ';', ',', '|', blanks) or given; a decimal
// comma is recognised with a separator other than ','; an optional header
// row (the first content line when none of its fields is a number); '#'
// starts a comment (whole lines or the rest of a line); blank lines,
// surrounding spaces, CRLF line ends and a UTF-8 byte-order mark are
// ignored. Columns are taken by position (4 or 5 force columns, 2 profile
// columns; the force file has a leading time column when it has 5), by the
// header names F1..F4, t / time, x, r, or by an explicit mapping (role ->
// header name or column number; other columns ignored). Units are declared
// per quantity (a unit stated in the header that contradicts the declared
// one is an error). Time and position stamps are checked uniform beyond
// their printed precision. Empty and NaN force cells are missing samples
// (NaN) when allowed; a missing time, position or irregularity is an error.
// Every problem is an InputError naming the file, "line L, column C" (or
// "line L" for a wrong number of columns), the offending text and what was
// expected with its unit.
#ifndef RAILID_IO_CSV_IMPORT_H_
#define RAILID_IO_CSV_IMPORT_H_

#include <cstddef>
#include <string>

#include "railid/io/csv_table.h"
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

/// How a CSV is read beyond its layout: dialect, columns, units, gaps.
struct CsvImportOptions {
  CsvDialect dialect;                   ///< separator, decimal mark, columns
  CsvUnit force_unit{"N", 1.0};         ///< of the force columns
  CsvUnit time_unit{"s", 1.0};          ///< of the time column
  CsvUnit position_unit{"m", 1.0};      ///< of the profile's x column
  CsvUnit irregularity_unit{"m", 1.0};  ///< of the profile's r column
  /// Empty and NaN force cells are missing samples (NaN in the record);
  /// false: an error naming the cell.
  bool allow_missing_forces = false;

  /// InputError at "force_unit" etc. unless every scale is positive.
  void Validate() const;
};

/// A force CSV read into a record.
struct ForceCsv {
  ForceRecord record;          ///< sample_rate and x0 as given, 4 channels [N]
  bool has_time = false;       ///< the file had a time column
  double t_first = 0.0;        ///< its first value [s] (0 without one)
  std::size_t data_rows = 0;   ///< samples per channel
  char delimiter = ',';        ///< separator used
  bool decimal_comma = false;  ///< numbers had a decimal comma
  std::size_t ignored_columns = 0;  ///< columns not read
  /// Largest half unit of the last printed digit of a time stamp [s].
  double time_half_quantum = 0.0;
  /// Largest |t_n - (t_0 + n / sample_rate)| [s].
  double max_time_deviation = 0.0;
  std::size_t missing_samples = 0;     ///< NaN cells over all channels
  std::size_t first_missing_line = 0;  ///< its CSV line (0: none)
};

/// Parses the force CSV `text` (`file` labels the errors). `sample_rate`
/// [Hz] must be positive and finite (else InputError at "sample_rate"), `x0`
/// [m] finite (else at "x0"); the carbody centre is at x0 at the first
/// sample. A time column is checked against the sample rate
/// (kCsvTimeTolerance) and otherwise dropped: sample n is at t = n /
/// sample_rate (its origin is the first row). At least 2 data rows. A time
/// that does not fit names the rate as `sample_rate_name` ("expected uniform
/// sampling at sample_rate 100 Hz"; the command line passes its flag). The
/// stamps pass when each is within kCsvTimeTolerance of a period plus its
/// own and t_0's printed precision (half a unit of the last digit).
ForceCsv ParseForceCsv(const std::string& text,
                       const std::string& file,
                       double sample_rate,
                       double x0,
                       const std::string& sample_rate_name = "sample_rate",
                       const CsvImportOptions& options = {});

/// ParseForceCsv of the file at `path` (unreadable file: InputError).
ForceCsv LoadForceCsv(const std::string& path,
                      double sample_rate,
                      double x0,
                      const std::string& sample_rate_name = "sample_rate",
                      const CsvImportOptions& options = {});

/// An irregularity CSV read into a profile, with what was accepted.
struct ProfileGridCsv {
  SampledProfile profile;           ///< x_start, dx [m], values [m]
  char delimiter = ',';             ///< separator used
  bool decimal_comma = false;       ///< numbers had a decimal comma
  std::size_t ignored_columns = 0;  ///< columns not read
  /// Largest half unit of the last printed digit of a position [m].
  double position_half_quantum = 0.0;
  /// Largest |step_j - step_1| [m].
  double max_step_deviation = 0.0;
  /// Some step needed the printed-precision allowance (dx then rounded to
  /// the precision the positions support).
  bool rounding_allowed = false;
};

/// ParseProfileGridCsv with `options`, reporting what was accepted: a step
/// passes within kCsvGridTolerance plus the printed precision of the four
/// positions involved.
ProfileGridCsv ParseProfileGridCsvWith(const std::string& text,
                                       const std::string& file,
                                       const CsvImportOptions& options);

/// ParseProfileGridCsvWith of the file at `path`.
ProfileGridCsv LoadProfileGridCsvWith(const std::string& path,
                                      const CsvImportOptions& options);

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
