// Mass properties of a model's shape, made through the shape plugin's own
// factory: the reader needs them to tell bounded shapes (which need a
// density) from unbounded ones, and for the radii of generated bodies.
#pragma once

#include "vedo/DOWorld.hpp"
#include "vedo/Registry.hpp"
#include <map>

namespace vedo::host::scenario {

class ModelShapes {
public:
  explicit ModelShapes(const Registry& registry) : registry_(registry) {}
  // Validates the model's shape parameters (errors point at their values).
  const MassProperties& of(const DOModel& model);
  // Finite bounding radius, or an InputError at `at` naming the model.
  Scalar boundingRadius(const DOModel& model, const SourceLoc& at);

private:
  const Registry& registry_;
  std::map<std::string, MassProperties> cache_; // by model name
};

} // namespace vedo::host::scenario
