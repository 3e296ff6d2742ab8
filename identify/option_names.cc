// SPDX-License-Identifier: MIT
#include "option_names.h"

namespace railid {

InputError WithFlags(const InputError& error, const FieldFlags& field_to_flag) {
  if (!error.file().empty()) return error;
  for (const auto& [field, flag] : field_to_flag) {
    if (error.where() == field) return InputError("", flag, error.detail());
  }
  return error;
}

}  // namespace railid
