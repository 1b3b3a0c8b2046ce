// Declared parameters of everything a plugin registers. The declaration
// documents the name (`vedo-sim plugins`) and lets the kernel reject unknown
// or out-of-range values with the allowed range in the message.
#pragma once

#include "vedo/Types.hpp"
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace vedo {

// The enumerator Scalar names the kind, not the type vedo::Scalar; GCC's
// -Wshadow flags that harmless overlap, so it is silenced here only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
enum class ParamKind { Scalar, Vector, Text };
#pragma GCC diagnostic pop

struct ParamSpec {
  std::string name;
  ParamKind kind = ParamKind::Scalar;
  std::string unit;        // SI unit, "-" for dimensionless
  std::string description; // one line
  bool required = false;
  double defaultValue = 0.0; // for Scalar
  Vec3 defaultVector = Vec3::Zero();
  std::string defaultText;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool minExclusive = false;
  // +inf is a value only where the parameter says so (an unbounded length);
  // elsewhere a non-finite number is refused, whatever the range.
  bool allowInfinite = false;
  std::vector<std::string> choices; // for Text; empty = free text

  std::string rangeText() const;
};

// Fluent helpers so that plugin code reads like a table.
ParamSpec scalarParam(std::string name, std::string unit, double def, double min, double max,
                      std::string description);
ParamSpec requiredScalar(std::string name, std::string unit, double min, double max,
                         std::string description);
ParamSpec vectorParam(std::string name, std::string unit, Vec3 def, std::string description);
ParamSpec textParam(std::string name, std::string def, std::vector<std::string> choices,
                    std::string description);
ParamSpec requiredText(std::string name, std::string description); // free text
// The same spec with its minimum excluded (a stiffness, a radius: > 0).
inline ParamSpec exclusiveMin(ParamSpec s) {
  s.minExclusive = true;
  return s;
}

using ParamSpecs = std::vector<ParamSpec>;

// A value as read from the scenario, before validation.
struct RawParam {
  ParamKind kind = ParamKind::Scalar;
  double scalar = 0.0;
  Vec3 vector = Vec3::Zero();
  std::string text;
  SourceLoc loc;
};
using RawParams = std::map<std::string, RawParam>;

// Where to report `message`, an error a plugin raised about these parameters
// without a location: the first parameter whose name it mentions, else
// `fallback` (the block).
SourceLoc locationFor(const RawParams& raw, const std::string& message, const SourceLoc& fallback);

// Validated parameters: every declared name present (defaults filled in).
class Params {
public:
  Params() = default;
  // Checks raw against specs: unknown names, kinds, ranges, required ones.
  // `where` locates the parameter block itself (for missing names).
  static Params validate(const ParamSpecs& specs, const RawParams& raw, const SourceLoc& where,
                         const std::string& owner);

  double scalar(const std::string& name) const;
  const Vec3& vector(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  bool given(const std::string& name) const; // set explicitly in the scenario
  SourceLoc loc(const std::string& name) const;
  // The parameter block itself (for a message about a missing combination).
  const SourceLoc& where() const { return where_; }

private:
  SourceLoc where_;
  std::map<std::string, double> scalars_;
  std::map<std::string, Vec3> vectors_;
  std::map<std::string, std::string> texts_;
  std::map<std::string, SourceLoc> given_;
};

} // namespace vedo
