// The "plate-with-hole" shape: a plate (see Plate.hpp: a rectangle in the
// local x-y plane, optionally thick) with a circular hole of hole_radius
// centred on the body position (funnel outlets, openings). Its row extends
// the plate's, so the plate's bounds serve it unchanged.
#pragma once

#include "Plate.hpp"

namespace vedo::walls {

class PlateWithHole : public Plate {
public:
  explicit PlateWithHole(const Params& p) : Plate(p) {}
  static ParamSpecs specs();

  // Row layout: the plate's, then the hole.
  enum { HoleRadius = Plate::RowSize, RowSize };

  std::vector<Scalar> shapeRow(const Params& p) const override;
  MassProperties massProperties(const Scalar* row) const override;
  Scalar surfaceDistance(const BodyStore& b, Index body, const Scalar* row,
                         const Vec3& p) const override;
  SurfaceTriangles surfaceTriangles(const Scalar* row, const DrawingRegion& region) const override;
  std::vector<std::string> rowNames() const override;
};

} // namespace vedo::walls
