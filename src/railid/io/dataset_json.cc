// SPDX-License-Identifier: MIT
// Dataset files, format "railid-dataset/1" (docs/dataset-format.md).
// Validation follows the parameter files: strict keys, every error an
// InputError naming the file, the JSON pointer, the value and the unit.
// nlohmann::json keeps object keys sorted, so the name -> value objects
// ("truth", "fit"/"bounds") are loaded, and written, in the paper's order of
// the parameters; that makes the file form canonical and the round trip
// exact.
#include "railid/io/dataset_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "railid/core/check.h"
#include "railid/core/error.h"
#include "railid/core/format.h"
#include "railid/data/band.h"
#include "railid/io/irregularity_json.h"
#include "railid/io/json_input.h"
#include "railid/io/params_json.h"

namespace railid {
namespace {

using nlohmann::json;

constexpr const char kParamsPointer[] = "/params";
constexpr const char kWhat[] = "the dataset";

// Six significant digits, as the parameter-file messages.

const NumberSpec& SampleRateSpec() {
  static const NumberSpec spec{"sample rate", "Hz", NumberSign::kPositive};
  return spec;
}

const NumberSpec& X0Spec() {
  static const NumberSpec spec{"carbody-centre position at the first sample",
                               "m"};
  return spec;
}

NumberSpec ForceSpec(std::size_t wheel) {
  return NumberSpec{"wheel " + std::to_string(wheel + 1) + " contact force",
                    "N"};
}

const NumberSpec& BandSpec() {
  static const NumberSpec spec{
      "fit band frequency", "Hz", NumberSign::kNonNegative};
  return spec;
}

NumberSign SignOf(const ParameterInfo& info) {
  switch (info.constraint) {
    case ParameterInfo::kPositive:
      return NumberSign::kPositive;
    case ParameterInfo::kNonNegative:
      return NumberSign::kNonNegative;
    case ParameterInfo::kAny:
      break;
  }
  return NumberSign::kAny;
}

NumberSpec ParameterSpec(const ParameterInfo& info, const std::string& role) {
  return NumberSpec{role + std::string(info.description) + " " + info.name,
                    info.unit,
                    SignOf(info)};
}

std::vector<std::string> ParameterNames() {
  std::vector<std::string> names;
  for (const ParameterInfo& info : ParameterTable()) names.push_back(info.name);
  return names;
}

// The index of parameter `name`, or an InputError at `at` (with "did you
// mean"). `where` names the list ("in the true values").
int RequireParameterName(const std::string& name,
                         const JsonPath& at,
                         const std::string& where) {
  const int index = ParameterIndex(name);
  if (index >= 0) return index;
  std::string message = "unknown parameter " + Quoted(name) + " " + where;
  const std::string suggestion = ClosestName(name, ParameterNames());
  if (!suggestion.empty()) {
    message += " (did you mean " + Quoted(suggestion) + "?)";
  } else {
    message +=
        "; expected one of the paper's parameter names (rho, A, I, E, "
        "s, k, l1..l6, h1..h3, m1..m4, M1..M3, Theta1..Theta3, "
        "s1..s6, k1..k6, a1..a3, sH, kH, v; docs/parameters.md)";
  }
  at.Fail(message);
}

// The NumberSpec at a pointer of a dataset, for the parser's overflow
// messages (1e999).
std::optional<NumberSpec> DatasetSpecAt(const std::string& pointer) {
  const std::string params = kParamsPointer;
  if (pointer.compare(0, params.size() + 1, params + "/") == 0) {
    return ParameterSpecAt(pointer.substr(params.size()));
  }
  if (pointer == "/record/sample_rate") return SampleRateSpec();
  if (pointer == "/record/x0") return X0Spec();
  const std::string forces = "/record/contact_force/";
  if (pointer.compare(0, forces.size(), forces) == 0 &&
      pointer.size() > forces.size() + 2) {
    const char wheel = pointer[forces.size()];
    if (wheel >= '0' && wheel <= '3') {
      return ForceSpec(static_cast<std::size_t>(wheel - '0'));
    }
  }
  if (pointer == "/irregularity/x_start") {
    return NumberSpec{"position of the first sample", "m"};
  }
  if (pointer == "/irregularity/dx") {
    return NumberSpec{"sample spacing", "m", NumberSign::kPositive};
  }
  if (pointer.compare(0, 21, "/irregularity/values/") == 0) {
    return NumberSpec{"irregularity sample", "m"};
  }
  // "/truth/<name>", "/fit/bounds/<name>/<0|1>".
  for (const std::string prefix : {"/truth/", "/fit/bounds/"}) {
    if (pointer.compare(0, prefix.size(), prefix) != 0) continue;
    std::string name = pointer.substr(prefix.size());
    name = name.substr(0, name.find('/'));
    const int index = ParameterIndex(name);
    if (index >= 0) return ParameterSpec(ParameterTable()[index], "");
  }
  if (pointer.compare(0, 13, "/fit/band_hz/") == 0) return BandSpec();
  return std::nullopt;
}

void ReadFormat(const json& j, const JsonPath& root) {
  const JsonPath at = root.Child("format");
  const std::string expected = Quoted(kDatasetFormat);
  if (!j.contains("format")) {
    at.Fail("missing key \"format\": expected the string " + expected +
            " (a dataset file, docs/dataset-format.md)");
  }
  const json& format = j.at("format");
  if (!format.is_string() ||
      format.get_ref<const std::string&>() != kDatasetFormat) {
    at.Fail("the format is " + DescribeJsonValue(format) +
            ": expected the string " + expected +
            " (the only dataset format this version reads)");
  }
}

ForceRecord ReadRecord(const json& j,
                       const JsonPath& at,
                       bool allow_missing_samples) {
  ReadObjectKeys(
      j,
      at,
      "the force record",
      {{"sample_rate", true, "sampling rate of the forces, Hz"},
       {"x0", true, "carbody-centre position at the first sample, m"},
       {"contact_force", true, "4 arrays of wheel-rail forces, N"}});
  ForceRecord record;
  record.sample_rate = ReadNumberMember(j, "sample_rate", at, SampleRateSpec());
  record.x0 = ReadNumberMember(j, "x0", at, X0Spec());
  const json& forces = j.at("contact_force");
  const JsonPath forces_at = at.Child("contact_force");
  if (!forces.is_array() || forces.size() != 4) {
    forces_at.Fail(DescribeJsonValue(forces) +
                   ": expected an array of 4 arrays, the total contact "
                   "forces of wheels 1..4 (wheel 1 leading) in N");
  }
  for (std::size_t i = 0; i < 4; ++i) {
    const json& channel = forces[i];
    const JsonPath channel_at = forces_at.Child(i);
    const std::string wheel = "wheel " + std::to_string(i + 1);
    if (!channel.is_array()) {
      channel_at.Fail(DescribeJsonValue(channel) +
                      ": expected an array of the " + wheel +
                      " contact force samples in N");
    }
    if (channel.size() < 2) {
      channel_at.Fail(wheel + " has " + std::to_string(channel.size()) +
                      " sample" + (channel.size() == 1 ? "" : "s") +
                      ": expected at least 2 contact force samples in N");
    }
    if (i > 0 && channel.size() != forces[0].size()) {
      channel_at.Fail(wheel + " has " + std::to_string(channel.size()) +
                      " samples but wheel 1 has " +
                      std::to_string(forces[0].size()) +
                      ": the four channels must have equal lengths (samples "
                      "in N at the same times n / sample_rate)");
    }
    std::vector<double>& out = record.contact_force[i];
    out.reserve(channel.size());
    for (std::size_t n = 0; n < channel.size(); ++n) {
      const json& x = channel[n];
      // Fast path; ReadNumber words the message otherwise.
      if (x.is_number() && std::isfinite(x.get<double>())) {
        out.push_back(x.get<double>());
        continue;
      }
      if (allow_missing_samples && x.is_null()) {
        out.push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      NumberSpec spec = ForceSpec(i);
      spec.description +=
          " at t = " +
          FormatNumber(static_cast<double>(n) / record.sample_rate) + " s";
      out.push_back(ReadNumber(x, channel_at.Child(n), spec));
    }
  }
  return record;
}

std::vector<std::pair<std::string, double>> ReadTruth(const json& j,
                                                      const JsonPath& at) {
  if (!j.is_object()) {
    at.Fail(DescribeJsonValue(j) +
            ": expected an object of true parameter values by paper name, "
            "in SI units ({\"s\": 9.4e7, ...})");
  }
  const auto& table = ParameterTable();
  std::vector<std::pair<int, double>> by_index;
  for (const auto& item : j.items()) {
    const JsonPath item_at = at.Child(item.key());
    const int index =
        RequireParameterName(item.key(), item_at, "in the true values");
    by_index.emplace_back(
        index,
        ReadNumber(
            item.value(), item_at, ParameterSpec(table[index], "true ")));
  }
  std::sort(by_index.begin(), by_index.end());
  std::vector<std::pair<std::string, double>> truth;
  for (const auto& [index, value] : by_index) {
    truth.emplace_back(table[index].name, value);
  }
  return truth;
}

std::array<double, 2> ReadBound(const json& j,
                                const JsonPath& at,
                                const ParameterInfo& info) {
  const std::string what =
      "bounds of " + std::string(info.description) + " " + info.name;
  if (!j.is_array() || j.size() != 2) {
    at.Fail(DescribeJsonValue(j) + " is not a valid pair of " + what +
            ": expected [lower, upper] in " + info.unit);
  }
  std::array<double, 2> bound;
  bound[0] =
      ReadNumber(j[0], at.Child(0), ParameterSpec(info, "lower bound of "));
  bound[1] =
      ReadNumber(j[1], at.Child(1), ParameterSpec(info, "upper bound of "));
  if (!(bound[0] < bound[1])) {
    at.Fail("[" + FormatNumber(bound[0]) + ", " + FormatNumber(bound[1]) +
            "] " + info.unit + " are not valid " + what +
            ": expected lower < upper");
  }
  return bound;
}

std::optional<std::array<double, 2>> ReadBand(const json& j,
                                              const JsonPath& at) {
  if (!j.is_array() || j.size() != 2) {
    at.Fail(DescribeJsonValue(j) +
            " is not a valid fit band: expected [f_lo, f_hi] in Hz");
  }
  std::array<double, 2> band;
  band[0] = ReadNumber(
      j[0], at.Child(0), {"lower band edge", "Hz", NumberSign::kNonNegative});
  band[1] = ReadNumber(
      j[1], at.Child(1), {"upper band edge", "Hz", NumberSign::kPositive});
  if (!(band[0] < band[1])) {
    at.Fail("[" + FormatNumber(band[0]) + ", " + FormatNumber(band[1]) +
            "] Hz is not a valid fit band: expected 0 <= f_lo < f_hi");
  }
  return band;
}

uint64_t ReadSeedMember(const json& j, const char* key, const JsonPath& at) {
  const json& value = j.at(key);
  if (!value.is_number_unsigned()) {
    at.Child(key).Fail(DescribeJsonValue(value) +
                       " is not a valid random seed: expected a non-negative "
                       "integer (dimensionless)");
  }
  return value.get<uint64_t>();
}

std::string ReadStringMember(const json& j,
                             const char* key,
                             const JsonPath& at,
                             const std::string& expected) {
  const json& value = j.at(key);
  if (!value.is_string()) {
    at.Child(key).Fail(DescribeJsonValue(value) + ": expected " + expected);
  }
  return value.get<std::string>();
}

GeneratorInfo ReadGenerator(const json& j, const JsonPath& at) {
  ReadObjectKeys(j,
                 at,
                 "the generator block",
                 {{"program", true, "the program that made the dataset"},
                  {"engine", true, "\"exact\" or \"fe\""},
                  {"noise_sigma", true, "noise standard deviation, N"},
                  {"noise_seed", true, "seed of the noise"},
                  {"irregularity_seed", false, "seed of the irregularity"},
                  {"zero_filled_m", false, "lead-in set to r = 0, m"},
                  {"tensile_contact", false, "{force [N], wheel, t [s]}"}});
  GeneratorInfo g;
  g.program = ReadStringMember(j, "program", at, "a string (free text)");
  g.engine = ReadStringMember(j, "engine", at, "\"exact\" or \"fe\"");
  if (g.engine != "exact" && g.engine != "fe") {
    at.Child("engine").Fail("\"" + g.engine +
                            "\": expected \"exact\" or \"fe\"");
  }
  g.noise_sigma = ReadNumberMember(
      j, "noise_sigma", at, {"noise level", "N", NumberSign::kNonNegative});
  g.noise_seed = ReadSeedMember(j, "noise_seed", at);
  if (j.contains("irregularity_seed"))
    g.irregularity_seed = ReadSeedMember(j, "irregularity_seed", at);
  if (j.contains("zero_filled_m")) {
    g.zero_filled_m = ReadNumberMember(
        j, "zero_filled_m", at, {"lead-in", "m", NumberSign::kNonNegative});
  }
  if (j.contains("tensile_contact")) {
    const JsonPath where = at.Child("tensile_contact");
    const json& t = j.at("tensile_contact");
    ReadObjectKeys(t,
                   where,
                   "the tensile-contact block",
                   {{"force", true, "smallest contact force, N (< 0)"},
                    {"wheel", true, "wheelset 1..4"},
                    {"t", true, "time of the sample, s"}});
    ContactMinimum c;
    c.force = ReadNumberMember(t, "force", where, {"contact force", "N"});
    if (!(c.force < 0.0))
      where.Child("force").Fail(FormatNumber(c.force) +
                                " N is not tensile: expected a force < 0 N");
    const json& wheel = t.at("wheel");
    if (!wheel.is_number_integer() || wheel.get<int64_t>() < 1 ||
        wheel.get<int64_t>() > 4)
      where.Child("wheel").Fail(DescribeJsonValue(wheel) +
                                ": expected a wheelset number 1..4");
    c.wheel = wheel.get<int>();
    c.t = ReadNumberMember(
        t, "t", where, {"sample time", "s", NumberSign::kNonNegative});
    g.tensile_contact = c;
  }
  return g;
}

FitSettings ReadFit(const json& j, const JsonPath& at) {
  ReadObjectKeys(
      j,
      at,
      "the fit settings",
      {{"free", true, "array of the parameter names to identify"},
       {"bounds", false, "{name: [lower, upper]} in the parameters' units"},
       {"band_hz", false, "[f_lo, f_hi] of the residual, Hz"}});
  FitSettings fit;
  const json& free = j.at("free");
  const JsonPath free_at = at.Child("free");
  if (!free.is_array() || free.empty()) {
    free_at.Fail(DescribeJsonValue(free) +
                 ": expected a non-empty array of parameter names to "
                 "identify ([\"s\", \"k\", \"sH\", \"kH\"])");
  }
  for (std::size_t i = 0; i < free.size(); ++i) {
    const JsonPath item_at = free_at.Child(i);
    if (!free[i].is_string()) {
      item_at.Fail(DescribeJsonValue(free[i]) +
                   " is not a parameter name: expected a string such as "
                   "\"s\" (docs/parameters.md)");
    }
    const std::string& name = free[i].get_ref<const std::string&>();
    RequireParameterName(name, item_at, "in the free parameters");
    const auto previous = std::find(fit.free.begin(), fit.free.end(), name);
    if (previous != fit.free.end()) {
      item_at.Fail(
          "the parameter " + Quoted(name) + " is already free at " +
          free_at.Child(static_cast<std::size_t>(previous - fit.free.begin()))
              .pointer +
          ": each name may appear only once");
    }
    fit.free.push_back(name);
  }
  if (j.contains("bounds")) {
    const json& bounds = j.at("bounds");
    const JsonPath bounds_at = at.Child("bounds");
    if (!bounds.is_object()) {
      bounds_at.Fail(DescribeJsonValue(bounds) +
                     ": expected an object {name: [lower, upper]} in the "
                     "parameters' SI units");
    }
    std::vector<std::pair<int, std::array<double, 2>>> by_index;
    for (const auto& item : bounds.items()) {
      const JsonPath item_at = bounds_at.Child(item.key());
      const int index =
          RequireParameterName(item.key(), item_at, "in the fit bounds");
      by_index.emplace_back(
          index, ReadBound(item.value(), item_at, ParameterTable()[index]));
    }
    std::sort(by_index.begin(), by_index.end());
    for (const auto& [index, bound] : by_index) {
      fit.bounds.emplace_back(ParameterTable()[index].name, bound);
    }
  }
  if (j.contains("band_hz")) {
    fit.band_hz = ReadBand(j.at("band_hz"), at.Child("band_hz"));
  }
  return fit;
}

}  // namespace

Dataset LoadDatasetFile(const std::string& path,
                        const DatasetLoadOptions& options) {
  return DatasetFromText(ReadTextFile(path), path, options);
}

Dataset DatasetFromText(const std::string& text,
                        const std::string& file,
                        const DatasetLoadOptions& options) {
  return DatasetFromJson(
      ParseJsonText(text, file, &DatasetSpecAt), file, options);
}

Dataset DatasetFromJson(const json& j,
                        const std::string& file,
                        const DatasetLoadOptions& options) {
  const JsonPath root{file, ""};
  if (!j.is_object()) {
    root.Fail(
        "expected a JSON object with the dataset at the top level, "
        "found " +
        DescribeJsonValue(j));
  }
  // The format first: another railid file gets "wrong format", not a list
  // of unknown keys.
  ReadFormat(j, root);
  ReadObjectKeys(
      j,
      root,
      kWhat,
      {{"format", true, "the string \"railid-dataset/1\""},
       {"description", false, "free text"},
       {"params", true, "the 43 model parameters, docs/parameters.md"},
       {"record",
        true,
        "the force record {sample_rate [Hz], x0 [m], contact_force [N]}"},
       {"irregularity", false, "{x_start [m], dx [m], values [m]}"},
       {"truth", false, "true parameter values by name, SI units"},
       {"fit", false, "{free, bounds, band_hz}"},
       {"generator",
        false,
        "{program, engine, noise_sigma, noise_seed, ...}"}});
  Dataset dataset;
  dataset.file = file;
  if (j.contains("description")) {
    const json& description = j.at("description");
    if (!description.is_string()) {
      root.Child("description")
          .Fail(DescribeJsonValue(description) +
                ": expected a string (free text)");
    }
    dataset.description = description.get<std::string>();
  }
  dataset.params = ParametersFromJson(j.at("params"), file, kParamsPointer);
  dataset.record = ReadRecord(
      j.at("record"), root.Child("record"), options.allow_missing_samples);
  if (j.contains("irregularity")) {
    dataset.irregularity =
        SampledProfileFromJson(j.at("irregularity"), file, "/irregularity");
    RequireIrregularityCoverage(dataset, 0.0, "the force record");
  }
  if (j.contains("truth")) {
    dataset.truth = ReadTruth(j.at("truth"), root.Child("truth"));
  }
  if (j.contains("fit")) {
    dataset.fit = ReadFit(j.at("fit"), root.Child("fit"));
    const double nyquist = dataset.record.sample_rate / 2.0;
    if (dataset.fit->band_hz &&
        CheckBand(*dataset.fit->band_hz, dataset.record.sample_rate) ==
            BandFault::kAboveNyquist) {
      root.Child("fit").Child("band_hz").Child(1).Fail(
          FormatNumber((*dataset.fit->band_hz)[1]) +
          " Hz is above the record's Nyquist frequency " +
          FormatNumber(nyquist) + " Hz (/record/sample_rate " +
          FormatNumber(dataset.record.sample_rate) +
          " Hz): expected an upper band edge <= " + FormatNumber(nyquist) +
          " Hz");
    }
  }
  if (j.contains("generator")) {
    dataset.generator =
        ReadGenerator(j.at("generator"), root.Child("generator"));
  }
  return dataset;
}

nlohmann::ordered_json DatasetToJson(const Dataset& dataset) {
  using ordered = nlohmann::ordered_json;
  // Name -> value lists in the paper's order (the loader's order).
  auto paper_order = [&](auto list) {
    for (const auto& item : list) {
      RAILID_CHECK(ParameterIndex(item.first) >= 0,
                   "unknown parameter " << item.first);
    }
    std::stable_sort(
        list.begin(), list.end(), [](const auto& a, const auto& b) {
          return ParameterIndex(a.first) < ParameterIndex(b.first);
        });
    for (std::size_t i = 1; i < list.size(); ++i) {
      RAILID_CHECK(list[i].first != list[i - 1].first,
                   "duplicate parameter " << list[i].first);
    }
    return list;
  };
  ordered out = ordered::object();
  out["format"] = kDatasetFormat;
  if (!dataset.description.empty()) out["description"] = dataset.description;
  out["params"] = ParametersToJson(dataset.params);
  const ForceRecord& record = dataset.record;
  RAILID_CHECK(std::isfinite(record.sample_rate) && record.sample_rate > 0.0,
               "sample_rate = " << record.sample_rate);
  RAILID_CHECK(std::isfinite(record.x0), "x0 = " << record.x0);
  ordered forces = ordered::array();
  for (const std::vector<double>& channel : record.contact_force) {
    RAILID_CHECK(channel.size() == record.size() && channel.size() >= 2,
                 "channel lengths " << channel.size() << ", " << record.size());
    for (const double x : channel) {  // NaN: a missing sample, null
      RAILID_CHECK(std::isfinite(x) || std::isnan(x), "contact force " << x);
    }
    forces.push_back(channel);
  }
  out["record"]["sample_rate"] = record.sample_rate;
  out["record"]["x0"] = record.x0;
  out["record"]["contact_force"] = std::move(forces);
  if (dataset.irregularity) {
    out["irregularity"] = SampledProfileToJson(*dataset.irregularity);
  }
  if (!dataset.truth.empty()) {
    ordered truth = ordered::object();
    for (const auto& [name, value] : paper_order(dataset.truth)) {
      RAILID_CHECK(std::isfinite(value), name << " = " << value);
      truth[name] = value;
    }
    out["truth"] = std::move(truth);
  }
  if (dataset.fit) {
    const FitSettings& fit = *dataset.fit;
    RAILID_CHECK(!fit.free.empty(), "no free parameters");
    ordered block = ordered::object();
    block["free"] = fit.free;
    if (!fit.bounds.empty()) {
      ordered bounds = ordered::object();
      for (const auto& [name, bound] : paper_order(fit.bounds)) {
        bounds[name] = bound;
      }
      block["bounds"] = std::move(bounds);
    }
    if (fit.band_hz) block["band_hz"] = *fit.band_hz;
    out["fit"] = std::move(block);
  }
  if (dataset.generator) {
    const GeneratorInfo& g = *dataset.generator;
    ordered block = ordered::object();
    block["program"] = g.program;
    block["engine"] = g.engine;
    block["noise_sigma"] = g.noise_sigma;
    block["noise_seed"] = g.noise_seed;
    if (g.irregularity_seed) block["irregularity_seed"] = *g.irregularity_seed;
    if (g.zero_filled_m) block["zero_filled_m"] = *g.zero_filled_m;
    if (const auto& c = g.tensile_contact)
      block["tensile_contact"] = {
          {"force", c->force}, {"wheel", c->wheel}, {"t", c->t}};
    out["generator"] = std::move(block);
  }
  return out;
}

}  // namespace railid
