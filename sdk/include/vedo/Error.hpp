// Errors the kernel reports to the host. They carry a source location when the
// cause is in the scenario file, so the host can print file:line:column.
#pragma once

#include "vedo/Types.hpp"
#include <stdexcept>
#include <string>
#include <vector>

namespace vedo {

class Error : public std::runtime_error {
public:
  explicit Error(const std::string& msg) : std::runtime_error(msg) {}
};

// A fault in the user's input (scenario, body file, parameters).
class InputError : public Error {
public:
  InputError(SourceLoc loc, const std::string& msg)
      : Error(loc.str() + ": " + msg), loc_(std::move(loc)), msg_(msg) {}
  const SourceLoc& where() const { return loc_; }
  const std::string& message() const { return msg_; }

private:
  SourceLoc loc_;
  std::string msg_;
};

// The simulation itself went wrong (NaN, runaway overlap). Output written so
// far stays valid; the host stops and reports where and when.
class SimulationFault : public Error {
public:
  using Error::Error;
};

// Levenshtein distance, for "did you mean" suggestions.
std::size_t editDistance(const std::string& a, const std::string& b);

// "did you mean 'x'? allowed: a, b, c" for an unknown name.
std::string suggest(const std::string& given, const std::vector<std::string>& allowed);

} // namespace vedo
