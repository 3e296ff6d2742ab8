// SPDX-License-Identifier: MIT
// Strict JSON reading for every railid input file (parameter sets, datasets,
// studies). Each problem becomes a railid::InputError that names the file and
// the JSON pointer (or the line and column of a syntax error), the offending
// value and what was expected, with its SI unit. Strict means: duplicate keys,
// unknown keys, missing keys, numbers that overflow a double and non-numbers
// where a number is expected are all errors, never silently patched.
#ifndef RAILID_IO_JSON_INPUT_H_
#define RAILID_IO_JSON_INPUT_H_

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "railid/core/error.h"
#include "railid/core/names.h"

namespace railid {

/// Sign constraint of a number.
enum class NumberSign { kAny, kPositive, kNonNegative };

/// What a numeric field means; used for validation and for the messages.
struct NumberSpec {
  /// Meaning, read as "... is not a valid <description>" ("wheelset 2 mass").
  std::string description;
  /// SI unit ("kg", "N s/m"); "" when dimensionless.
  std::string unit;
  /// Required sign; every accepted number is also finite.
  NumberSign sign = NumberSign::kAny;
};

/// "a positive number in kg", "a number (dimensionless)", ...
std::string ExpectedNumber(const NumberSpec& spec);

/// The NumberSpec expected at a JSON pointer, or nullopt when the pointer is
/// not a known numeric field. Lets the parser word a number overflow (1e999,
/// found before the loader sees the value) with the field's meaning and unit.
using NumberSpecAt =
    std::function<std::optional<NumberSpec>(const std::string& pointer)>;

/// "line 3, column 14" of the 0-based byte `offset` of `text` (columns count
/// UTF-8 characters, the way editors do; an offset past the end is allowed).
std::string LineColumn(const std::string& text, std::size_t offset);

/// Parses `text`. Errors: empty document, syntax error (where = "line L,
/// column C"), duplicate key and number overflow (where = JSON pointer).
/// `file` only labels the errors.
nlohmann::json ParseJsonText(const std::string& text,
                             const std::string& file,
                             const NumberSpecAt& spec_at = nullptr);

/// The bytes of the file at `path`; InputError(path, "", ...) when it cannot
/// be opened or read. Every loader reads through this and then parses the
/// text, so a text-based entry point (for the fuzz targets) tests exactly
/// what the file loader runs.
std::string ReadTextFile(const std::string& path);

/// Reads and parses `path` (errors as ParseJsonText, plus unreadable files).
nlohmann::json ParseJsonFile(const std::string& path,
                             const NumberSpecAt& spec_at = nullptr);

/// A short rendering of a value for messages: `-5`, `the string "abc"`,
/// `null`, `an array [1.28]` (long values are shortened with "...").
std::string DescribeJsonValue(const nlohmann::json& value);

/// One allowed key of an object.
struct KeySpec {
  KeySpec(std::string name_, bool required_ = true, std::string hint_ = "")
      : name(std::move(name_)), required(required_), hint(std::move(hint_)) {}

  /// The key.
  std::string name;
  /// False for optional keys (with a default in the loader).
  bool required = true;
  /// What the key holds, shown when it is missing ("wheelset 1 mass, kg").
  std::string hint;
};

/// Requires `value` to be an object with no keys outside `keys` and all the
/// required ones present. `what` names the object in messages ("the vehicle
/// parameters"). Unknown keys are reported before missing ones, so a typo
/// gets the "did you mean" message.
void ReadObjectKeys(const nlohmann::json& value,
                    const JsonPath& at,
                    const std::string& what,
                    const std::vector<KeySpec>& keys);

/// A finite number satisfying spec.sign; anything else (null, string,
/// boolean, array, object, non-finite) is an InputError at `at`.
double ReadNumber(const nlohmann::json& value,
                  const JsonPath& at,
                  const NumberSpec& spec);

/// ReadNumber of the member `key` of `object` (which must exist).
double ReadNumberMember(const nlohmann::json& object,
                        const std::string& key,
                        const JsonPath& at,
                        const NumberSpec& spec);

/// As ReadNumberMember, or `default_value` when `key` is absent.
double ReadOptionalNumberMember(const nlohmann::json& object,
                                const std::string& key,
                                const JsonPath& at,
                                const NumberSpec& spec,
                                double default_value);

/// The path of a file that the file `at.file` names in the string `value`
/// (relative names are taken from the folder of `at.file`). A value that is
/// not a non-empty string, or names a file that cannot be opened, is an
/// InputError at `at`; `what` names the file ("the parameter file") and
/// `expected` says what it should be ("a railid parameter set (JSON)").
std::string ResolveReferencedFile(const nlohmann::json& value,
                                  const JsonPath& at,
                                  const std::string& what,
                                  const std::string& expected);

}  // namespace railid

#endif  // RAILID_IO_JSON_INPUT_H_
