// Geometry of a colloidal packing that the measurements share: neighbour
// pairs by surface gap, clusters, the sediment attached to a wall. Kept free
// of the kernel so that tests can feed it hand-made configurations.
#pragma once

#include "vedo/Types.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace vedo::colloids::structure {

// Pairs (a, b), a < b, of spheres whose surface gap |xa - xb| - ra - rb is
// below `gap`, found through a uniform grid (O(n) for a dense packing).
std::vector<std::pair<std::uint32_t, std::uint32_t>>
neighbourPairs(const std::vector<Vec3>& x, const std::vector<Scalar>& r, Scalar gap);

// Connected components: a label per node (the labels are node indices).
std::vector<std::uint32_t>
components(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs);

// The sediment: the spheres connected to the wall through links of surface
// gap below `linkGap`. The wall is the plane through `wallPoint` facing
// -`toward` (the unit settling direction); a sphere is linked to it when its
// surface is within `linkGap` of the plane.
std::vector<std::uint8_t> sediment(const std::vector<Vec3>& x, const std::vector<Scalar>& r,
                                   const Vec3& wallPoint, const Vec3& toward, Scalar linkGap);

struct Clusters {
  double meanCoordination = 0; // contacts per sphere (every sphere counts)
  std::uint32_t largest = 0;   // spheres in the largest cluster
  std::uint32_t count = 0;     // clusters of 2 or more spheres
  // Chain measure: among spheres in clusters of 3 or more, the fraction with
  // at most 2 contacts (1 for clusters that are all chains, about 0 for
  // compact aggregates, where most spheres have 3 to 6); NaN without such
  // clusters.
  double chainFraction = 0;
};
Clusters clusters(const std::vector<Vec3>& x, const std::vector<Scalar>& r, Scalar contactGap);

} // namespace vedo::colloids::structure
