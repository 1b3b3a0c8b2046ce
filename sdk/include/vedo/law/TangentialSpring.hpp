// The tangential spring with its Coulomb cap (Cundall & Strack 1979), shared
// by every law with friction. Two rules:
//
// Exact (default): the trial force F = -k_t xi - gamma_t v_t (spring plus
//   dashpot) is capped at mu max(F_n, 0); when it slides, the force is put on
//   the cone and the spring is rescaled to hold the applied force,
//   xi = -F / k_t (Cundall & Strack; the paper's ISwSDF). So
//   |F_t| <= mu max(F_n, 0) at every step and the history is that of the
//   force applied. Not LAMMPS' xi = -(F + gamma_t v_t) / k_t: with k_t and
//   gamma_t changing with the overlap at different rates (delta^1/2 and
//   delta^1/4 in Hertz), the stored -gamma_t v_t / k_t, large against the cap
//   at the start of an impact, turns the next trial force along the slip:
//   for a spinning sphere the friction impulse then falls 8 % short of
//   mu P_n (tests/CoulombTest.cpp would fail).
// Liggghts: LIGGGHTS 3.8 `tangential history`: sliding is tested on the
//   spring alone against mu |F_n|, the spring is scaled onto the cone and the
//   dashpot is dropped while sliding, added uncapped while sticking. Then
//   |F_t| can exceed mu F_n (by the dashpot at the first and last steps of a
//   contact, and by |F_n| > 0 in the damped tensile end). Kept for parity with
//   the LIGGGHTS benchmark.
//
// Written on components and branch-free (both results formed, one selected),
// so that a law's SIMD block loop can inline it; the rule is a template
// parameter, chosen once per batch.
#pragma once

#include "vedo/Params.hpp"
#include "vedo/Types.hpp"
#include <cmath>

namespace vedo::law {

enum class TangentialRule { Exact, Liggghts };

inline ParamSpec tangentialRuleSpec() {
  return textParam("tangential", "exact", {"exact", "liggghts"},
                   "Coulomb cap: exact (|F_t| <= mu max(F_n, 0) for spring plus dashpot, the "
                   "spring rescaled when sliding) or liggghts (LIGGGHTS 3.8: spring alone tested "
                   "against mu |F_n|, dashpot uncapped while sticking)");
}
inline TangentialRule tangentialRule(const Params& p) {
  return p.text("tangential") == "liggghts" ? TangentialRule::Liggghts : TangentialRule::Exact;
}

// The normal force the cap is proportional to.
template <TangentialRule R> inline Scalar capNormal(Scalar fn) {
  if constexpr (R == TangentialRule::Exact)
    return fn > 0 ? fn : Scalar(0);
  else
    return std::abs(fn);
}

struct TangentialOut {
  Scalar fx, fy, fz; // tangential force on i
  Scalar dissipated; // J in this step (dashpot while sticking, slip while sliding)
  bool slide;
};

// xi (in/out): the trial displacement, old history in the tangent plane plus
// v_t dt. t: tangential contact velocity of i relative to j. cap = mu F.
template <TangentialRule R>
inline TangentialOut coulombSpring(Scalar& xx, Scalar& xy, Scalar& xz, Scalar tx, Scalar ty,
                                   Scalar tz, Scalar kt, Scalar gt, Scalar cap, Scalar dt) {
  TangentialOut o;
  const Scalar t2 = tx * tx + ty * ty + tz * tz;
  if constexpr (R == TangentialRule::Exact) {
    const Scalar px = -kt * xx - gt * tx, py = -kt * xy - gt * ty, pz = -kt * xz - gt * tz;
    const Scalar p2 = px * px + py * py + pz * pz;
    o.slide = p2 > cap * cap;
    // Every lane divides (a conditional division would stop the
    // vectoriser); the selections keep the meaningful results.
    const Scalar s = o.slide ? cap / std::sqrt(p2) : Scalar(1);
    o.fx = s * px, o.fy = s * py, o.fz = s * pz;
    const Scalar invKt = 1 / kt;
    const Scalar nx = -o.fx * invKt, ny = -o.fy * invKt, nz = -o.fz * invKt;
    // Sliding: the work the force does on the contact, -F.t dt, less the
    // spring's gain 1/2 k_t (|xi_new|^2 - |xi_old|^2), xi_old = xi_trial - t dt.
    // (Exact in steady sliding, cap |t| dt, however far the contact slips in
    // one step compared with the spring's reach cap / k_t.)
    const Scalar xt = xx * tx + xy * ty + xz * tz;
    const Scalar slip = -(o.fx * tx + o.fy * ty + o.fz * tz) * dt +
                        0.5 * kt *
                            (xx * xx + xy * xy + xz * xz - 2 * xt * dt + t2 * dt * dt - nx * nx -
                             ny * ny - nz * nz);
    // Sticking: the same balance, -F.t dt - 1/2 k_t (|xi_trial|^2 - |xi_old|^2)
    // = (g_t + k_t dt / 2) |t|^2 dt (the dashpot, and what the spring force
    // taken at the end of the step does beyond the spring's gain).
    o.dissipated = o.slide ? slip : (gt + Scalar(0.5) * kt * dt) * t2 * dt;
    xx = o.slide ? nx : xx, xy = o.slide ? ny : xy, xz = o.slide ? nz : xz;
  } else {
    const Scalar f2 = kt * kt * (xx * xx + xy * xy + xz * xz);
    o.slide = f2 > cap * cap;
    const Scalar norm = std::sqrt(f2);
    // Sliding: spring and history scaled onto the cone, no damping; the slip
    // work is cap (|F| - cap) / k_t.
    const Scalar ratio = o.slide ? cap / norm : Scalar(1);
    xx *= ratio, xy *= ratio, xz *= ratio;
    const Scalar g = o.slide ? Scalar(0) : gt;
    o.fx = -kt * xx - g * tx, o.fy = -kt * xy - g * ty, o.fz = -kt * xz - g * tz;
    o.dissipated = o.slide ? cap * (norm - cap) / kt : gt * t2 * dt;
  }
  return o;
}

// The same on vectors, for the laws that loop contact by contact: advances
// xi by v_t dt in the current tangent plane n and returns the force.
template <TangentialRule R>
inline Vec3 tangentialForce(Eigen::Map<Vec3> xi, const Vec3& n, const Vec3& vt, Scalar kt,
                            Scalar gt, Scalar cap, Scalar dt, Scalar& dissipated) {
  xi += vt * dt;
  xi -= xi.dot(n) * n;
  Scalar x = xi.x(), y = xi.y(), z = xi.z();
  const TangentialOut o = coulombSpring<R>(x, y, z, vt.x(), vt.y(), vt.z(), kt, gt, cap, dt);
  xi = Vec3(x, y, z);
  dissipated += o.dissipated;
  return Vec3(o.fx, o.fy, o.fz);
}

} // namespace vedo::law
