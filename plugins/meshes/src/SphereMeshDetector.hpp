// Contacts between spheres (i) and meshes (j): the hits of MeshContacts.hpp,
// at most kMaxPoints per pair. Each hit keeps its history in the slot of its
// patch (key mod kMaxPoints, the next free one on a clash), so a sphere
// rolling over a triangulated plane keeps one contact and one tangential
// spring from triangle to triangle, as on the analytic plane.
#pragma once

#include "vedo/ContactDetector.hpp"
#include "vedo/Params.hpp"

namespace vedo::meshes {

class SphereMeshDetector : public ContactDetector {
public:
  // A sphere in a concave corner of a box touches three faces; eight leaves
  // room for finer concave meshes (a cone's apex, a drum's facets).
  static constexpr unsigned kMaxPoints = 8;
  SphereMeshDetector() = default;
  explicit SphereMeshDetector(const Params&) {}
  unsigned maxPoints() const override { return kMaxPoints; }
  void detect(const InteractionContext& ctx, const PairRef* pairs, Index firstPair, std::size_t n,
              ContactBuffer& out) const override;
};

} // namespace vedo::meshes
