// SPDX-License-Identifier: MIT
#include "railid/core/parse.h"

#include <charconv>
#include <system_error>

namespace railid {

bool ParseDouble(const std::string& field, double* x, bool* out_of_range) {
  *out_of_range = false;
  const char* begin = field.data();
  const char* const end = field.data() + field.size();
  if (begin != end && *begin == '+') ++begin;
  if (begin == end) return false;
  const std::from_chars_result result = std::from_chars(begin, end, *x);
  if (result.ptr != end) return false;
  if (result.ec == std::errc::result_out_of_range) {
    *out_of_range = true;
    return false;
  }
  return result.ec == std::errc();
}

}  // namespace railid
