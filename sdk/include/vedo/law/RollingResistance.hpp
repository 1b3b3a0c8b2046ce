// Rolling resistance as a part any normal/tangential law adds (Ai, Chen,
// Rotter & Ooi 2011, Powder Technol. 206, 269-282), on the relative rolling
// angular velocity w_r = (w_i - w_j) minus its part along n:
//   constant ("type A", directional constant torque):
//     M_r = -mu_r R* F_n w_r / |w_r|, no history;
//   epsd ("type C", elastic-plastic spring-dashpot): a rolling spring
//     k_r = 2.25 k_n mu_r^2 R*^2 (k_n the normal law's secant stiffness
//     F_el / delta) and dashpot C_r = 2 eta_r sqrt(I_r k_r), the total torque
//     capped at M_m = mu_r R* max(F_n, 0) exactly as the tangential spring is
//     capped (vedo/law/TangentialSpring.hpp, rule exact: spring plus dashpot
//     on the cap, the spring rescaled). I_r: 1/I_r = sum 1/(I + m r^2) of the
//     two bodies about the contact point, with I + m r^2 = 7/5 m r^2 (a
//     sphere's). History: the spring torque M_k (3 doubles, world frame,
//     kept in the tangent plane), so that it survives rebuilds and restarts
//     with the rest of the contact history.
#pragma once

#include "vedo/Bodies.hpp"
#include "vedo/Contact.hpp"
#include "vedo/Error.hpp"
#include "vedo/law/TangentialSpring.hpp"
#include <limits>

namespace vedo::law {

enum class RollingModel { None, Constant, Epsd };

class RollingResistance {
public:
  static ParamSpecs specs() {
    constexpr Scalar inf = std::numeric_limits<Scalar>::infinity();
    return {
        textParam("rolling", "none", {"none", "constant", "epsd"},
                  "rolling resistance: none, constant (directional constant torque mu_r R* F_n, "
                  "Ai et al. 2011 type A) or epsd (elastic-plastic spring-dashpot, type C)"),
        scalarParam("rolling_friction", "-", 0.0, 0, inf,
                    "rolling friction coefficient mu_r (the torque's lever arm over R*)"),
        scalarParam("rolling_damping_ratio", "-", 0.3, 0, inf,
                    "epsd: rolling dashpot ratio eta_r (C_r = 2 eta_r sqrt(I_r k_r); Ai et al. "
                    "use 0.3)"),
    };
  }
  RollingResistance() = default;
  explicit RollingResistance(const Params& p)
      : muR_(p.scalar("rolling_friction")), etaR_(p.scalar("rolling_damping_ratio")) {
    const std::string& m = p.text("rolling");
    model_ = m == "constant" ? RollingModel::Constant
             : m == "epsd"   ? RollingModel::Epsd
                             : RollingModel::None;
    if (model_ != RollingModel::None && !p.given("rolling_friction"))
      throw InputError(p.loc("rolling"),
                       "rolling: " + m + " needs rolling_friction (mu_r, -, >= 0)");
  }
  bool on() const { return model_ != RollingModel::None; }
  RollingModel model() const { return model_; }
  Scalar coefficient() const { return muR_; }
  unsigned stateSize() const { return model_ == RollingModel::Epsd ? 3 : 0; }

  // Sets c.couple (the torque on i) for a touching contact with normal force
  // fn and secant normal stiffness kn; h: this part's history (3 doubles).
  void apply(Contact& c, const Vec3* w, const Scalar* invMass, Scalar fn, Scalar kn, Scalar dt,
             Scalar* h, Scalar& elastic, Scalar& dissipated) const {
    Vec3 wr = w[c.i] - w[c.j];
    wr -= wr.dot(c.n) * c.n;
    const Scalar cap = muR_ * c.radius * (fn > 0 ? fn : Scalar(0));
    if (model_ == RollingModel::Constant) {
      const Scalar s = wr.norm();
      c.couple = s > 0 ? Vec3(-cap / s * wr) : Vec3::Zero();
      dissipated += cap * s * dt;
      return;
    }
    const Scalar kr = 2.25 * kn * muR_ * muR_ * c.radius * c.radius;
    if (!(kr > 0)) {
      c.couple.setZero();
      h[0] = h[1] = h[2] = 0;
      return;
    }
    const Scalar ri2 = c.ri.squaredNorm(), rj2 = c.rj.squaredNorm();
    const Scalar invIr = (invMass[c.i] / ri2 + (invMass[c.j] > 0 ? invMass[c.j] / rj2 : 0)) / 1.4;
    const Scalar cr = 2 * etaR_ * std::sqrt(kr / invIr);
    // The spring as an angle theta = -M_k / k_r at today's k_r, advanced by
    // w_r dt in the tangent plane, then capped like the tangential spring.
    Eigen::Map<Vec3> mk(h);
    Vec3 th = -mk / kr;
    th -= th.dot(c.n) * c.n;
    th += wr * dt;
    Scalar x = th.x(), y = th.y(), z = th.z();
    const TangentialOut o =
        coulombSpring<TangentialRule::Exact>(x, y, z, wr.x(), wr.y(), wr.z(), kr, cr, cap, dt);
    mk = -kr * Vec3(x, y, z);
    c.couple = Vec3(o.fx, o.fy, o.fz);
    elastic += 0.5 * mk.squaredNorm() / kr;
    dissipated += o.dissipated;
  }

private:
  RollingModel model_ = RollingModel::None;
  Scalar muR_ = 0, etaR_ = 0.3;
};

} // namespace vedo::law
