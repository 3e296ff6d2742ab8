// SPDX-License-Identifier: MIT
// Irregularity input files (io/irregularity_json.h, docs/irregularity.md):
// the sampled-profile block or the generator specification, and measured
// profiles in CSV.
#include "railid/io/irregularity_json.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "railid/core/error.h"
#include "railid/core/format.h"
#include "railid/core/parse.h"
#include "railid/io/csv_rows.h"
#include "railid/io/json_input.h"

namespace railid {
namespace {

using nlohmann::json;

// Seeds must be exact in a double (JSON numbers are often doubles): < 2^53.
constexpr double kSeedLimit = 9007199254740992.0;
constexpr char kSeedLimitText[] = "2^53 = 9007199254740992";
// Terms of a spectral sum: default and accepted range.
constexpr int kDefaultHarmonics = 2000;
constexpr int kMaxHarmonics = 100000;

const char* const kKinds[] = {
    "spectrum", "harmonic", "dip", "joints", "profile_file"};
constexpr char kKindList[] =
    "\"spectrum\", \"harmonic\", \"dip\", \"joints\" or \"profile_file\"";


std::vector<std::string> SpectrumNames() {
  std::vector<std::string> names;
  for (IrregularitySpectrum s : AllIrregularitySpectra()) {
    names.push_back(ToString(s));
  }
  return names;
}

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) {
    out += (out.empty() ? "" : ", ") + name;
  }
  return out;
}

// An integer in [lo, hi] given as a JSON integer or an integral double.
std::optional<double> IntegerValue(const json& value, double lo, double hi) {
  if (!value.is_number()) return std::nullopt;
  double x = 0.0;
  if (value.is_number_unsigned()) {
    x = static_cast<double>(value.get<uint64_t>());
  } else if (value.is_number_integer()) {
    x = static_cast<double>(value.get<int64_t>());
  } else {
    x = value.get<double>();
  }
  if (!std::isfinite(x) || x != std::floor(x) || x < lo || x > hi) {
    return std::nullopt;
  }
  return x;
}

uint64_t ReadSeed(const json& value, const JsonPath& at) {
  if (value.is_number_unsigned() &&
      value.get<uint64_t>() < (uint64_t{1} << 53)) {
    return value.get<uint64_t>();
  }
  const std::optional<double> x = IntegerValue(value, 0.0, kSeedLimit - 1.0);
  if (!x) {
    at.Fail(DescribeJsonValue(value) +
            " is not a valid random seed: expected a non-negative integer "
            "below " +
            kSeedLimitText + " (dimensionless)");
  }
  return static_cast<uint64_t>(*x);
}

int ReadHarmonics(const json& value, const JsonPath& at) {
  const std::optional<double> x = IntegerValue(value, 1.0, kMaxHarmonics);
  if (!x) {
    at.Fail(DescribeJsonValue(value) +
            " is not a valid number of spectral terms: expected an integer "
            "from 1 to " +
            std::to_string(kMaxHarmonics) + " (dimensionless)");
  }
  return static_cast<int>(*x);
}

void ReadBand(const json& value,
              const JsonPath& at,
              double* wavelength_min,
              double* wavelength_max) {
  if (!value.is_array() || value.size() != 2) {
    at.Fail(DescribeJsonValue(value) +
            " is not a valid wavelength band: expected an array [shortest, "
            "longest] of two positive wavelengths in m");
  }
  *wavelength_min =
      ReadNumber(value[0],
                 at.Child(0),
                 {"shortest wavelength", "m", NumberSign::kPositive});
  *wavelength_max =
      ReadNumber(value[1],
                 at.Child(1),
                 {"longest wavelength", "m", NumberSign::kPositive});
  if (!(*wavelength_min < *wavelength_max)) {
    at.Fail(DescribeJsonValue(value) +
            " is not a valid wavelength band: expected [shortest, longest] "
            "with shortest < longest, in m");
  }
}

SpectrumComponent ReadSpectrum(const json& c, const JsonPath& at) {
  ReadObjectKeys(
      c,
      at,
      "the spectrum component",
      {KeySpec("spectrum", true, "spectrum name"),
       KeySpec("wavelength_m", false, "[shortest, longest] wavelength, m"),
       KeySpec("scale", false, "PSD multiplier, dimensionless"),
       KeySpec("harmonics", false, "number of spectral terms")});
  SpectrumComponent out;
  const json& name = c.at("spectrum");
  const JsonPath name_at = at.Child("spectrum");
  const std::vector<std::string> names = SpectrumNames();
  if (!name.is_string()) {
    name_at.Fail(DescribeJsonValue(name) +
                 " is not a spectrum name: expected one of " + Join(names));
  }
  const std::string& text = name.get_ref<const std::string&>();
  if (!IrregularitySpectrumFromString(text, &out.spectrum)) {
    const std::string suggestion = ClosestName(text, names);
    name_at.Fail(DescribeJsonValue(name) + " is not a known spectrum" +
                 (suggestion.empty()
                      ? std::string()
                      : " (did you mean " + Quoted(suggestion) + "?)") +
                 ": expected one of " + Join(names));
  }
  DefaultWavelengthBand(out.spectrum, &out.wavelength_min, &out.wavelength_max);
  if (c.contains("wavelength_m")) {
    ReadBand(c.at("wavelength_m"),
             at.Child("wavelength_m"),
             &out.wavelength_min,
             &out.wavelength_max);
  }
  out.scale = ReadOptionalNumberMember(
      c, "scale", at, {"PSD scale factor", "", NumberSign::kPositive}, 1.0);
  out.harmonics = kDefaultHarmonics;
  if (c.contains("harmonics")) {
    out.harmonics = ReadHarmonics(c.at("harmonics"), at.Child("harmonics"));
  }
  return out;
}

HarmonicComponent ReadHarmonic(const json& h, const JsonPath& at) {
  ReadObjectKeys(h,
                 at,
                 "the harmonic irregularity",
                 {KeySpec("amplitude_m", true, "amplitude, m"),
                  KeySpec("wavelength_m", true, "wavelength, m"),
                  KeySpec("phase_rad", false, "phase, rad")});
  HarmonicComponent out;
  out.amplitude =
      ReadNumberMember(h, "amplitude_m", at, {"harmonic amplitude", "m"});
  out.wavelength =
      ReadNumberMember(h,
                       "wavelength_m",
                       at,
                       {"harmonic wavelength", "m", NumberSign::kPositive});
  out.phase = ReadOptionalNumberMember(
      h, "phase_rad", at, {"harmonic phase", "rad"}, 0.0);
  return out;
}

DipComponent ReadDip(const json& d, const JsonPath& at) {
  ReadObjectKeys(d,
                 at,
                 "the dip",
                 {KeySpec("x_m", true, "position of the dip centre, m"),
                  KeySpec("depth_m", true, "depth, m (positive = dip)"),
                  KeySpec("length_m", true, "total length, m")});
  DipComponent out;
  out.x_center = ReadNumberMember(d, "x_m", at, {"dip centre position", "m"});
  out.depth = ReadNumberMember(d, "depth_m", at, {"dip depth", "m"});
  out.length = ReadNumberMember(
      d, "length_m", at, {"dip length", "m", NumberSign::kPositive});
  return out;
}

JointsComponent ReadJoints(const json& d, const JsonPath& at) {
  ReadObjectKeys(d,
                 at,
                 "the dipped joints",
                 {KeySpec("x_first_m", true, "position of one joint, m"),
                  KeySpec("spacing_m", true, "rail length, m"),
                  KeySpec("depth_m", true, "dip depth, m (positive = dip)"),
                  KeySpec("length_m", true, "total dip length, m")});
  JointsComponent out;
  out.x_first = ReadNumberMember(d, "x_first_m", at, {"joint position", "m"});
  out.spacing = ReadNumberMember(
      d, "spacing_m", at, {"joint spacing", "m", NumberSign::kPositive});
  out.depth = ReadNumberMember(d, "depth_m", at, {"joint dip depth", "m"});
  out.length = ReadNumberMember(
      d, "length_m", at, {"joint dip length", "m", NumberSign::kPositive});
  if (!(out.spacing > out.length)) {
    at.Child("spacing_m")
        .Fail(DescribeJsonValue(d.at("spacing_m")) +
              " is not a valid joint spacing: expected a rail length in m "
              "greater than the dip length length_m = " +
              FormatNumber(out.length, 17) + " m");
  }
  return out;
}

ProfileComponent ReadProfileFile(const json& value, const JsonPath& at) {
  const std::string path = ResolveReferencedFile(
      value, at, "the profile file", "a readable CSV file x [m], r [m]");
  return LoadProfileCsv(path);
}

IrregularityComponent ReadComponent(const json& c, const JsonPath& at) {
  if (!c.is_object()) {
    at.Fail("expected a JSON object with one irregularity component (key " +
            std::string(kKindList) + "), found " + DescribeJsonValue(c));
  }
  std::vector<std::string> kinds;
  for (const char* kind : kKinds) {
    if (c.contains(kind)) kinds.push_back(kind);
  }
  if (kinds.empty()) {
    // Typos of the kind keys get "did you mean" from ReadObjectKeys.
    std::vector<KeySpec> keys;
    for (const char* kind : kKinds) keys.emplace_back(kind, false);
    for (const char* option : {"wavelength_m", "scale", "harmonics"}) {
      keys.emplace_back(option, false);
    }
    ReadObjectKeys(c, at, "an irregularity component", keys);
    at.Fail(DescribeJsonValue(c) +
            " is not an irregularity component: expected one of the keys " +
            kKindList);
  }
  if (kinds.size() > 1) {
    at.Fail("an irregularity component with both " + Quoted(kinds[0]) +
            " and " + Quoted(kinds[1]) + ": expected exactly one of the keys " +
            kKindList + " per component");
  }
  const std::string& kind = kinds[0];
  if (kind == "spectrum") return ReadSpectrum(c, at);
  ReadObjectKeys(c, at, "the " + kind + " component", {KeySpec(kind, true)});
  const json& body = c.at(kind);
  const JsonPath body_at = at.Child(kind);
  if (kind == "harmonic") return ReadHarmonic(body, body_at);
  if (kind == "dip") return ReadDip(body, body_at);
  if (kind == "joints") return ReadJoints(body, body_at);
  return ReadProfileFile(body, body_at);
}

IrregularitySpec SpecFromJson(const json& j, const std::string& file) {
  const JsonPath root{file, ""};
  ReadObjectKeys(
      j,
      root,
      "the irregularity specification",
      {KeySpec("components", true, "array of irregularity components"),
       KeySpec("seed", false, "random seed, non-negative integer")});
  IrregularitySpec spec;
  if (j.contains("seed"))
    spec.seed = ReadSeed(j.at("seed"), root.Child("seed"));
  const json& components = j.at("components");
  const JsonPath components_at = root.Child("components");
  if (!components.is_array() || components.empty()) {
    components_at.Fail(DescribeJsonValue(components) +
                       ": expected a non-empty array of irregularity "
                       "components");
  }
  for (std::size_t i = 0; i < components.size(); ++i) {
    spec.components.push_back(
        ReadComponent(components[i], components_at.Child(i)));
  }
  return spec;
}

// The numeric field at a JSON pointer, for overflow messages (1e999).
std::optional<NumberSpec> NumberSpecOf(const std::string& pointer) {
  std::vector<std::string> tokens;
  std::size_t start = 0;
  while (start < pointer.size()) {
    const std::size_t slash = pointer.find('/', start + 1);
    const std::size_t end = slash == std::string::npos ? pointer.size() : slash;
    tokens.push_back(pointer.substr(start + 1, end - start - 1));
    start = end;
  }
  if (tokens.empty()) return std::nullopt;
  const std::string& last = tokens.back();
  const std::string parent =
      tokens.size() >= 2 ? tokens[tokens.size() - 2] : std::string();
  if (parent == "values") return NumberSpec{"irregularity sample", "m"};
  if (parent == "wavelength_m") {
    return NumberSpec{
        last == "0" ? "shortest wavelength" : "longest wavelength",
        "m",
        NumberSign::kPositive};
  }
  struct Entry {
    const char* key;
    NumberSpec spec;
  };
  static const Entry kEntries[] = {
      {"x_start", {"position of the first sample", "m"}},
      {"dx", {"sample spacing", "m", NumberSign::kPositive}},
      {"seed", {"random seed", ""}},
      {"scale", {"PSD scale factor", "", NumberSign::kPositive}},
      {"harmonics", {"number of spectral terms", ""}},
      {"amplitude_m", {"harmonic amplitude", "m"}},
      {"wavelength_m", {"harmonic wavelength", "m", NumberSign::kPositive}},
      {"phase_rad", {"harmonic phase", "rad"}},
      {"x_m", {"dip centre position", "m"}},
      {"x_first_m", {"joint position", "m"}},
      {"spacing_m", {"joint spacing", "m", NumberSign::kPositive}},
      {"depth_m", {"dip depth", "m"}},
      {"length_m", {"dip length", "m", NumberSign::kPositive}},
  };
  for (const Entry& entry : kEntries) {
    if (last == entry.key) return entry.spec;
  }
  return std::nullopt;
}

// ----------------------------------------------------------------------------
// CSV.

double ReadCsvNumber(const std::string& field,
                     const std::string& path,
                     std::size_t line,
                     int column,
                     const char* description) {
  const std::string where =
      "line " + std::to_string(line) + ", column " + std::to_string(column);
  const std::string expected = std::string(" is not a valid ") + description +
                               ": expected a finite number in m";
  double x = 0.0;
  bool out_of_range = false;
  if (field.empty()) {
    throw InputError(path, where, "an empty field" + expected);
  }
  if (!ParseDouble(field, &x, &out_of_range)) {
    throw InputError(
        path,
        where,
        "the text " + Quoted(field) +
            (out_of_range ? " (out of the range of a double)" : "") + expected);
  }
  if (!std::isfinite(x)) {
    throw InputError(path, where, Quoted(field) + expected);
  }
  return x;
}

}  // namespace

IrregularityInput IrregularityFromJson(const json& j, const std::string& file) {
  if (j.is_object() &&
      (j.contains("x_start") || j.contains("dx") || j.contains("values"))) {
    return SampledProfileFromJson(j, file, "");
  }
  return SpecFromJson(j, file);
}

IrregularityInput LoadIrregularityFile(const std::string& path) {
  return IrregularityFromText(ReadTextFile(path), path);
}

IrregularityInput IrregularityFromText(const std::string& text,
                                       const std::string& file) {
  return IrregularityFromJson(ParseJsonText(text, file, &NumberSpecOf), file);
}

ProfileComponent LoadProfileCsv(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw InputError(path,
                     "",
                     std::string("cannot open the file: ") +
                         std::strerror(errno) +
                         " (expected a CSV profile x [m], r [m])");
  }
  std::string text((std::istreambuf_iterator<char>(file)),
                   std::istreambuf_iterator<char>());
  if (file.bad()) {
    throw InputError(
        path, "", std::string("cannot read the file: ") + std::strerror(errno));
  }
  return ParseProfileCsv(text, path);
}

ProfileComponent ParseProfileCsv(const std::string& text,
                                 const std::string& path) {
  ProfileComponent out;
  out.file = path;
  std::size_t previous_line = 0;
  bool first_content = true;
  for (const CsvRow& row : SplitCsvRows(text)) {
    const std::size_t line_number = row.line;
    const std::vector<std::string>& fields = row.fields;
    if (first_content) {
      first_content = false;
      double ignored = 0.0;
      bool out_of_range = false;
      if (!ParseDouble(fields[0], &ignored, &out_of_range) && !out_of_range) {
        continue;  // header line
      }
    }
    if (fields.size() != 2) {
      throw InputError(path,
                       "line " + std::to_string(line_number),
                       "found " + std::to_string(fields.size()) +
                           (fields.size() == 1 ? " column" : " columns") +
                           ": expected 2 comma-separated columns x [m], r [m]");
    }
    const double x =
        ReadCsvNumber(fields[0], path, line_number, 1, "position x");
    const double r =
        ReadCsvNumber(fields[1], path, line_number, 2, "irregularity r");
    if (!out.x.empty() && !(x > out.x.back())) {
      throw InputError(
          path,
          "line " + std::to_string(line_number) + ", column 1",
          "x = " + FormatNumber(x, 17) +
              " m is not greater than x = " + FormatNumber(out.x.back(), 17) +
              " m on line " + std::to_string(previous_line) +
              ": expected strictly increasing positions x in m");
    }
    out.x.push_back(x);
    out.r.push_back(r);
    previous_line = line_number;
  }
  if (out.x.size() < 2) {
    throw InputError(path,
                     "",
                     "found " + std::to_string(out.x.size()) +
                         (out.x.size() == 1 ? " data row" : " data rows") +
                         ": expected at least 2 rows x [m], r [m]");
  }
  return out;
}

}  // namespace railid
