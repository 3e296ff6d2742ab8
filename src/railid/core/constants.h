// SPDX-License-Identifier: MIT
// Mathematical constants, one definition each.
#ifndef RAILID_CORE_CONSTANTS_H_
#define RAILID_CORE_CONSTANTS_H_

namespace railid {

/// pi, the double nearest to it.
inline constexpr double kPi = 3.14159265358979323846;
/// 2 pi (exact doubling of kPi: 6.283185307179586).
inline constexpr double kTwoPi = 2.0 * kPi;

static_assert(kTwoPi == 6.283185307179586, "2 pi is the double nearest to it");

}  // namespace railid

#endif  // RAILID_CORE_CONSTANTS_H_
