// The orientation a body gets from `axis:` (its local z) and, optionally,
// `x_axis:` (its local x). With `axis:` alone the in-plane turn follows one
// documented rule, so that a model placed with different axes (the four walls
// of a box) keeps its half lengths in the same roles:
//   local y = the global +z projected onto the plane normal to the axis
//             ("half_length_y runs up" for any wall that is not horizontal);
//   for an axis along +-z (within 1e-9 rad): local x = global +x.
// With `x_axis:` local x is that direction projected onto the same plane.
#pragma once

#include "vedo/Types.hpp"
#include <optional>

namespace vedo::host::scenario {

// Right-handed frame (x, y = z cross x, z = axis) as a body -> world rotation.
// `axis` must be non-zero; `xHint`, if given, must not be parallel to it
// (the caller checks both with inPlane()).
Quat bodyFrame(const Vec3& axis, const std::optional<Vec3>& xHint = std::nullopt);

// `v` projected onto the plane normal to unit `n`, or a zero vector if `v`
// is (within 1e-9 rad) parallel to `n`.
Vec3 inPlane(const Vec3& v, const Vec3& n);

} // namespace vedo::host::scenario
