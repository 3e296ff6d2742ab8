// SPDX-License-Identifier: MIT
// The strict reader of "railid-fe-support/1" files (fe_support_json.h).
#include "railid/io/fe_support_json.h"

#include <algorithm>
#include <cmath>

#include "railid/core/error.h"
#include "railid/core/format.h"
#include "railid/io/json_input.h"

namespace railid {
namespace {

using nlohmann::json;

// A value key: its name, meaning, unit, sign and where it lives.
struct ValueKey {
  const char* name;
  const char* description;
  const char* unit;
  NumberSign sign;
};

const std::vector<ValueKey>& WinklerKeys() {
  static const std::vector<ValueKey> keys = {
      {"s", "foundation stiffness", "N/m^2", NumberSign::kPositive},
      {"k", "foundation damping", "N s/m^2", NumberSign::kNonNegative},
  };
  return keys;
}

const std::vector<ValueKey>& SeatKeys() {
  static const std::vector<ValueKey> keys = {
      {"pad_stiffness", "rail-pad stiffness", "N/m", NumberSign::kPositive},
      {"pad_damping", "rail-pad damping", "N s/m", NumberSign::kNonNegative},
      {"sleeper_mass", "sleeper mass", "kg", NumberSign::kPositive},
      {"ballast_mass", "ballast mass", "kg", NumberSign::kPositive},
      {"ballast_stiffness", "ballast stiffness", "N/m", NumberSign::kPositive},
      {"ballast_damping", "ballast damping", "N s/m", NumberSign::kNonNegative},
      {"subgrade_stiffness",
       "subgrade stiffness",
       "N/m",
       NumberSign::kPositive},
      {"subgrade_damping",
       "subgrade damping",
       "N s/m",
       NumberSign::kNonNegative},
  };
  return keys;
}

double* WinklerField(WinklerValues* w, const std::string& name) {
  if (name == "s") return &w->s;
  return &w->k;
}

double* SeatField(RailSeatValues* s, const std::string& name) {
  if (name == "pad_stiffness") return &s->pad_stiffness;
  if (name == "pad_damping") return &s->pad_damping;
  if (name == "sleeper_mass") return &s->sleeper_mass;
  if (name == "ballast_mass") return &s->ballast_mass;
  if (name == "ballast_stiffness") return &s->ballast_stiffness;
  if (name == "ballast_damping") return &s->ballast_damping;
  if (name == "subgrade_stiffness") return &s->subgrade_stiffness;
  return &s->subgrade_damping;
}

std::vector<KeySpec> OptionalKeys(const std::vector<ValueKey>& keys) {
  std::vector<KeySpec> out;
  for (const ValueKey& k : keys) {
    out.emplace_back(k.name, false, std::string(k.description) + ", " + k.unit);
  }
  return out;
}

// Reads the value keys present in `object` into `support_values`.
void ReadValues(const json& object,
                const JsonPath& at,
                FeSupportType type,
                WinklerValues* winkler,
                RailSeatValues* seat) {
  const auto& keys =
      type == FeSupportType::kContinuous ? WinklerKeys() : SeatKeys();
  for (const ValueKey& k : keys) {
    if (!object.contains(k.name)) continue;
    const double x =
        ReadNumberMember(object, k.name, at, {k.description, k.unit, k.sign});
    if (type == FeSupportType::kContinuous) {
      *WinklerField(winkler, k.name) = x;
    } else {
      *SeatField(seat, k.name) = x;
    }
  }
}

}  // namespace

FeSupport LoadFeSupportFile(const std::string& path,
                            const Parameters<double>& p) {
  return FeSupportFromText(ReadTextFile(path), path, p);
}

FeSupport FeSupportFromText(const std::string& text,
                            const std::string& file,
                            const Parameters<double>& p) {
  return FeSupportFromJson(ParseJsonText(text, file), file, p);
}

FeSupport FeSupportFromJson(const json& j,
                            const std::string& file,
                            const Parameters<double>& p) {
  const JsonPath root{file, ""};
  ReadObjectKeys(
      j,
      root,
      "the support description",
      {KeySpec("format", true, std::string("\"") + kFeSupportFormat + "\""),
       KeySpec("type", true, "\"continuous\" or \"discrete\""),
       KeySpec("spacing", false, "sleeper spacing, m"),
       KeySpec("offset", false, "position of one sleeper, m"),
       KeySpec("default", false, "support values"),
       KeySpec("segments", false, "array of segments")});
  if (!j["format"].is_string() ||
      j["format"].get<std::string>() != kFeSupportFormat) {
    root.Child("format").Fail(DescribeJsonValue(j["format"]) +
                              " is not a known format: expected \"" +
                              kFeSupportFormat + "\"");
  }
  const json& type = j["type"];
  const std::string name = type.is_string() ? type.get<std::string>() : "";
  FeSupport out;
  if (name == "continuous") {
    out = ContinuousSupport(p);
  } else if (name == "discrete") {
    out = DiscreteSupport();
  } else {
    root.Child("type").Fail(DescribeJsonValue(type) +
                            " is not a support type: expected \"continuous\" "
                            "or \"discrete\"");
  }
  out.file = file;
  const bool discrete = out.type == FeSupportType::kDiscrete;
  for (const char* key : {"spacing", "offset"}) {
    if (j.contains(key) && !discrete) {
      root.Child(key).Fail(std::string("\"") + key +
                           "\" belongs to a discrete support; this one is "
                           "continuous (remove it or set \"type\": "
                           "\"discrete\")");
    }
  }
  if (discrete) {
    out.spacing = ReadOptionalNumberMember(
        j,
        "spacing",
        root,
        {"sleeper spacing", "m", NumberSign::kPositive},
        out.spacing);
    out.offset = ReadOptionalNumberMember(
        j, "offset", root, {"sleeper position", "m"}, out.offset);
  }
  const auto& keys = discrete ? SeatKeys() : WinklerKeys();
  const std::string kind =
      discrete ? "discrete rail-seat values" : "continuous foundation values";
  if (j.contains("default")) {
    const JsonPath at = root.Child("default");
    ReadObjectKeys(j["default"], at, "the " + kind, OptionalKeys(keys));
    ReadValues(j["default"], at, out.type, &out.winkler, &out.seat);
  }
  if (j.contains("segments")) {
    const JsonPath at = root.Child("segments");
    const json& list = j["segments"];
    if (!list.is_array()) {
      at.Fail(DescribeJsonValue(list) +
              " is not a list of segments: expected an array of objects "
              "{\"x_start\", \"x_end\", values}");
    }
    std::vector<KeySpec> segment_keys = {
        KeySpec("x_start", true, "segment start, m"),
        KeySpec("x_end", true, "segment end, m")};
    for (const KeySpec& k : OptionalKeys(keys)) segment_keys.push_back(k);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const JsonPath seg_at = at.Child(i);
      ReadObjectKeys(
          list[i], seg_at, "the segment (" + kind + ")", segment_keys);
      FeSegment seg;
      seg.winkler = out.winkler;
      seg.seat = out.seat;
      seg.x_start =
          ReadNumberMember(list[i], "x_start", seg_at, {"segment start", "m"});
      seg.x_end =
          ReadNumberMember(list[i], "x_end", seg_at, {"segment end", "m"});
      if (!(seg.x_end > seg.x_start)) {
        seg_at.Child("x_end").Fail(FormatMetres(seg.x_end, 10) +
                                   " is not a valid segment end: expected a "
                                   "position greater than x_start = " +
                                   FormatMetres(seg.x_start, 10));
      }
      if (!out.segments.empty() && seg.x_start < out.segments.back().x_end) {
        seg_at.Child("x_start").Fail(
            FormatMetres(seg.x_start, 10) +
            " is not a valid segment start: segments must be listed in "
            "increasing x without overlap; the previous one ends at " +
            FormatMetres(out.segments.back().x_end, 10));
      }
      ReadValues(list[i], seg_at, out.type, &seg.winkler, &seg.seat);
      out.segments.push_back(seg);
    }
  }
  return out;
}

}  // namespace railid
