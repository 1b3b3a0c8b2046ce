#include "vedo/DOWorld.hpp"

#include <algorithm>

namespace vedo {

std::vector<std::string> DOWorld::groups() const {
  std::vector<std::string> g;
  for (const auto& m : models)
    if (std::find(g.begin(), g.end(), m.group) == g.end()) g.push_back(m.group);
  return g;
}

int DOWorld::modelIndex(const std::string& name) const {
  for (std::size_t k = 0; k < models.size(); ++k)
    if (models[k].name == name) return int(k);
  return -1;
}

} // namespace vedo
