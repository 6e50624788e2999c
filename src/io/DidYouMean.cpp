// DidYouMean: the nearest valid name to a misspelt one (edit distance with swaps), for the
// suggestions in the messages about unknown keys, choices, kernels and physics terms.
#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "sph/io/Params.hpp"

namespace sph {
namespace {

/// Optimal-string-alignment distance (Levenshtein plus swaps of neighbours), case-insensitive.
std::size_t editDistance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
  auto low = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = low(a[i - 1]) == low(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && low(a[i - 1]) == low(b[j - 2]) && low(a[i - 2]) == low(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

}  // namespace

std::string nearestName(const std::string& word, const std::vector<std::string>& valid) {
  std::string best;
  std::size_t bestDistance = 0;
  for (const auto& v : valid) {
    if (v == word) continue;
    const std::size_t d = editDistance(word, v);
    const std::size_t limit = std::max<std::size_t>(1, std::max(word.size(), v.size()) / 3);
    if (d > limit || d >= word.size()) continue;
    if (best.empty() || d < bestDistance) {
      best = v;
      bestDistance = d;
    }
  }
  return best;
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& valid) {
  const std::string near = nearestName(word, valid);
  return near.empty() ? std::string() : "; did you mean '" + near + "'?";
}

}  // namespace sph
