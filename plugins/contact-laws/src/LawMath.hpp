// Small helpers shared by the laws. Inline so that the hot loops stay free of
// calls.
#pragma once

#include "vedo/Bodies.hpp"
#include "vedo/Contact.hpp"
#include "vedo/ContactMath.hpp"
#include "vedo/Params.hpp"
#include <cmath>
#include <limits>

namespace vedo::laws {

constexpr Scalar kInf = std::numeric_limits<Scalar>::infinity();
constexpr Scalar kPi = 3.14159265358979323846;

using vedo::contactVelocity; // from vedo/ContactMath.hpp

using vedo::dampingRatioFromRestitution;

} // namespace vedo::laws
