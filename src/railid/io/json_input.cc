// SPDX-License-Identifier: MIT
// Strict JSON reading. The document is built by our own SAX handler rather
// than nlohmann::json::parse because only the SAX interface gives, at the
// moment of the error, enough to name a location: the byte offset (for syntax
// errors) and the JSON pointer being parsed (for duplicate keys and for
// numbers such as 1e999 that overflow a double, which nlohmann reports as a
// bare out_of_range.406 without any position).
#include "railid/io/json_input.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <utility>

#include "railid/core/error.h"

namespace railid {
namespace {

using nlohmann::json;

// nlohmann's id for "number overflow parsing '...'".
constexpr int kNumberOverflowId = 406;
// Longest value rendering in a message before it is shortened.
constexpr std::size_t kMaxShownChars = 48;

std::string Shorten(std::string text) {
  if (text.size() <= kMaxShownChars) return text;
  std::size_t cut = kMaxShownChars;
  // Never split a UTF-8 sequence.
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) {
    --cut;
  }
  return text.substr(0, cut) + "...";
}

// `s` as a JSON string literal, for keys in messages. Hand-written rather
// than json(s).dump(): GCC 12 raises a false -Warray-bounds on constructing a
// json string with JSON_DIAGNOSTICS.
std::string JsonStringLiteral(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", u);
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// "<shown> is not a valid <description>: <reason>; expected <...>".
std::string NotValid(const std::string& shown,
                     const NumberSpec& spec,
                     const std::string& reason) {
  std::string out = shown + " is not a valid " +
                    (spec.description.empty() ? "value" : spec.description) +
                    ": ";
  if (!reason.empty()) out += reason + "; ";
  return out + "expected " + ExpectedNumber(spec);
}

const char kOverflowReason[] =
    "the number overflows a double (magnitude above 1.8e308)";

// Builds the document and tracks the JSON pointer of the value being parsed.
class StrictSax : public json::json_sax_t {
 public:
  StrictSax(const std::string& text,
            const std::string& file,
            const NumberSpecAt& spec_at)
      : text_(text), file_(file), spec_at_(spec_at) {}

  json TakeRoot() { return std::move(root_); }
  const std::optional<InputError>& error() const { return error_; }

  bool null() override { return Insert(nullptr) != nullptr; }
  bool boolean(bool x) override { return Insert(x) != nullptr; }
  bool number_integer(number_integer_t x) override {
    return Insert(x) != nullptr;
  }
  bool number_unsigned(number_unsigned_t x) override {
    return Insert(x) != nullptr;
  }
  bool number_float(number_float_t x, const string_t& /*text*/) override {
    return Insert(x) != nullptr;
  }
  bool string(string_t& x) override {
    // Built in place (see JsonStringLiteral) to avoid GCC 12's false -Warray-bounds.
    json* slot = Insert(json(json::value_t::string));
    slot->get_ref<string_t&>() = std::move(x);
    return true;
  }
  bool binary(binary_t& x) override { return Insert(std::move(x)) != nullptr; }

  bool start_object(std::size_t /*size*/) override {
    return Open(json::object());
  }
  bool start_array(std::size_t /*size*/) override {
    return Open(json::array());
  }
  bool end_object() override { return Close(); }
  bool end_array() override { return Close(); }

  bool key(string_t& key) override {
    Frame& top = frames_.back();
    if (top.container->contains(key)) {
      error_.emplace(file_,
                     AppendPointer(top.pointer, key),
                     "duplicate key " + JsonStringLiteral(key) +
                         " (each key may appear only once per object)");
      return false;
    }
    top.key = key;
    return true;
  }

  bool parse_error(std::size_t position,
                   const std::string& /*last_token*/,
                   const json::exception& ex) override {
    if (ex.id == kNumberOverflowId) {
      ReportOverflow(ex.what());
      return false;
    }
    // `position` counts the characters read, the offending one included.
    const std::size_t offset = position > 0 ? position - 1 : 0;
    std::string what = ex.what();
    const std::size_t syntax = what.find("syntax error");
    if (syntax != std::string::npos) {
      what = what.substr(syntax);
    } else if (const std::size_t bracket = what.find("] ");
               bracket != std::string::npos) {
      what = what.substr(bracket + 2);
    }
    if (!frames_.empty() && !frames_.back().pointer.empty()) {
      what += " (inside " + frames_.back().pointer + ")";
    }
    error_.emplace(file_, LineColumn(text_, offset), what);
    return false;
  }

 private:
  struct Frame {
    json* container;      // the open object or array
    std::string pointer;  // its JSON pointer
    std::string key;      // objects: the key of the value being parsed
  };

  // Pointer of the value about to be inserted.
  std::string NextPointer() const {
    if (frames_.empty()) return "";
    const Frame& top = frames_.back();
    if (top.container->is_array()) {
      return AppendPointer(top.pointer, std::to_string(top.container->size()));
    }
    return AppendPointer(top.pointer, top.key);
  }

  json* Insert(json&& value) {
    if (frames_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Frame& top = frames_.back();
    if (top.container->is_array()) {
      top.container->push_back(std::move(value));
      return &top.container->back();
    }
    json& slot = (*top.container)[top.key];
    slot = std::move(value);
    return &slot;
  }

  bool Open(json&& empty) {
    std::string pointer = NextPointer();
    json* container = Insert(std::move(empty));
    frames_.push_back(Frame{container, std::move(pointer), ""});
    return true;
  }

  bool Close() {
    frames_.pop_back();
    return true;
  }

  void ReportOverflow(const std::string& what) {
    // what = "[json.exception.out_of_range.406] number overflow parsing 'X'".
    std::string literal = "the number";
    const std::size_t open = what.find('\'');
    const std::size_t close = what.rfind('\'');
    if (open != std::string::npos && close > open) {
      literal = what.substr(open + 1, close - open - 1);
    }
    const std::string pointer = NextPointer();
    std::optional<NumberSpec> spec;
    if (spec_at_) spec = spec_at_(pointer);
    if (spec) {
      error_.emplace(file_, pointer, NotValid(literal, *spec, kOverflowReason));
    } else {
      error_.emplace(file_,
                     pointer,
                     literal +
                         " overflows a double (magnitude above "
                         "1.8e308): expected a finite number");
    }
  }

  const std::string& text_;
  const std::string& file_;
  const NumberSpecAt& spec_at_;
  json root_;
  std::vector<Frame> frames_;
  std::optional<InputError> error_;
};

}  // namespace

std::string ExpectedNumber(const NumberSpec& spec) {
  std::string out;
  switch (spec.sign) {
    case NumberSign::kPositive:
      out = "a positive number";
      break;
    case NumberSign::kNonNegative:
      out = "a non-negative number";
      break;
    case NumberSign::kAny:
      out = "a finite number";
      break;
  }
  return out + (spec.unit.empty() ? " (dimensionless)" : " in " + spec.unit);
}

std::string LineColumn(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line;
      column = 1;
    } else if ((c & 0xC0) != 0x80) {  // not a UTF-8 continuation byte
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

json ParseJsonText(const std::string& text,
                   const std::string& file,
                   const NumberSpecAt& spec_at) {
  if (std::all_of(text.begin(), text.end(), [](char c) {
        return std::isspace(static_cast<unsigned char>(c)) != 0;
      })) {
    throw InputError(file, "", "the file is empty: expected a JSON document");
  }
  StrictSax sax(text, file, spec_at);
  const bool ok = json::sax_parse(text, &sax);
  if (sax.error()) throw *sax.error();
  if (!ok) throw InputError(file, "", "the JSON document could not be parsed");
  return sax.TakeRoot();
}

std::string ReadTextFile(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(
      std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) {
    throw InputError(
        path, "", std::string("cannot open the file: ") + std::strerror(errno));
  }
  std::string text;
  char buffer[1 << 16];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, f.get())) > 0) {
    text.append(buffer, n);
  }
  if (std::ferror(f.get())) {
    throw InputError(
        path, "", std::string("cannot read the file: ") + std::strerror(errno));
  }
  return text;
}

json ParseJsonFile(const std::string& path, const NumberSpecAt& spec_at) {
  return ParseJsonText(ReadTextFile(path), path, spec_at);
}

std::string DescribeJsonValue(const json& value) {
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    case json::value_t::number_float: {
      const double x = value.get<double>();
      if (std::isnan(x)) return "nan";
      if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
      return value.dump();
    }
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return value.dump();
    case json::value_t::string:
      return "the string " +
             Shorten(JsonStringLiteral(value.get_ref<const std::string&>()));
    case json::value_t::array:
      return value.empty() ? "an empty array"
                           : "an array " + Shorten(value.dump());
    case json::value_t::object:
      return value.empty() ? "an empty object"
                           : "an object " + Shorten(value.dump());
    default:
      return "a " + std::string(value.type_name()) + " value";
  }
}

void ReadObjectKeys(const json& value,
                    const JsonPath& at,
                    const std::string& what,
                    const std::vector<KeySpec>& keys) {
  if (!value.is_object()) {
    at.Fail("expected a JSON object with " + what +
            (at.pointer.empty() ? " at the top level" : "") + ", found " +
            DescribeJsonValue(value));
  }
  std::vector<std::string> names;
  for (const KeySpec& key : keys) names.push_back(key.name);
  for (const auto& item : value.items()) {
    if (std::find(names.begin(), names.end(), item.key()) != names.end()) {
      continue;
    }
    const std::string suggestion = ClosestName(item.key(), names);
    if (!suggestion.empty()) {
      at.Fail("unknown key " + JsonStringLiteral(item.key()) + " (did you mean " +
              JsonStringLiteral(suggestion) + "?)");
    }
    std::string allowed;
    for (const std::string& name : names) {
      allowed += (allowed.empty() ? "" : ", ") + name;
    }
    at.Fail("unknown key " + JsonStringLiteral(item.key()) + " in " + what +
            "; the allowed keys are " + allowed);
  }
  std::vector<const KeySpec*> missing;
  for (const KeySpec& key : keys) {
    if (key.required && !value.contains(key.name)) missing.push_back(&key);
  }
  if (missing.empty()) return;
  std::string message = "missing key " + JsonStringLiteral(missing[0]->name);
  if (!missing[0]->hint.empty()) message += " (" + missing[0]->hint + ")";
  message += " in " + what;
  if (missing.size() > 1) {
    message += "; also missing:";
    for (std::size_t i = 1; i < missing.size(); ++i) {
      message += (i > 1 ? ", " : " ") + missing[i]->name;
    }
  }
  at.Child(missing[0]->name).Fail(message);
}

double ReadNumber(const json& value,
                  const JsonPath& at,
                  const NumberSpec& spec) {
  if (!value.is_number()) {
    at.Fail(NotValid(DescribeJsonValue(value), spec, ""));
  }
  const double x = value.get<double>();
  if (!std::isfinite(x)) {
    at.Fail(
        NotValid(DescribeJsonValue(value), spec, "the number is not finite"));
  }
  const bool ok = spec.sign == NumberSign::kPositive      ? x > 0.0
                  : spec.sign == NumberSign::kNonNegative ? x >= 0.0
                                                          : true;
  if (!ok) at.Fail(NotValid(DescribeJsonValue(value), spec, ""));
  return x;
}

double ReadNumberMember(const json& object,
                        const std::string& key,
                        const JsonPath& at,
                        const NumberSpec& spec) {
  const JsonPath child = at.Child(key);
  const auto it = object.find(key);
  if (!object.is_object() || it == object.end()) {
    child.Fail("missing key " + JsonStringLiteral(key) + ": expected " +
               ExpectedNumber(spec));
  }
  return ReadNumber(*it, child, spec);
}

double ReadOptionalNumberMember(const json& object,
                                const std::string& key,
                                const JsonPath& at,
                                const NumberSpec& spec,
                                double default_value) {
  if (!object.is_object() || !object.contains(key)) return default_value;
  return ReadNumber(object.at(key), at.Child(key), spec);
}

std::string ResolveReferencedFile(const json& value,
                                  const JsonPath& at,
                                  const std::string& what,
                                  const std::string& expected) {
  if (!value.is_string() || value.get_ref<const std::string&>().empty()) {
    at.Fail(DescribeJsonValue(value) + " is not a valid name of " + what +
            ": expected the path of " + expected +
            " (relative to the folder of this file)");
  }
  const std::filesystem::path name(value.get_ref<const std::string&>());
  const std::string path =
      (name.is_relative() ? std::filesystem::path(at.file).parent_path() / name
                          : name)
          .lexically_normal()
          .string();
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(
      std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) {
    at.Fail(DescribeJsonValue(value) + ": cannot open " + what + " " + path +
            " (" + std::strerror(errno) + "): expected " + expected +
            "; relative paths are taken from the folder of this file");
  }
  return path;
}

}  // namespace railid
