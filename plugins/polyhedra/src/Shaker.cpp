#include "Shaker.hpp"

#include "vedo/Error.hpp"
#include <cmath>

namespace vedo::poly {

ParamSpecs Shaker::specs() {
  return {vectorParam("amplitude", "m", Vec3::Zero(), "amplitude per axis A"),
          vectorParam("frequency", "Hz", Vec3::Zero(), "frequency per axis f (>= 0)"),
          vectorParam("phase", "rad", Vec3::Zero(), "phase per axis")};
}

Shaker::Shaker(const Params& p)
    : a_(p.vector("amplitude")), f_(p.vector("frequency")), phase_(p.vector("phase")) {
  if (!(f_.minCoeff() >= 0) || !f_.allFinite() || !a_.allFinite() || !phase_.allFinite())
    throw InputError(p.loc("frequency"), "shaker: frequencies must be finite and >= 0, "
                                         "amplitudes and phases finite");
}

void Shaker::at(Scalar t, Vec3& dx, Vec3& v) const {
  for (int k = 0; k < 3; ++k) {
    const Scalar om = 2 * M_PI * f_[k];
    dx[k] = a_[k] * (std::sin(om * t + phase_[k]) - std::sin(phase_[k]));
    v[k] = a_[k] * om * std::cos(om * t + phase_[k]);
  }
}

Scalar Shaker::kickDrift(const MotionContext& c, BodyStore& b, const Index* ids,
                         std::size_t n) const {
  Vec3 dx, v;
  at(c.t + c.dt, dx, v);
  const Scalar work = kinematicWork(b, ids, n, 0.5 * c.dt);
  for (std::size_t k = 0; k < n; ++k) {
    const Index i = ids[k];
    b.x[i] = b.x0[i] + dx;
    b.v[i] = v;
    b.w[i].setZero();
  }
  return work;
}

Scalar Shaker::kick(const MotionContext& c, BodyStore& b, const Index* ids, std::size_t n) const {
  return kinematicWork(b, ids, n, 0.5 * c.dt);
}

} // namespace vedo::poly
