// Rigid-body motion helpers shared by the kernel's motion laws and by plugin
// laws (Langevin, constrained), so that rotation is integrated one way.
#pragma once

#include "vedo/MotionLaw.hpp"
#include "vedo/Registry.hpp"

#include <cmath>

namespace vedo {

// Orientation after turning at world angular velocity w for dt. Inline: it
// runs for every body every step.
inline Quat integrateRotation(const Quat& q, const Vec3& w, Scalar dt) {
  const Scalar th2 = w.squaredNorm() * dt * dt;
  if (th2 == 0) return q;
  Quat dq;
  if (th2 < 1e-6) {
    // exp of the rotation vector by its series, accurate to theta^4: no
    // trigonometry on the hot path.
    const Scalar c = 1 - th2 / 8, s = (0.5 - th2 / 48) * dt;
    dq = Quat(c, s * w.x(), s * w.y(), s * w.z());
  } else {
    const Scalar th = std::sqrt(th2);
    dq = Quat(Eigen::AngleAxis<Scalar>(th, w * dt / th));
  }
  Quat out = dq * q;
  // One Newton step towards unit length instead of a square root: the
  // product of unit quaternions is unit to round-off, this keeps it there.
  out.coeffs() *= 0.5 * (3 - out.coeffs().squaredNorm());
  return out;
}

// World-frame angular acceleration from Euler's equations (principal inertia
// in the body frame); the isotropic case short-cuts to T / I. Isotropy is read
// from the inverse, which the short cut needs anyway: a sphere's step then
// never loads its inertia (a tenth of the motion's memory traffic), and a
// body free to turn about some axes only (zeros in the inverse) takes the
// body-frame path even when its moments are equal.
inline Vec3 angularAcceleration(const Quat& q, const Vec3& w, const Vec3& torque,
                                const Vec3& inertia, const Vec3& invInertia) {
  if (invInertia.x() == invInertia.y() && invInertia.y() == invInertia.z())
    return invInertia.cwiseProduct(torque);
  const Vec3 wb = q.conjugate() * w;
  const Vec3 tb = q.conjugate() * torque;
  const Vec3 ab = invInertia.cwiseProduct(tb - wb.cross(inertia.cwiseProduct(wb)));
  return q * ab;
}

// A constant force on every body of a model, N. A law that declares this
// parameter gets it applied by the kernel: the Assembler folds it, with the
// fields and the mass scaling, into the model's acceleration that the law
// receives as MotionContext::fieldAcceleration (no per-body work).
inline constexpr const char* kExternalForce = "external_force";
ParamSpec externalForceParam();

// mobile, fixed, prescribed and constrained.
void registerBuiltinMotion(Registrar& r);
void registerConstrainedMotion(Registrar& r);

} // namespace vedo
