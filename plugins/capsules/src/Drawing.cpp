// The capsule's surface as triangles in its own frame, for the result file
// and ParaView: two hemispheres of kSegments segments around, joined by the
// cylinder between them. A drawing, not contact geometry.
#include "Capsule.hpp"
#include <cmath>

namespace vedo::capsules {

SurfaceTriangles Capsule::surfaceTriangles(const Scalar* row, const DrawingRegion&) const {
  constexpr int kSegments = 32, kLat = 8; // latitudes per hemisphere
  const Scalar r = row[Radius], L = row[HalfLength];
  SurfaceTriangles s;
  // Rings from the top pole (i = 0) to the bottom one (i = 2 kLat); the
  // equator is doubled, once on each hemisphere, which makes the cylinder.
  std::vector<std::vector<Index>> rings;
  for (int i = 0; i <= 2 * kLat + 1; ++i) {
    const int lat = i <= kLat ? i : i - 1;
    const Scalar th = M_PI / 2 * lat / kLat, z = (i <= kLat ? L : -L) + r * std::cos(th);
    std::vector<Index> ring;
    for (int k = 0; k < kSegments; ++k) {
      const Scalar ph = 2 * M_PI * k / kSegments;
      s.vertices.push_back(
          Vec3(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), z));
      ring.push_back(Index(s.vertices.size() - 1));
    }
    rings.push_back(ring);
  }
  for (std::size_t i = 0; i + 1 < rings.size(); ++i)
    for (int k = 0; k < kSegments; ++k) {
      const std::size_t a = std::size_t(k), b = std::size_t((k + 1) % kSegments);
      // The pole rings are points: one triangle there, two elsewhere.
      if (i > 0) s.triangles.push_back({rings[i][a], rings[i + 1][a], rings[i][b]});
      if (i + 2 < rings.size())
        s.triangles.push_back({rings[i][b], rings[i + 1][a], rings[i + 1][b]});
    }
  return s;
}

} // namespace vedo::capsules
