// The paper's "smart strategy", generalised: linked cells with a Verlet skin
// over the bounding spheres of small bodies; large bodies (walls, cylinders,
// sieves, unbounded planes) are tested against the small ones by their own
// surface distance. Rebuilt only when a body moved more than half the skin.
// Bonded groups are never searched.
#pragma once

#include "vedo/Bodies.hpp"
#include "vedo/Contact.hpp"
#include <array>
#include <cmath>
#include <vector>

namespace vedo {

struct ShapeKind;
struct InteractionGroup;

class BroadPhase {
public:
  struct Setup {
    Scalar skin = 0;
    std::array<bool, 3> periodic{false, false, false};
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  };
  void configure(const Setup& s);
  const Setup& setup() const { return s_; }

  // Group index for (shape_i, shape_j, group_i, group_j), -1 if none; the
  // boolean tells whether i must be swapped to match the group's shape A.
  void setLookup(std::vector<int> lookup, std::size_t nShapes, std::size_t nGroups);
  int groupOf(std::uint32_t si, std::uint32_t sj, std::uint32_t gi, std::uint32_t gj) const {
    return lookup_[((std::size_t(si) * nShapes_ + sj) * nGroups_ + gi) * nGroups_ + gj];
  }

  // True when some body moved more than skin/2 since the last build.
  bool moved(const BodyStore& b) const;
  // The same for the bodies [lo, hi) (and the large ones among them).
  bool movedWithin(const BodyStore& b, Index lo, Index hi) const;
  // Spatial (Morton) order of the bodies, for cache locality.
  std::vector<Index> mortonOrder(const BodyStore& b) const;
  // Puts bodies back into the periodic cell.
  void wrap(BodyStore& b) const;
  // Finds candidate pairs for every searched group, each list ordered by
  // first body, and records the reference positions for the displacement check.
  void build(const BodyStore& b, const std::vector<ShapeKind>& shapes,
             std::vector<InteractionGroup>& groups);

  const std::vector<Vec3>& images() const { return images_; }
  std::uint64_t rebuilds() const { return rebuilds_; }
  void setRebuilds(std::uint64_t n) { rebuilds_ = n; } // restart: the sort cadence goes on
  // Image index for a shift of (sx, sy, sz) periodic cells, each in {-1,0,1}.
  std::uint32_t imageIndex(int sx, int sy, int sz) const;
  // The image of xj nearest to xi (bonds across a periodic boundary).
  std::uint32_t nearestImage(const Vec3& xi, const Vec3& xj) const;
  bool isLarge(const BodyStore& b, Index k) const {
    return !std::isfinite(b.radius[k]) || b.radius[k] > largeLimit_;
  }

  // The bodies were renumbered right after a build (old index k is now
  // where[k]) without moving: the references and body lists follow.
  void renumber(const BodyStore& b, const std::vector<Index>& where);

  // Decides the radius above which bodies are "large"; once per run.
  void classify(const BodyStore& b, const BodyStore* more = nullptr);

private:
  void keepReference(const BodyStore& b); // positions and orientations of the build

  Setup s_;
  std::vector<int> lookup_;
  std::size_t nShapes_ = 0, nGroups_ = 0;
  std::vector<Vec3> ref_;                   // positions at the last build
  std::vector<Vec3> images_;                // periodic shifts, [0] = 0
  std::vector<std::uint32_t> flippedImage_; // [m]: the image of shift -images_[m]
  std::vector<Quat> refQ_;                  // orientations at the last build
  std::uint64_t rebuilds_ = 0;
  Scalar largeLimit_ = 0; // bodies above this radius are "large"
  bool classified_ = false;
  std::vector<Index> small_, large_;
  std::vector<std::size_t> cellStart_, cellOf_;
  std::vector<Index> cellBodies_;
  struct alignas(128) FoundPairs { // one thread's pairs of one group in a build
    std::vector<PairRef> pairs;
  };
  std::vector<FoundPairs> found_; // [thread * groups + group]
  // Scratch of the counting sorts by cell and by first body.
  std::vector<std::size_t> sortStart_;
  std::vector<std::vector<std::size_t>> sortCount_;
};

} // namespace vedo
