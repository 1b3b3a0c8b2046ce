// The polyhedron's faces as triangles (a fan per convex face) in its own
// frame, for the result file and ParaView.
#include "Polyhedron.hpp"

namespace vedo::poly {

SurfaceTriangles Polyhedron::surfaceTriangles(const Scalar* row, const DrawingRegion&) const {
  const ConvexMesh& m = mesh(row);
  SurfaceTriangles s;
  s.vertices = m.vertices;
  for (const auto& f : m.faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k)
      s.triangles.push_back({Index(f[0]), Index(f[k]), Index(f[k + 1])});
  return s;
}

} // namespace vedo::poly
