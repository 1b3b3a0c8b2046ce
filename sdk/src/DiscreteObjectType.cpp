#include "vedo/DiscreteObjectType.hpp"

namespace vedo {

void DiscreteObjectType::bounds(const BodyStore& b, Index body, const Scalar* row, Vec3& lo,
                                Vec3& hi) const {
  const Scalar r = massProperties(row).boundingRadius;
  lo = b.x[body] - Vec3::Constant(r);
  hi = b.x[body] + Vec3::Constant(r);
}

} // namespace vedo
