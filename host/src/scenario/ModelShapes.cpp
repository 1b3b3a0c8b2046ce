#include "scenario/ModelShapes.hpp"

#include "vedo/Error.hpp"
#include <cmath>

namespace vedo::host::scenario {

const MassProperties& ModelShapes::of(const DOModel& model) {
  if (auto it = cache_.find(model.name); it != cache_.end()) return it->second;
  const auto& factory = registry_.shape(model.shape, model.shapeLoc);
  const std::string owner = "shape '" + model.shape + "' of model '" + model.name + "'";
  const Params params = Params::validate(factory.params, model.shapeParams, model.loc, owner);
  if (!factory.make)
    throw Error("shape '" + model.shape + "' (plugin '" + factory.plugin + "') has no factory");
  try {
    const auto type = factory.make(params);
    const std::vector<Scalar> row = type->shapeRow(params);
    return cache_.emplace(model.name, type->massProperties(row.data())).first->second;
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    // A shape's own check ("sphere: radius must be positive"): at the value.
    throw InputError(locationFor(model.shapeParams, e.what(), model.loc), e.what());
  }
}

Scalar ModelShapes::boundingRadius(const DOModel& model, const SourceLoc& at) {
  const MassProperties& mp = of(model);
  if (!std::isfinite(mp.boundingRadius) || !(mp.boundingRadius > 0))
    throw InputError(at, "model '" + model.name + "' (shape '" + model.shape +
                             "') has no finite bounding radius; only bounded shapes can be "
                             "placed by generators or body files");
  return mp.boundingRadius;
}

} // namespace vedo::host::scenario
