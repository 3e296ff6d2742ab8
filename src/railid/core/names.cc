// SPDX-License-Identifier: MIT
#include "railid/core/names.h"

#include <algorithm>
#include <cctype>
#include <cstddef>

namespace railid {

std::string AsciiLower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) {
    return static_cast<char>(std::tolower(c));
  });
  return s;
}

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

// A typo changes at most about a third of a name, and never more than 2.
std::size_t TypoLimit(const std::string& name) {
  return std::max<std::size_t>(1,
                               std::min<std::size_t>(2, (name.size() + 1) / 3));
}

// "a", "a or b", "a, b or c".
std::string Alternatives(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

}  // namespace

std::string ClosestName(const std::string& name,
                        const std::vector<std::string>& candidates) {
  const std::size_t limit = TypoLimit(name);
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

std::string SuggestName(const std::string& name,
                        const std::vector<std::string>& candidates) {
  // Two names run together (exact case): stronger evidence than a typo,
  // "rhoA" is one deletion from rho.
  for (const std::string& a : candidates) {
    if (a.empty() || name.size() <= a.size() || name.rfind(a, 0) != 0) continue;
    const std::string rest = name.substr(a.size());
    for (const std::string& b : candidates) {
      if (b == rest) return a + " and " + b;
    }
  }
  const std::string closest = ClosestName(name, candidates);
  if (!closest.empty()) return closest;
  const std::size_t limit = TypoLimit(name);
  std::size_t best = limit + 1;
  std::vector<std::string> tied;
  for (const std::string& candidate : candidates) {
    const std::size_t d = EditDistance(name, candidate);
    if (d < best) {
      best = d;
      tied.clear();
    }
    if (d == best) tied.push_back(candidate);
  }
  if (tied.empty() || tied.size() > 3) return "";
  return Alternatives(tied);
}

}  // namespace railid
