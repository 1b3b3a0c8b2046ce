#include "vedo/Error.hpp"

#include <algorithm>

namespace vedo {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string suggest(const std::string& given, const std::vector<std::string>& allowed) {
  std::string out;
  std::size_t best = ~std::size_t(0);
  std::vector<std::string> close;
  for (const auto& a : allowed) {
    const std::size_t d = editDistance(given, a);
    if (d < best) {
      best = d;
      close.assign(1, a);
    } else if (d == best) {
      close.push_back(a);
    }
  }
  // Only suggest names that are plausibly a typo of what was given.
  if (!close.empty() && best <= std::max<std::size_t>(2, given.size() / 3)) {
    out += "did you mean ";
    for (std::size_t k = 0; k < close.size(); ++k) out += (k ? " or '" : "'") + close[k] + "'";
    out += "? ";
  }
  out += "allowed: ";
  if (allowed.empty()) out += "(none)";
  for (std::size_t k = 0; k < allowed.size(); ++k) out += (k ? ", " : "") + allowed[k];
  return out;
}

} // namespace vedo
