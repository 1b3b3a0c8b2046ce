// Rigid-body motion helpers shared by the kernel's motion laws and by plugin
// laws (Langevin, constrained), so that rotation is integrated one way.
#pragma once

#include "vedo/MotionLaw.hpp"
#include "vedo/Registry.hpp"

namespace vedo {

// Orientation after turning at world angular velocity w for dt.
Quat integrateRotation(const Quat& q, const Vec3& w, Scalar dt);

// World-frame angular acceleration from Euler's equations (principal inertia
// in the body frame); the isotropic case short-cuts to T / I.
Vec3 angularAcceleration(const Quat& q, const Vec3& w, const Vec3& torque, const Vec3& inertia,
                         const Vec3& invInertia);

void registerBuiltinMotion(Registrar& r);

} // namespace vedo
