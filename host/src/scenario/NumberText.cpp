#include "scenario/NumberText.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace vedo::host::scenario {

namespace {
bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

// [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?
bool isDecimal(const std::string& s) {
  std::size_t i = 0, n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t mantissa = 0;
  while (i < n && isDigit(s[i])) ++i, ++mantissa;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && isDigit(s[i])) ++i, ++mantissa;
  }
  if (mantissa == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t exponent = 0;
    while (i < n && isDigit(s[i])) ++i, ++exponent;
    if (exponent == 0) return false;
  }
  return i == n;
}
} // namespace

std::optional<double> parseReal(const std::string& s, bool allowInfinite) {
  if (allowInfinite) {
    for (const char* w : {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"})
      if (s == w) return std::numeric_limits<double>::infinity();
    for (const char* w : {"-.inf", "-.Inf", "-.INF"})
      if (s == w) return -std::numeric_limits<double>::infinity();
  }
  if (!isDecimal(s)) return std::nullopt;
  errno = 0;
  const double v = std::strtod(s.c_str(), nullptr);
  // Overflow to infinity is a typo (1e400), not a request for infinity.
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> parseInteger(const std::string& s) {
  std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  if (i == s.size()) return std::nullopt;
  for (std::size_t k = i; k < s.size(); ++k)
    if (!isDigit(s[k])) return std::nullopt;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), nullptr, 10);
  if (errno == ERANGE) return std::nullopt;
  return v;
}

std::optional<std::uint64_t> parseUnsigned(const std::string& s) {
  if (s.empty()) return std::nullopt;
  for (char c : s)
    if (!isDigit(c)) return std::nullopt;
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), nullptr, 10);
  if (errno == ERANGE) return std::nullopt;
  return std::uint64_t(v);
}

bool isYamlBoolean(const std::string& s) {
  static const std::array<const char*, 22> words{
      "y",    "Y",    "yes",   "Yes",   "YES",   "n",  "N",  "no", "No",  "NO",  "true",
      "True", "TRUE", "false", "False", "FALSE", "on", "On", "ON", "off", "Off", "OFF"};
  for (const char* w : words)
    if (s == w) return true;
  return false;
}

} // namespace vedo::host::scenario
