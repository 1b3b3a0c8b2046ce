// Strict parsing of numbers written as text, shared by the YAML reader and
// the body-file reader. Stricter than yaml-cpp's as<double>() on purpose:
// no hex, no YAML 1.1 booleans, no trailing junk, so a typo is never a value.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace vedo::host::scenario {

// Decimal real ("1", "-2.5", "1e-4", ".5"); with allowInfinite also the YAML
// spellings ".inf", "-.inf" (for parameters such as an unbounded length).
std::optional<double> parseReal(const std::string& s, bool allowInfinite = false);

// Decimal integer with optional sign, within long long.
std::optional<long long> parseInteger(const std::string& s);

// Decimal unsigned integer within 64 bits (no sign).
std::optional<std::uint64_t> parseUnsigned(const std::string& s);

// The YAML 1.1 words for booleans (yes, No, ON, false, ...): they are what an
// old-style file means by a flag, never a number, so messages name them.
bool isYamlBoolean(const std::string& s);

} // namespace vedo::host::scenario
