// The walls' drawings (surfaceTriangles, for the result file and ParaView)
// cover the walls' surfaces: their areas match the analytic ones, exactly
// for flat shapes and within the polygon error (64 segments: the inscribed
// polygon's area falls short by ~ (2 pi / 64)^2 / 6 = 0.16 %) for curved
// ones, and every corner lies on the surface.
#include "Cylinder.hpp"
#include "HoleSurface.hpp"
#include "Plane.hpp"
#include "Plate.hpp"
#include "PlateWithHole.hpp"
#include "RoundedPlate.hpp"
#include "SurfacePoint.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace vedo;
using namespace vedo::walls;

namespace {
Scalar area(const SurfaceTriangles& s) {
  Scalar a = 0;
  for (const auto& t : s.triangles)
    a += 0.5 *
         (s.vertices[t[1]] - s.vertices[t[0]]).cross(s.vertices[t[2]] - s.vertices[t[0]]).norm();
  return a;
}
const Params none;
} // namespace

TEST_CASE("walls: drawings of flat walls have the walls' areas") {
  DrawingRegion region;
  region.centre = Vec3(0.3, -0.2, 0.5);
  region.halfSize = 2;
  const SurfaceTriangles plane = Plane(none).surfaceTriangles(nullptr, region);
  CHECK(area(plane) == Approx(16).epsilon(1e-12));
  for (const Vec3& v : plane.vertices) CHECK(v.z() == 0);
  const Scalar thin[] = {0.3, 0.2, 0.0}, thick[] = {0.3, 0.2, 0.1};
  CHECK(area(Plate(none).surfaceTriangles(thin, region)) == Approx(0.24).epsilon(1e-12));
  CHECK(area(Plate(none).surfaceTriangles(thick, region)) ==
        Approx(2 * (0.6 * 0.4 + 0.6 * 0.1 + 0.4 * 0.1)).epsilon(1e-12));
}

TEST_CASE("walls: drawings of curved walls have the walls' areas within the polygon error") {
  const DrawingRegion region;
  const Scalar R = 0.2, L = 0.3;
  const Scalar outer[] = {R, L, 0}, inner[] = {R, L, 1};
  const Scalar side = 2 * M_PI * R * 2 * L;
  CHECK(area(Cylinder(none).surfaceTriangles(inner, region)) == Approx(side).epsilon(2e-3));
  CHECK(area(Cylinder(none).surfaceTriangles(outer, region)) ==
        Approx(side + 2 * M_PI * R * R).epsilon(2e-3));
  const Scalar a = 0.3, b = 0.2, r = 0.05;
  const Scalar rounded[] = {a, b, r};
  const SurfaceTriangles rp = RoundedPlate(none).surfaceTriangles(rounded, region);
  CHECK(area(rp) ==
        Approx(2 * 4 * a * b + 4 * (a + b) * M_PI * r + 4 * M_PI * r * r).epsilon(4e-3));
  for (const Vec3& v : rp.vertices)
    CHECK(nearestOnBox(v, Vec3(a, b, 0)).distance == Approx(r).epsilon(1e-12));
  const Scalar hole[] = {a, b, 0.0, 0.1}, thickHole[] = {a, b, 0.04, 0.1};
  CHECK(area(PlateWithHole(none).surfaceTriangles(hole, region)) ==
        Approx(4 * a * b - M_PI * 0.01).epsilon(2e-3));
  const SurfaceTriangles th = PlateWithHole(none).surfaceTriangles(thickHole, region);
  CHECK(area(th) ==
        Approx(2 * (4 * a * b - M_PI * 0.01) + 2 * M_PI * 0.1 * 0.04 + 4 * (a + b) * 0.04)
            .epsilon(2e-3));
  for (const Vec3& v : th.vertices)
    CHECK(std::abs(nearestOnHoledPlate(v, Vec3(a, b, 0.02), 0.1).distance) < 1e-12);
}
