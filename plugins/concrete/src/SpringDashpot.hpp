// The ISwSDF pieces (linear spring-dashpot, tangential spring with Coulomb
// cap) as inline functions, so that the binding law's hot loop stays free of
// calls. Same formulas as plugins/contact-laws (SpringDashpotFriction), which
// this plugin must not link to.
#pragma once

#include "vedo/Bodies.hpp"
#include "vedo/Contact.hpp"
#include "vedo/ContactMath.hpp"
#include <cmath>
#include <limits>

namespace vedo::concrete {

constexpr Scalar kInf = std::numeric_limits<Scalar>::infinity();
constexpr Scalar kPi = 3.14159265358979323846;

using vedo::contactVelocity; // from vedo/ContactMath.hpp

using vedo::dampingRatioFromRestitution;

// Cundall-Strack tangential force: advances the elastic displacement xi by
// vt dt in the current tangent plane, caps spring + dashpot at `cap` and
// returns the force; adds the energy dissipated this step to `dissipated`.
inline Vec3 tangentialForce(Eigen::Map<Vec3>& xi, const Vec3& n, const Vec3& vt, Scalar kt,
                            Scalar gt, Scalar cap, Scalar dt, Scalar& dissipated) {
  xi += vt * dt;
  xi -= xi.dot(n) * n;
  Vec3 ft = -kt * xi - gt * vt;
  const Scalar ft2 = ft.squaredNorm();
  if (ft2 > cap * cap) {
    // Sliding: the spring holds exactly the capped force; the rest is slip.
    ft *= cap / std::sqrt(ft2);
    const Vec3 xiNew = ft * (-1 / kt);
    dissipated += cap * (xi - xiNew).norm();
    xi = xiNew;
  } else {
    dissipated += gt * vt.squaredNorm() * dt;
  }
  return ft;
}

} // namespace vedo::concrete
