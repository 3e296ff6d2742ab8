// SPDX-License-Identifier: MIT
#include "railid/identification/free_parameters.h"

#include <algorithm>
#include <cstdio>

#include "railid/core/error.h"
#include "railid/core/format.h"

namespace railid {
namespace {

bool IsGeometry(const std::string& name) {
  return name.size() == 2 && name[0] == 'l' && name[1] >= '1' && name[1] <= '6';
}

// The offset: linear in u, bounds around 0 (given or +- the default range).
template <typename Fail>
FreeParameter MakeProfileOffset(
    const std::vector<std::pair<std::string, std::array<double, 2>>>& bounds,
    const Fail& fail) {
  FreeParameter f;
  f.name = kProfileOffsetName;
  f.index = kProfileOffsetIndex;
  f.unit = "m";
  f.lower = -kProfileOffsetRange;
  f.upper = kProfileOffsetRange;
  for (const auto& [bound_name, given] : bounds) {
    if (bound_name == f.name) {
      f.lower = given[0];
      f.upper = given[1];
    }
  }
  if (!(f.lower <= 0.0 && 0.0 <= f.upper && f.lower < f.upper) ||
      !std::isfinite(f.lower) || !std::isfinite(f.upper)) {
    fail("bounds [" + FormatNumber(f.lower) + ", " + FormatNumber(f.upper) +
         "] m of \"" + f.name +
         "\": expected finite lower < upper around the record's own "
         "registration, lower <= 0 <= upper");
  }
  f.log_scale = false;
  return f;
}

}  // namespace

double FreeParameter::Normalised(double value) const {
  const double u = log_scale ? std::log(value / lower) / std::log(upper / lower)
                             : (value - lower) / (upper - lower);
  return std::clamp(u, 0.0, 1.0);
}

double FreeParameter::Slope(double u) const {
  return log_scale ? Value(u) * std::log(upper / lower) : upper - lower;
}

double FreeParameter::ValueIn(const Parameters<double>& p) const {
  if (index < 0) return 0.0;
  Parameters<double> copy = p;
  return ParameterByIndex(copy, index);
}

int FindFree(const std::vector<FreeParameter>& free, const std::string& name) {
  for (std::size_t m = 0; m < free.size(); ++m)
    if (free[m].name == name) return static_cast<int>(m);
  return -1;
}

double ProfileOffsetAt(const std::vector<FreeParameter>& free,
                       const double* u) {
  const int m = FindFree(free, kProfileOffsetName);
  return m < 0 ? 0.0 : free[m].Value(u[m]);
}

const std::vector<std::string>& DefaultFreeParameters() {
  static const std::vector<std::string> names = {"s", "k", "sH", "kH"};
  return names;
}

std::optional<std::array<double, 2>> DefaultBounds(const std::string& name,
                                                   double value) {
  if (name == "s") return std::array<double, 2>{1e6, 1e10};
  if (name == "k") return std::array<double, 2>{1e2, 1e7};
  if (name == "sH") return std::array<double, 2>{1e8, 1e11};
  if (name == "kH") return std::array<double, 2>{0.0, 1e6};
  if (name == kProfileOffsetName)
    return std::array<double, 2>{-kProfileOffsetRange, kProfileOffsetRange};
  if (name == "v" && value > 0.0)
    return std::array<double, 2>{value * (1.0 - kSpeedRange),
                                 value * (1.0 + kSpeedRange)};
  if (!(value > 0.0)) return std::nullopt;
  return std::array<double, 2>{value / 10.0, value * 10.0};
}

std::vector<FreeParameter> MakeFreeParameters(
    const std::vector<std::string>& names,
    const std::vector<std::pair<std::string, std::array<double, 2>>>& bounds,
    const Parameters<double>& initial,
    const std::string& file,
    const std::string& where) {
  const auto fail = [&](const std::string& what) {
    throw InputError(file, where, what);
  };
  if (names.empty()) fail("no free parameters: expected at least one name");
  if (static_cast<int>(names.size()) > kMaxFreeParameters) {
    fail(std::to_string(names.size()) + " free parameters: at most " +
         std::to_string(kMaxFreeParameters) + " can be fitted at once");
  }
  std::vector<FreeParameter> out;
  Parameters<double> copy = initial;
  for (const std::string& name : names) {
    FreeParameter f;
    f.name = name;
    for (const FreeParameter& other : out) {
      if (other.name == name) fail("\"" + name + "\" is freed twice");
    }
    if (name == kProfileOffsetName) {
      out.push_back(MakeProfileOffset(bounds, fail));
      continue;
    }
    f.index = ParameterIndex(name);
    if (f.index < 0) {
      fail("\"" + name + "\" is not one of the 43 paper parameters nor " +
           kProfileOffsetName + ParameterNameHint(name, {kProfileOffsetName}));
    }
    if (IsGeometry(name)) {
      fail("\"" + name +
           "\": the geometry l1..l6 moves the contact points, which the fit "
           "keeps fixed; it cannot be freed");
    }
    const ParameterInfo& info = ParameterTable()[f.index];
    f.unit = info.unit;
    const double value = ParameterByIndex(copy, f.index);
    std::optional<std::array<double, 2>> b = DefaultBounds(name, value);
    for (const auto& [bound_name, given] : bounds) {
      if (bound_name == name) b = given;
    }
    if (!b) {
      fail("\"" + name + "\" = " + FormatNumber(value) + " " + info.unit +
           " has no built-in bounds: give them in the fit block's \"bounds\"");
    }
    f.lower = (*b)[0];
    f.upper = (*b)[1];
    if (!(f.lower < f.upper) || !std::isfinite(f.lower) ||
        !std::isfinite(f.upper)) {
      fail("bounds [" + FormatNumber(f.lower) + ", " + FormatNumber(f.upper) +
           "] " + info.unit + " of \"" + name +
           "\": expected lower < upper, finite");
    }
    if (f.lower < 0.0) {
      fail("lower bound " + FormatNumber(f.lower) + " " + info.unit + " of \"" +
           name + "\": the parameter cannot be negative");
    }
    if (f.lower == 0.0 && info.constraint == ParameterInfo::kPositive) {
      fail("lower bound 0 " + std::string(info.unit) + " of \"" + name +
           "\": the parameter must be positive; expected a lower bound > 0");
    }
    f.log_scale = f.lower > 0.0;
    if (!(value >= f.lower && value <= f.upper)) {
      fail("the initial value of \"" + name + "\", " + FormatNumber(value) +
           " " + info.unit + ", lies outside its bounds [" +
           FormatNumber(f.lower) + ", " + FormatNumber(f.upper) + "] " +
           info.unit);
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace railid
