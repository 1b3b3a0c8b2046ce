// The parallel bond of Potyondy & Cundall (2004, Int. J. Rock Mech. Min.
// Sci. 41, 1329-1364, eqs. 8-13): a cemented disc of radius
// R_b = lambda min(R_i, R_j) between two bodies, area A = pi R_b^2,
// I = pi R_b^4 / 4, J = pi R_b^4 / 2, with normal and shear stiffness per
// area k_n, k_s (Pa/m). Increments from the contact point's relative motion:
//   dF_n = -k_n A du_n, dF_s = -k_s A du_s, dM_t = -k_s J dtheta_n,
//   dM_b = -k_n I dtheta_s;
// the shear force and bending moment are kept in the tangent plane. The bond
// breaks when the largest tensile stress -F_n / A + |M_b| R_b / I exceeds
// tensile_strength or the largest shear stress |F_s| / A + |M_t| R_b / J
// exceeds shear_strength. As a beam of length L = R_i + R_j, it has E = k_n L
// and G = k_s L: axial EA/L, shear GA/L, bending EI/L, torsion GJ/L.
#pragma once

#include "vedo/ImpactSolver.hpp"
#include "vedo/Params.hpp"

namespace vedo::laws {

class ParallelBond final : public ImpactSolver {
public:
  explicit ParallelBond(const Params& p);
  static ParamSpecs specs();

  // F_n, F_s (3), M_t, M_b (3) on i, and the broken flag.
  enum { Fn, FsX, FsY, FsZ, Mt, MbX, MbY, MbZ, Broken, StateSize };
  unsigned stateSize() const override { return StateSize; }
  bool bonded() const override { return true; }
  Scalar maxGap() const override;
  void solve(const InteractionContext& ctx, Contact* contacts, std::size_t n, Scalar* state,
             SolveTotals& totals) const override;
  bool broken(const Scalar* state) const override { return state[Broken] != 0; }

  // The bond disc's radius for bodies of radii ri, rj.
  Scalar bondRadius(Scalar ri, Scalar rj) const;

private:
  Scalar lambda_, kn_, ks_, sigmaC_, tauC_;
};

} // namespace vedo::laws
