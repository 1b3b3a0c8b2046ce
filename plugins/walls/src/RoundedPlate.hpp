// The "rounded-plate" shape: a rectangle of half sides half_length_x and
// half_length_y in the body's local x-y plane swept by a sphere of `radius`,
// i.e. a slab 2 radius thick whose edges are half cylinders and whose corners
// are quarter spheres. Its surface is at `radius` from the rectangle.
#pragma once

#include "vedo/DiscreteObjectType.hpp"

namespace vedo::walls {

class RoundedPlate : public DiscreteObjectType {
public:
  explicit RoundedPlate(const Params&) {}
  static ParamSpecs specs();

  // Row layout.
  enum { HalfX, HalfY, Radius, RowSize };

  std::vector<Scalar> shapeRow(const Params& p) const override;
  MassProperties massProperties(const Scalar* row) const override;
  Scalar surfaceDistance(const BodyStore& b, Index body, const Scalar* row,
                         const Vec3& p) const override;
  void bounds(const BodyStore& b, Index body, const Scalar* row, Vec3& lo, Vec3& hi) const override;
  SurfaceTriangles surfaceTriangles(const Scalar* row, const DrawingRegion& region) const override;
  std::vector<std::string> rowNames() const override {
    return {"half_length_x", "half_length_y", "radius"};
  }

  // The swept rectangle, as a box of zero thickness.
  static Vec3 core(const Scalar* row) { return Vec3(row[HalfX], row[HalfY], 0.0); }
};

} // namespace vedo::walls
