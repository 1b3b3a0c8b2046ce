#include "vedo/Params.hpp"

#include "vedo/Error.hpp"

#include <cctype>
#include <cmath>
#include <sstream>

namespace vedo {

namespace {
std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
const char* kindName(ParamKind k) {
  switch (k) {
  case ParamKind::Scalar:
    return "a number";
  case ParamKind::Vector:
    return "a vector of 3 numbers";
  case ParamKind::Text:
    return "a name";
  }
  return "?";
}
} // namespace

std::string ParamSpec::rangeText() const {
  if (kind == ParamKind::Vector) return "any 3-vector";
  if (kind == ParamKind::Text) {
    if (choices.empty()) return "any text";
    std::string s = "one of";
    for (auto& c : choices) s += " " + c;
    return s;
  }
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (lo && hi) return std::string(minExclusive ? "(" : "[") + num(min) + ", " + num(max) + "]";
  if (lo) return std::string(minExclusive ? "> " : ">= ") + num(min);
  if (hi) return "<= " + num(max);
  return "any number";
}

ParamSpec scalarParam(std::string name, std::string unit, double def, double min, double max,
                      std::string description) {
  ParamSpec s;
  s.name = std::move(name);
  s.unit = std::move(unit);
  s.defaultValue = def;
  s.min = min;
  s.max = max;
  s.description = std::move(description);
  return s;
}

ParamSpec requiredScalar(std::string name, std::string unit, double min, double max,
                         std::string description) {
  ParamSpec s =
      scalarParam(std::move(name), std::move(unit), 0.0, min, max, std::move(description));
  s.required = true;
  return s;
}

ParamSpec vectorParam(std::string name, std::string unit, Vec3 def, std::string description) {
  ParamSpec s;
  s.name = std::move(name);
  s.kind = ParamKind::Vector;
  s.unit = std::move(unit);
  s.defaultVector = def;
  s.description = std::move(description);
  return s;
}

ParamSpec textParam(std::string name, std::string def, std::vector<std::string> choices,
                    std::string description) {
  ParamSpec s;
  s.name = std::move(name);
  s.kind = ParamKind::Text;
  s.unit = "-";
  s.defaultText = std::move(def);
  s.choices = std::move(choices);
  s.description = std::move(description);
  return s;
}

Params Params::validate(const ParamSpecs& specs, const RawParams& raw, const SourceLoc& where,
                        const std::string& owner) {
  Params p;
  p.where_ = where;
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);
  for (const auto& [name, value] : raw) {
    bool known = false;
    for (const auto& s : specs) known = known || s.name == name;
    if (!known)
      throw InputError(value.loc, "unknown parameter '" + name + "' for " + owner + "; " +
                                      suggest(name, names));
  }
  for (const auto& s : specs) {
    auto it = raw.find(s.name);
    if (it == raw.end()) {
      if (s.required)
        throw InputError(where, owner + " needs parameter '" + s.name + "' (" + s.description +
                                    ", " + s.unit + ", " + s.rangeText() + ")");
      if (s.kind == ParamKind::Scalar) p.scalars_[s.name] = s.defaultValue;
      if (s.kind == ParamKind::Vector) p.vectors_[s.name] = s.defaultVector;
      if (s.kind == ParamKind::Text) p.texts_[s.name] = s.defaultText;
      continue;
    }
    const RawParam& v = it->second;
    if (v.kind != s.kind)
      throw InputError(v.loc,
                       "parameter '" + s.name + "' of " + owner + " must be " + kindName(s.kind));
    p.given_[s.name] = v.loc;
    if (s.kind == ParamKind::Scalar) {
      const double x = v.scalar;
      const bool below = s.minExclusive ? !(x > s.min) : !(x >= s.min);
      if (!std::isfinite(x) && !(s.allowInfinite && std::isinf(x) && std::isinf(s.max) && x > 0))
        throw InputError(v.loc, "parameter '" + s.name + "' of " + owner + " = " + num(x) +
                                    " must be a finite number; allowed " + s.rangeText() +
                                    (s.unit.empty() || s.unit == "-" ? "" : " " + s.unit));
      if (below || x > s.max)
        throw InputError(v.loc, "parameter '" + s.name + "' of " + owner + " = " + num(x) +
                                    " is out of range; allowed " + s.rangeText() +
                                    (s.unit.empty() || s.unit == "-" ? "" : " " + s.unit));
      p.scalars_[s.name] = x;
    } else if (s.kind == ParamKind::Vector) {
      if (!v.vector.allFinite())
        throw InputError(v.loc, "parameter '" + s.name + "' of " + owner + " must be finite");
      p.vectors_[s.name] = v.vector;
    } else {
      if (!s.choices.empty()) {
        bool ok = false;
        for (auto& c : s.choices) ok = ok || c == v.text;
        if (!ok)
          throw InputError(v.loc, "parameter '" + s.name + "' of " + owner + " = '" + v.text +
                                      "' is not allowed; " + suggest(v.text, s.choices));
      }
      p.texts_[s.name] = v.text;
    }
  }
  return p;
}

double Params::scalar(const std::string& name) const {
  auto it = scalars_.find(name);
  if (it == scalars_.end()) throw Error("internal: undeclared scalar parameter '" + name + "'");
  return it->second;
}
const Vec3& Params::vector(const std::string& name) const {
  auto it = vectors_.find(name);
  if (it == vectors_.end()) throw Error("internal: undeclared vector parameter '" + name + "'");
  return it->second;
}
const std::string& Params::text(const std::string& name) const {
  auto it = texts_.find(name);
  if (it == texts_.end()) throw Error("internal: undeclared text parameter '" + name + "'");
  return it->second;
}
bool Params::given(const std::string& name) const {
  return given_.count(name) != 0;
}
SourceLoc Params::loc(const std::string& name) const {
  auto it = given_.find(name);
  return it == given_.end() ? SourceLoc{} : it->second;
}

SourceLoc locationFor(const RawParams& raw, const std::string& message, const SourceLoc& fallback) {
  std::size_t best = std::string::npos;
  SourceLoc at = fallback;
  const auto word = [](char ch) { return std::isalnum((unsigned char)ch) || ch == '_'; };
  for (const auto& [name, value] : raw)
    for (std::size_t p = message.find(name); p != std::string::npos;
         p = message.find(name, p + 1)) {
      const std::size_t end = p + name.size();
      if ((p > 0 && word(message[p - 1])) || (end < message.size() && word(message[end]))) continue;
      if (p < best && value.loc.line > 0) best = p, at = value.loc;
      break;
    }
  return at;
}

ParamSpec requiredText(std::string name, std::string description) {
  ParamSpec s = textParam(std::move(name), "", {}, std::move(description));
  s.required = true;
  return s;
}

} // namespace vedo
