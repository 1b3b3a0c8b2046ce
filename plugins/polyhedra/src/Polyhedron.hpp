// The "polyhedron" shape: a convex polyhedron stored in its principal frame
// at its centre of mass (the kernel keeps principal moments only). A body's
// position is its centre of mass and its orientation that of the principal
// axes; `rotation` and `centre` in the row say where those sit in the frame
// the vertices were given in. The mesh itself lives in the MeshLibrary.
#pragma once

#include "ConvexMesh.hpp"
#include "vedo/DiscreteObjectType.hpp"

namespace vedo::poly {

class Polyhedron : public DiscreteObjectType {
public:
  explicit Polyhedron(const Params&) {}
  static ParamSpecs specs();

  // Row layout. Dims are the hull's extents along the principal axes, sorted
  // (A >= B >= C): B is the size a square sieve opening tests.
  enum {
    Mesh,
    Radius,
    DimA,
    DimB,
    DimC,
    Volume,
    InertiaX,
    InertiaY,
    InertiaZ,
    RotW,
    RotX,
    RotY,
    RotZ,
    CentreX,
    CentreY,
    CentreZ,
    SieveSize, // the smallest square opening it passes (SieveSize.hpp); NaN if not computed
    RowSize
  };
  // What `size` sets: the intermediate principal extent or the sieve size.
  enum class SizeBy { Intermediate, Sieve };

  std::vector<Scalar> shapeRow(const Params& p) const override;
  MassProperties massProperties(const Scalar* row) const override;
  Scalar surfaceDistance(const BodyStore& b, Index body, const Scalar* row,
                         const Vec3& p) const override;
  void bounds(const BodyStore& b, Index body, const Scalar* row, Vec3& lo, Vec3& hi) const override;
  Scalar displaySize(const Scalar* row) const override { return row[Radius]; }
  SurfaceTriangles surfaceTriangles(const Scalar* row, const DrawingRegion&) const override;
  std::vector<std::string> rowNames() const override;

  // The mesh a row refers to.
  static const ConvexMesh& mesh(const Scalar* row);
  // Builds the row for a point cloud (its hull), scaled so that DimB (or the
  // sieve size) = size when size > 0. The sieve size (a few ms of search) is
  // computed when asked or needed for scaling. Exposed for tests and generators.
  static std::vector<Scalar> rowFromPoints(const std::vector<Vec3>& points, Scalar size,
                                           SizeBy by = SizeBy::Intermediate,
                                           bool sieveSize = false);
};

} // namespace vedo::poly
