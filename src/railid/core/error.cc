// SPDX-License-Identifier: MIT
#include "railid/core/error.h"

#include <utility>

namespace railid {
namespace {
std::string Compose(const std::string& file,
                    const std::string& where,
                    const std::string& what) {
  std::string out;
  if (!file.empty()) out += file + ": ";
  if (!where.empty()) out += where + ": ";
  return out + what;
}
}  // namespace

InputError::InputError(std::string file, std::string where, std::string what)
    : std::runtime_error(Compose(file, where, what)),
      file_(std::move(file)),
      where_(std::move(where)),
      detail_(std::move(what)) {}

JsonPath JsonPath::Child(const std::string& key) const {
  return JsonPath{file, AppendPointer(pointer, key)};
}

JsonPath JsonPath::Child(std::size_t index) const {
  return JsonPath{file, AppendPointer(pointer, std::to_string(index))};
}

void JsonPath::Fail(const std::string& what) const {
  throw InputError(file, pointer, what);
}

std::string AppendPointer(const std::string& parent, const std::string& key) {
  std::string out = parent + "/";
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace railid
