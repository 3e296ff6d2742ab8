// SPDX-License-Identifier: MIT
// Numbers in messages: the shortest %g form with `significant` digits, so
// that 9.4e7 reads as "9.4e+07" and a message never shows 17 digits of noise.
#ifndef RAILID_CORE_FORMAT_H_
#define RAILID_CORE_FORMAT_H_

#include <cstdio>
#include <string>

namespace railid {

inline std::string FormatNumber(double x, int significant = 6) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant, x);
  return buffer;
}

}  // namespace railid

#endif  // RAILID_CORE_FORMAT_H_
