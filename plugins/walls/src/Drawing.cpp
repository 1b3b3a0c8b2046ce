// The walls' surfaces as triangles in their own frames, for the result file
// and ParaView (DiscreteObjectType::surfaceTriangles). Curved parts are drawn
// with kSegments segments around a full turn: drawings, not contact geometry.
#include "Cylinder.hpp"
#include "Plane.hpp"
#include "Plate.hpp"
#include "PlateWithHole.hpp"
#include "RoundedPlate.hpp"
#include <algorithm>
#include <cmath>

namespace vedo::walls {

namespace {

constexpr int kSegments = 64;

struct Drawing {
  SurfaceTriangles s;
  Index add(const Vec3& v) {
    s.vertices.push_back(v);
    return Index(s.vertices.size() - 1);
  }
  void tri(Index a, Index b, Index c) { s.triangles.push_back({a, b, c}); }
  void quad(Index a, Index b, Index c, Index d) {
    tri(a, b, c);
    tri(a, c, d);
  }
  // Quads between two closed rings of equal length.
  void strip(const std::vector<Index>& a, const std::vector<Index>& b) {
    for (std::size_t k = 0; k < a.size(); ++k) {
      const std::size_t n = (k + 1) % a.size();
      quad(a[k], a[n], b[n], b[k]);
    }
  }
  // A fan closing a ring about a centre point.
  void fan(const std::vector<Index>& ring, const Vec3& centre) {
    const Index c = add(centre);
    for (std::size_t k = 0; k < ring.size(); ++k) tri(c, ring[k], ring[(k + 1) % ring.size()]);
  }
  std::vector<Index> circle(Scalar R, Scalar z) {
    std::vector<Index> ring;
    for (int k = 0; k < kSegments; ++k) {
      const Scalar a = 2 * M_PI * k / kSegments;
      ring.push_back(add(Vec3(R * std::cos(a), R * std::sin(a), z)));
    }
    return ring;
  }
  // The box of half extents h; a rectangle when h.z() is 0.
  void box(const Vec3& h) {
    if (h.z() == 0) {
      quad(add(Vec3(-h.x(), -h.y(), 0)), add(Vec3(h.x(), -h.y(), 0)), add(Vec3(h.x(), h.y(), 0)),
           add(Vec3(-h.x(), h.y(), 0)));
      return;
    }
    std::vector<Index> lo, hi;
    for (const Vec3& c : {Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(1, 1, 0), Vec3(-1, 1, 0)}) {
      lo.push_back(add(Vec3(c.x() * h.x(), c.y() * h.y(), -h.z())));
      hi.push_back(add(Vec3(c.x() * h.x(), c.y() * h.y(), h.z())));
    }
    strip(lo, hi);
    quad(lo[3], lo[2], lo[1], lo[0]);
    quad(hi[0], hi[1], hi[2], hi[3]);
  }
};

} // namespace

SurfaceTriangles Plane::surfaceTriangles(const Scalar*, const DrawingRegion& region) const {
  // The square of the region's size about the region's centre, in the plane.
  Drawing d;
  const Scalar h = region.halfSize;
  const Vec3 c(region.centre.x(), region.centre.y(), 0);
  d.quad(d.add(c + Vec3(-h, -h, 0)), d.add(c + Vec3(h, -h, 0)), d.add(c + Vec3(h, h, 0)),
         d.add(c + Vec3(-h, h, 0)));
  return std::move(d.s);
}

SurfaceTriangles Plate::surfaceTriangles(const Scalar* row, const DrawingRegion&) const {
  Drawing d;
  d.box(halfExtents(row));
  return std::move(d.s);
}

SurfaceTriangles Cylinder::surfaceTriangles(const Scalar* row, const DrawingRegion&) const {
  Drawing d;
  const Scalar R = row[Radius], L = row[HalfLength];
  const std::vector<Index> lo = d.circle(R, -L), hi = d.circle(R, L);
  d.strip(lo, hi);
  if (!inner(row)) { // a tube has no caps
    d.fan(hi, Vec3(0, 0, L));
    std::vector<Index> rev(lo.rbegin(), lo.rend());
    d.fan(rev, Vec3(0, 0, -L));
  }
  return std::move(d.s);
}

SurfaceTriangles RoundedPlate::surfaceTriangles(const Scalar* row, const DrawingRegion&) const {
  // A sphere of the sweeping radius split into its four quadrants about z,
  // each moved out to its corner of the rectangle; the gaps between
  // quadrants are the rounded edges and, at the poles, the flat faces.
  Drawing d;
  const Scalar r = row[Radius], hx = row[HalfX], hy = row[HalfY];
  constexpr int lat = 16, lon = kSegments / 4;
  std::vector<std::vector<Index>> seamStart(4), seamEnd(4);
  for (int q = 0; q < 4; ++q) {
    const Vec3 corner((q == 0 || q == 3) ? hx : -hx, q < 2 ? hy : -hy, 0);
    std::vector<std::vector<Index>> grid(lat + 1, std::vector<Index>(lon + 1));
    for (int i = 0; i <= lat; ++i)
      for (int j = 0; j <= lon; ++j) {
        const Scalar th = M_PI * i / lat, ph = M_PI / 2 * (q + Scalar(j) / lon);
        const Vec3 n(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
        grid[std::size_t(i)][std::size_t(j)] = d.add(corner + r * n);
      }
    for (int i = 0; i < lat; ++i)
      for (int j = 0; j < lon; ++j)
        d.quad(grid[std::size_t(i)][std::size_t(j)], grid[std::size_t(i + 1)][std::size_t(j)],
               grid[std::size_t(i + 1)][std::size_t(j + 1)],
               grid[std::size_t(i)][std::size_t(j + 1)]);
    for (int i = 0; i <= lat; ++i) {
      seamStart[std::size_t(q)].push_back(grid[std::size_t(i)][0]);
      seamEnd[std::size_t(q)].push_back(grid[std::size_t(i)][std::size_t(lon)]);
    }
  }
  for (int q = 0; q < 4; ++q) {
    const auto &a = seamEnd[std::size_t(q)], &b = seamStart[std::size_t((q + 1) % 4)];
    for (int i = 0; i < lat; ++i)
      d.quad(a[std::size_t(i)], a[std::size_t(i + 1)], b[std::size_t(i + 1)], b[std::size_t(i)]);
  }
  // The flat faces between the four pole points.
  d.quad(seamStart[0][0], seamStart[1][0], seamStart[2][0], seamStart[3][0]);
  d.quad(seamStart[3][lat], seamStart[2][lat], seamStart[1][lat], seamStart[0][lat]);
  return std::move(d.s);
}

SurfaceTriangles PlateWithHole::surfaceTriangles(const Scalar* row, const DrawingRegion&) const {
  // Rays from the axis (the segments and the four corners): the hole's
  // circle and the rectangle's outline meet each ray once.
  Drawing d;
  const Scalar hx = row[HalfX], hy = row[HalfY], R = row[HoleRadius], t = 0.5 * row[Thickness];
  std::vector<Scalar> angles;
  for (int k = 0; k < kSegments; ++k) angles.push_back(2 * M_PI * k / kSegments);
  for (const Scalar a :
       {std::atan2(hy, hx), std::atan2(hy, -hx), std::atan2(-hy, -hx), std::atan2(-hy, hx)})
    angles.push_back(a < 0 ? a + 2 * M_PI : a);
  std::sort(angles.begin(), angles.end());
  auto rings = [&](Scalar z, std::vector<Index>& in, std::vector<Index>& out) {
    for (const Scalar a : angles) {
      const Vec3 e(std::cos(a), std::sin(a), 0);
      const Scalar reach = std::min(std::abs(e.x()) > 0 ? hx / std::abs(e.x()) : INFINITY,
                                    std::abs(e.y()) > 0 ? hy / std::abs(e.y()) : INFINITY);
      in.push_back(d.add(R * e + Vec3(0, 0, z)));
      out.push_back(d.add(reach * e + Vec3(0, 0, z)));
    }
  };
  std::vector<Index> inTop, outTop;
  rings(t, inTop, outTop);
  d.strip(inTop, outTop);
  if (t > 0) {
    std::vector<Index> inBottom, outBottom;
    rings(-t, inBottom, outBottom);
    d.strip(outBottom, inBottom);
    d.strip(inBottom, inTop);   // the hole's wall
    d.strip(outTop, outBottom); // the outer sides
  }
  return std::move(d.s);
}

} // namespace vedo::walls
