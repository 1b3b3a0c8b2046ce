// The sieve size of a convex body: the side of the smallest square opening it
// can pass through, i.e. the minimum over passing directions u of the
// smallest square (turned about u as it best fits) that holds the body's
// projection along u. A body passes a square hole in a plate of any
// thickness by translating along u once u is vertical and the square is
// aligned with the hole; tilted passage through a plate only stretches the
// shadow. The principal-frame extents bound it: sieveSize <= dim_b (along the
// long axis the shadow fits the dim_b x dim_c rectangle), and it is smaller
// for shapes whose sections are pointed (a regular tetrahedron of edge 1
// passes a square of side 1/sqrt(2)).
#pragma once

#include "vedo/Types.hpp"
#include <vector>

namespace vedo::poly {

struct SieveFit {
  Scalar side = 0;
  Vec3 direction = Vec3::UnitZ(); // passing direction u
  Vec3 axis1 = Vec3::UnitX();     // the square's sides, perpendicular to u
  Vec3 axis2 = Vec3::UnitY();
};

// Sampled search (1500 directions x 36 turns) refined by pattern search:
// relative accuracy about 1e-6 for hulls of a few tens of vertices.
SieveFit sieveSize(const std::vector<Vec3>& vertices);

} // namespace vedo::poly
