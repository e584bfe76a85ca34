#include "input/nearest_name.h"

#include <algorithm>

#include "exact/input_error.h"

namespace pbound {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  // d[i][j]: distance between the first i characters of a and the first j of b.
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string nearest_name(const std::string& typed, const std::vector<std::string>& candidates) {
  if (typed.size() > 64) return "";  // not a typo of a name; keeps the cost bounded
  std::string best;
  std::size_t best_distance = 0;
  for (const auto& c : candidates) {
    if (c == typed) continue;
    const std::size_t d = edit_distance(typed, c);
    const std::size_t longer = std::max(typed.size(), c.size());
    if (d > 3 || 3 * d > longer) continue;
    if (best.empty() || d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

std::string did_you_mean(const std::string& typed, const std::vector<std::string>& candidates) {
  const std::string n = nearest_name(typed, candidates);
  return n.empty() ? "" : " (did you mean '" + echo_input(n) + "'?)";
}

}  // namespace pbound
