// The "plate" shape: a rectangle in the body's local x-y plane (normal local
// +z), optionally with a thickness, which makes it a thin box.
#pragma once

#include "vedo/DiscreteObjectType.hpp"

namespace vedo::walls {

class Plate : public DiscreteObjectType {
public:
  explicit Plate(const Params&) {}
  static ParamSpecs specs();

  // Row layout.
  enum { HalfX, HalfY, Thickness, RowSize };

  std::vector<Scalar> shapeRow(const Params& p) const override;
  MassProperties massProperties(const Scalar* row) const override;
  Scalar surfaceDistance(const BodyStore& b, Index body, const Scalar* row,
                         const Vec3& p) const override;
  void bounds(const BodyStore& b, Index body, const Scalar* row, Vec3& lo, Vec3& hi) const override;
  SurfaceTriangles surfaceTriangles(const Scalar* row, const DrawingRegion& region) const override;
  std::vector<std::string> rowNames() const override {
    return {"half_length_x", "half_length_y", "thickness"};
  }

  static Vec3 halfExtents(const Scalar* row) {
    return Vec3(row[HalfX], row[HalfY], 0.5 * row[Thickness]);
  }
};

} // namespace vedo::walls
