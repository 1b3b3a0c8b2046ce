// Body placement helpers that scenario generators use: lattices and seeded,
// non-overlapping random fills. Shape-agnostic: they work on bounding radii.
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

} // namespace vedo
