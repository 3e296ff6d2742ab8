// SPDX-License-Identifier: MIT
#include "railid/core/names.h"

#include <algorithm>
#include <cctype>
#include <cstddef>

namespace railid {
namespace {

// Optimal-string-alignment distance of the lower-cased ASCII strings.
std::size_t EditDistance(const std::string& a, const std::string& b) {
  auto lower = [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  };
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1,
                                          std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] =
          std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1])) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

}  // namespace

std::string ClosestName(const std::string& name,
                        const std::vector<std::string>& candidates) {
  // A typo changes at most about a third of a name, and never more than 2.
  const std::size_t limit =
      std::max<std::size_t>(1, std::min<std::size_t>(2, (name.size() + 1) / 3));
  std::string best;
  std::size_t best_distance = limit + 1;
  bool unique = false;
  for (const std::string& candidate : candidates) {
    const std::size_t d = EditDistance(name, candidate);
    if (d < best_distance) {
      best = candidate;
      best_distance = d;
      unique = true;
    } else if (d == best_distance) {
      unique = false;
    }
  }
  return unique ? best : "";
}

}  // namespace railid
