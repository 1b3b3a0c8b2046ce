// The `materials:` section: bulk properties per material and contact
// properties per material pair, from which the laws of an interaction take
// their parameters (the pair's effective moduli by the mixing rules of
// vedo/law/Mixing.hpp, and the pair's restitution, friction, ...).
#pragma once

#include "vedo/Error.hpp"
#include "vedo/Params.hpp"
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vedo::host::scenario {

struct Material {
  std::string name;
  Scalar youngsModulus = 0, poissonRatio = 0;
  std::optional<Scalar> density;
  SourceLoc loc, youngsLoc, poissonLoc, densityLoc;
};

// Keys of a pair entry besides `between`, passed to a law that declares them.
struct MaterialPair {
  std::string a, b;
  RawParams values;
  SourceLoc loc;
};

struct Materials {
  std::vector<Material> list;
  std::vector<MaterialPair> pairs;
  const Material* find(const std::string& name) const {
    for (const auto& m : list)
      if (m.name == name) return &m;
    return nullptr;
  }
  const MaterialPair* pair(const std::string& a, const std::string& b) const {
    for (const auto& p : pairs)
      if ((p.a == a && p.b == b) || (p.a == b && p.b == a)) return &p;
    return nullptr;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& m : list) n.push_back(m.name);
    return n;
  }
};

// The contact properties a pair entry may give (what the laws declare).
inline const std::vector<std::string>& pairKeys() {
  static const std::vector<std::string> k{"restitution",           "friction",
                                          "rolling_friction",      "rolling_stiffness",
                                          "rolling_damping_ratio", "cohesion_energy_density",
                                          "surface_tension",       "contact_angle",
                                          "liquid_volume"};
  return k;
}

} // namespace vedo::host::scenario
