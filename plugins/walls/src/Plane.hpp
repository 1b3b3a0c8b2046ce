// The "plane" shape: an unbounded plane through the body position whose
// normal is the body's local +z; the solid side is behind the normal.
#pragma once

#include "vedo/DiscreteObjectType.hpp"

namespace vedo::walls {

class Plane : public DiscreteObjectType {
public:
  explicit Plane(const Params&) {}
  static ParamSpecs specs() { return {}; }

  std::vector<Scalar> shapeRow(const Params&) const override { return {}; }
  MassProperties massProperties(const Scalar* row) const override;
  Scalar surfaceDistance(const BodyStore& b, Index body, const Scalar* row,
                         const Vec3& p) const override;
  void bounds(const BodyStore& b, Index body, const Scalar* row, Vec3& lo, Vec3& hi) const override;
  // The row is empty: there is nothing to read a size from.
  Scalar displaySize(const Scalar*) const override { return 0; }
  SurfaceTriangles surfaceTriangles(const Scalar* row, const DrawingRegion& region) const override;
  std::vector<std::string> rowNames() const override { return {}; }

  static Vec3 normal(const Quat& q) { return q * Vec3::UnitZ(); }
};

} // namespace vedo::walls
