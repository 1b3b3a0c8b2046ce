#include "scenario/BodyFrame.hpp"

namespace vedo::host::scenario {

Vec3 inPlane(const Vec3& v, const Vec3& n) {
  const Scalar len = v.norm();
  if (!(len > 0)) return Vec3::Zero();
  const Vec3 p = v - v.dot(n) * n;
  // sin(angle to n) below 1e-9: parallel, no direction left in the plane.
  return p.norm() > 1e-9 * len ? Vec3(p.normalized()) : Vec3::Zero();
}

Quat bodyFrame(const Vec3& axis, const std::optional<Vec3>& xHint) {
  const Vec3 z = axis.normalized();
  Vec3 x;
  if (xHint) {
    x = inPlane(*xHint, z);
  } else {
    const Vec3 y = inPlane(Vec3::UnitZ(), z);
    // Horizontal plates (axis along +-z): local x stays global x.
    x = y.isZero(0) ? inPlane(Vec3::UnitX(), z) : Vec3(y.cross(z));
  }
  Mat3 r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return Quat(r).normalized();
}

} // namespace vedo::host::scenario
