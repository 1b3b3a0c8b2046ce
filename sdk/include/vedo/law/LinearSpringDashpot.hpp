// The linear spring-dashpot part of a law (the paper's ISwSDF): normal and
// tangential stiffness, damping from a restitution or damping ratios, the
// friction coefficient and the tangential rule. Parsed the same way by every
// law built on it (spring-dashpot-friction, the concrete binding law).
#pragma once

#include "vedo/LinearDamping.hpp"
#include "vedo/law/TangentialSpring.hpp"
#include <limits>

namespace vedo::law {

struct LinearSpringDashpot {
  Scalar kn = 0, kt = 0;       // N/m
  Scalar zetaN = 0, zetaT = 0; // damping ratios
  Scalar cn = 0, ct = 0;       // 2 zeta sqrt(k): a dashpot coefficient is c sqrt(mass)
  Scalar mu = 0;               // Coulomb friction coefficient
  TangentialRule rule = TangentialRule::Exact;

  // `what` names the impact in the restitution's description.
  static ParamSpecs specs(const std::string& what = "") {
    constexpr Scalar inf = std::numeric_limits<Scalar>::infinity();
    return {
        exclusiveMin(requiredScalar("kn", "N/m", 0, inf, "normal spring stiffness")),
        exclusiveMin(scalarParam("restitution", "-", 1.0, 0, 1,
                                 "normal restitution e" + what +
                                     "; sets the normal damping (give this or damping_ratio)")),
        scalarParam("damping_ratio", "-", 0.0, 0, inf,
                    "normal damping ratio zeta (give this or restitution)"),
        scalarParam("kt", "N/m", 0.0, 0, inf, "tangential spring stiffness; 0 = 2/7 kn"),
        scalarParam("tangential_damping_ratio", "-", 0.0, 0, inf,
                    "tangential damping ratio; if not given, equal to the normal one"),
        scalarParam("friction", "-", 0.0, 0, inf, "Coulomb friction coefficient mu"),
        tangentialRuleSpec(),
    };
  }

  explicit LinearSpringDashpot(const Params& p)
      : kn(p.scalar("kn")), kt(p.scalar("kt")), mu(p.scalar("friction")), rule(tangentialRule(p)) {
    const DampingRatios z = dampingRatios(p);
    zetaN = z.normal;
    zetaT = z.tangential;
    if (kt == 0) kt = 2.0 / 7.0 * kn; // a sphere's tangential and normal periods agree
    cn = 2 * zetaN * std::sqrt(kn);
    ct = 2 * zetaT * std::sqrt(kt);
  }
};

} // namespace vedo::law
