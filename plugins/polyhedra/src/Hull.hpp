// Convex hull of a point set (incremental, O(n^2): meant for the few tens of
// points of an aggregate), as outward-oriented triangles.
#pragma once

#include "vedo/Types.hpp"
#include <array>
#include <vector>

namespace vedo::poly {

// Throws vedo::Error if the points are (nearly) coplanar.
std::vector<std::array<int, 3>> convexHull(const std::vector<Vec3>& points);

} // namespace vedo::poly
