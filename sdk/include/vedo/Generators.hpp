// Body placement helpers that scenario generators use: lattices, seeded
// non-overlapping random fills (box, cylinder, cone) and rings of plates.
// Shape-agnostic: fills work on bounding radii, rings on poses.
#pragma once

#include "vedo/Types.hpp"
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vedo {

enum class LatticeType { SimpleCubic, FCC, HCP };
LatticeType latticeType(const std::string& name); // throws Error with allowed names

// Sites of a lattice with `count` unit cells (simple cubic: sites) per axis.
// For fcc/hcp, `spacing` is the nearest-neighbour distance.
std::vector<Vec3> latticeSites(LatticeType type, const Vec3& origin, Scalar spacing,
                               const std::array<int, 3>& count);

// Random non-overlapping centres for spheres of the given radii inside the
// box [lo, hi] (centres keep `radius` from the faces; an axis with lo == hi
// is flat, for 2D runs). Deterministic for a seed. Throws Error if the box is
// too full to place them within the attempt budget.
std::vector<Vec3> randomFill(const Vec3& lo, const Vec3& hi, const std::vector<Scalar>& radii,
                             std::uint64_t seed, Scalar minGap = 0);

// A truncated cone (a cylinder when both radii are equal) standing on the
// disc of radius `radiusBase` centred at `base`, `height` along `axis`.
struct Frustum {
  Vec3 base = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  Scalar radiusBase = 0, radiusTop = 0, height = 0;
};

// As randomFill, inside the frustum: every sphere clears the side and both
// ends. Throws Error on a degenerate region or when it is too full.
std::vector<Vec3> randomFillFrustum(const Frustum& region, const std::vector<Scalar>& radii,
                                    std::uint64_t seed, Scalar minGap = 0);

// `count` plates evenly around `axis` through `centre` at distance `radius`
// (a drum or, tilted, a funnel wall): plate k at angle phase + 2 pi k / count
// from a fixed perpendicular of the axis, its local x along the ring, its
// local z (the face) towards the axis and tipped by `tilt` rad towards +axis.
struct PlatePose {
  Vec3 position;
  Quat orientation;
};
std::vector<PlatePose> plateRing(const Vec3& centre, const Vec3& axis, Scalar radius, int count,
                                 Scalar tilt = 0, Scalar phase = 0);

} // namespace vedo
