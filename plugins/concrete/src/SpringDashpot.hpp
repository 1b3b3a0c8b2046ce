// Constants and kinematics of the binding law; the spring-dashpot parts
// themselves come from the SDK's law kit (vedo/law/), shared with
// plugins/contact-laws, which this plugin must not link to.
#pragma once

#include "vedo/Contact.hpp"
#include "vedo/ContactMath.hpp"
#include <cmath>
#include <limits>

namespace vedo::concrete {

constexpr Scalar kInf = std::numeric_limits<Scalar>::infinity();
constexpr Scalar kPi = 3.14159265358979323846;

using vedo::contactVelocity; // from vedo/ContactMath.hpp

using vedo::dampingRatioFromRestitution;

} // namespace vedo::concrete
