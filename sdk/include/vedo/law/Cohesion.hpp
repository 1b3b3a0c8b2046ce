// Cohesion as a part any normal law adds: an attractive normal force F_c
// >= 0 (on i along -n) from the overlap delta and R* alone.
//   sjkr (simplified JKR, LIGGGHTS `cohesion sjkr2`): F_c = k_c A with the
//     cohesion energy density k_c (J/m^3) and the contact area A = 2 pi R*
//     delta, the small-overlap limit of the spheres' intersection area
//     (LIGGGHTS `sjkr` uses the exact one); only while touching.
//   capillary (Willett, Adians, Seville & Simons 2000, Langmuir 16, 9396,
//     their closed-form fit for a pendular bridge): with R = 2 R* (the
//     harmonic mean radius: R for two equal spheres of radius R; 2 R for a
//     sphere on a plane, Derjaguin's 4 pi R gamma cos theta at contact),
//     F_c = 2 pi R gamma cos(theta) / (1 + 2.1 S + 10 S^2),
//     S = (s / 2) sqrt(R / V), s = max(-delta, 0) the gap, V the bridge
//     volume; the bridge ruptures at s_c = (1 + theta / 2) V^(1/3) (Lian,
//     Thornton & Adams 1993), so maxGap() = s_c.
// Its work is booked as dissipated (negative when a pair snaps together),
// as the binding law does, so that kinetic + elastic + dissipated stays
// constant.
#pragma once

#include "vedo/Error.hpp"
#include "vedo/Params.hpp"
#include <cmath>
#include <limits>

namespace vedo::law {

enum class CohesionModel { None, Sjkr, Capillary };

class Cohesion {
public:
  static ParamSpecs specs() {
    constexpr Scalar inf = std::numeric_limits<Scalar>::infinity();
    return {
        textParam("cohesion", "none", {"none", "sjkr", "capillary"},
                  "cohesion: none, sjkr (k_c times the contact area 2 pi R* delta) or capillary "
                  "(Willett et al. 2000 liquid bridge, ruptures at (1 + theta/2) V^(1/3))"),
        scalarParam("cohesion_energy_density", "J/m^3", 0.0, 0, inf, "sjkr: k_c"),
        scalarParam("surface_tension", "N/m", 0.0, 0, inf, "capillary: liquid surface tension"),
        scalarParam("contact_angle", "rad", 0.0, 0, 1.5707963267948966,
                    "capillary: contact angle theta"),
        exclusiveMin(
            scalarParam("liquid_volume", "m^3", 0.0, 0, inf, "capillary: volume V of the bridge")),
    };
  }
  Cohesion() = default;
  explicit Cohesion(const Params& p)
      : kc_(p.scalar("cohesion_energy_density")), gamma_(p.scalar("surface_tension")),
        theta_(p.scalar("contact_angle")), volume_(p.scalar("liquid_volume")) {
    const std::string& m = p.text("cohesion");
    model_ = m == "sjkr"        ? CohesionModel::Sjkr
             : m == "capillary" ? CohesionModel::Capillary
                                : CohesionModel::None;
    if (model_ == CohesionModel::Sjkr && !p.given("cohesion_energy_density"))
      throw InputError(p.loc("cohesion"),
                       "cohesion: sjkr needs cohesion_energy_density (k_c, J/m^3, >= 0)");
    if (model_ == CohesionModel::Capillary &&
        !(p.given("surface_tension") && p.given("liquid_volume")))
      throw InputError(p.loc("cohesion"), "cohesion: capillary needs surface_tension (N/m, >= 0) "
                                          "and liquid_volume (m^3, > 0); contact_angle "
                                          "(rad, default 0) is optional");
    if (model_ == CohesionModel::Capillary) rupture_ = (1 + 0.5 * theta_) * std::cbrt(volume_);
  }
  bool on() const { return model_ != CohesionModel::None; }
  CohesionModel model() const { return model_; }
  // Gap at which the force ends (the kernel keeps pairs this close).
  Scalar range() const { return rupture_; }

  // The attraction F_c >= 0 for overlap delta (< 0: gap) and radius R*.
  Scalar force(Scalar delta, Scalar rStar) const {
    if (model_ == CohesionModel::Sjkr)
      return delta > 0 ? kc_ * 2 * 3.14159265358979323846 * rStar * delta : Scalar(0);
    if (model_ == CohesionModel::Capillary) {
      const Scalar gap = delta < 0 ? -delta : Scalar(0);
      if (!(gap < rupture_)) return 0;
      const Scalar R = 2 * rStar;
      const Scalar S = 0.5 * gap * std::sqrt(R / volume_);
      return 2 * 3.14159265358979323846 * R * gamma_ * std::cos(theta_) /
             (1 + 2.1 * S + 10 * S * S);
    }
    return 0;
  }

private:
  CohesionModel model_ = CohesionModel::None;
  Scalar kc_ = 0, gamma_ = 0, theta_ = 0, volume_ = 0, rupture_ = 0;
};

} // namespace vedo::law
