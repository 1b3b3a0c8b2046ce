// The damping of a linear spring-dashpot law read from its parameters, the
// same way for every law plugin that offers them: 'restitution' e or
// 'damping_ratio' (not both), and 'tangential_damping_ratio' (by default the
// normal one).
#pragma once

#include "vedo/ContactMath.hpp"
#include "vedo/Error.hpp"
#include "vedo/Params.hpp"

namespace vedo {

struct DampingRatios {
  Scalar normal = 0, tangential = 0;
};

inline DampingRatios dampingRatios(const Params& p) {
  if (p.given("restitution") && p.given("damping_ratio"))
    throw InputError(p.loc("damping_ratio"),
                     "give either 'restitution' or 'damping_ratio', not both");
  DampingRatios z;
  z.normal = p.given("damping_ratio") ? p.scalar("damping_ratio")
                                      : dampingRatioFromRestitution(p.scalar("restitution"));
  z.tangential =
      p.given("tangential_damping_ratio") ? p.scalar("tangential_damping_ratio") : z.normal;
  return z;
}

} // namespace vedo
