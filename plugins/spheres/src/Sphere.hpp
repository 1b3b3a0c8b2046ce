// The "sphere" shape. Its row is {radius}; the bounding radius the kernel keeps
// in BodyStore::radius equals the sphere radius, which detectors rely on.
#pragma once

#include "vedo/DiscreteObjectType.hpp"

namespace vedo::spheres {

class Sphere : public DiscreteObjectType {
public:
  explicit Sphere(const Params&) {}
  static ParamSpecs specs();

  std::vector<Scalar> shapeRow(const Params& p) const override;
  MassProperties massProperties(const Scalar* row) const override;
  Scalar surfaceDistance(const BodyStore& b, Index body, const Scalar* row,
                         const Vec3& p) const override;
  std::vector<std::string> rowNames() const override { return {"radius"}; }
};

} // namespace vedo::spheres
