// The "cylinder" shape: radius R, half length L along the body's local z.
// side=outer: spheres touch the outside (bars, rollers), caps included;
// side=inner: spheres live inside the open tube (drums, containers).
#pragma once

#include "vedo/DiscreteObjectType.hpp"

namespace vedo::walls {

class Cylinder : public DiscreteObjectType {
public:
  explicit Cylinder(const Params&) {}
  static ParamSpecs specs();

  // Row layout; Inner is 1 for side=inner, 0 for side=outer.
  enum { Radius, HalfLength, Inner, RowSize };

  std::vector<Scalar> shapeRow(const Params& p) const override;
  MassProperties massProperties(const Scalar* row) const override;
  Scalar surfaceDistance(const BodyStore& b, Index body, const Scalar* row,
                         const Vec3& p) const override;
  void bounds(const BodyStore& b, Index body, const Scalar* row, Vec3& lo, Vec3& hi) const override;
  SurfaceTriangles surfaceTriangles(const Scalar* row, const DrawingRegion& region) const override;
  std::vector<std::string> rowNames() const override { return {"radius", "half_length", "inner"}; }

  static bool inner(const Scalar* row) { return row[Inner] != 0; }
};

} // namespace vedo::walls
