// The "mesh" shape: a triangle surface read from an STL (binary or ASCII)
// or Wavefront OBJ file, its coordinates times `scale` in the body frame, so
// the body's position and orientation place the file's origin and axes. A
// surface has no volume and so no mass: a mesh is fixed or prescribed
// (translating, turning: drums, mixer blades). Both sides of every triangle
// are solid to a sphere (see MeshContacts.hpp).
#pragma once

#include "TriangleMesh.hpp"
#include "vedo/DiscreteObjectType.hpp"

namespace vedo::meshes {

class Mesh : public DiscreteObjectType {
public:
  explicit Mesh(const Params&) {}
  static ParamSpecs specs();

  // Row layout: the mesh's index in the MeshLibrary, and for the output
  // table the scale and the triangle count.
  enum { Library, Scale, Triangles, RowSize };

  std::vector<Scalar> shapeRow(const Params& p) const override;
  MassProperties massProperties(const Scalar* row) const override;
  bool surfaceWithin(const BodyStore& b, Index body, const Scalar* row, const Vec3& p,
                     Scalar reach) const override;
  Scalar surfaceDistance(const BodyStore& b, Index body, const Scalar* row,
                         const Vec3& p) const override;
  void bounds(const BodyStore& b, Index body, const Scalar* row, Vec3& lo, Vec3& hi) const override;
  Scalar displaySize(const Scalar* row) const override;
  SurfaceTriangles surfaceTriangles(const Scalar* row, const DrawingRegion&) const override;
  std::vector<std::string> rowNames() const override { return {"mesh", "scale", "triangles"}; }

  static const TriangleMesh& mesh(const Scalar* row);
};

} // namespace vedo::meshes
