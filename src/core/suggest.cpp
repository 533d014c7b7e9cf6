#include "core/suggest.h"

#include <algorithm>

namespace gs {

int editDistance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = int(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = int(j);
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string closest(const std::string& got, const std::vector<std::string>& candidates) {
  // Long inputs (a pasted line, fuzz data) are not typos of a name: skip the O(n m) work.
  if (got.empty() || got.size() > 200) return "";
  const int limit = std::max(1, std::min(3, int(got.size()) / 3));
  std::string best;
  int bestD = limit + 1;
  for (const std::string& c : candidates) {
    const int d = editDistance(got, c);
    if (d < bestD) bestD = d, best = c;
  }
  if (!best.empty()) return best;
  // A name without its unit (vehicle_speed for vehicle_speed_kmh): the shortest candidate that is
  // the name plus an underscored suffix.
  for (const std::string& c : candidates)
    if (c.size() > got.size() + 1 && c.compare(0, got.size(), got) == 0 && c[got.size()] == '_' &&
        (best.empty() || c.size() < best.size()))
      best = c;
  return best;
}

std::string didYouMean(const std::string& got, const std::vector<std::string>& candidates) {
  const std::string c = closest(got, candidates);
  return c.empty() ? "" : "; did you mean " + c + "?";
}

}  // namespace gs
