// The zone of interest: a system-level box outside which bodies are of no
// more interest (discharged from a funnel, thrown out of a drum). They are
// removed at neighbour rebuilds, when every index is remade anyway, so the
// step itself pays nothing for the zone. Only bodies that respond to forces
// are removed: walls placed outside the zone stay walls.
#include "vedo/BuiltinMotion.hpp"
#include "vedo/Simulation.hpp"

#include <algorithm>
#include <unordered_set>

namespace vedo {

void Simulation::setZone(const Vec3& lo, const Vec3& hi) {
  zone_ = true;
  zoneLo_ = lo;
  zoneHi_ = hi;
}

std::size_t Simulation::removeOutsideZone() {
  if (!zone_) return 0;
  const std::size_t n = bodies.size();
  std::vector<Index> keep;
  keep.reserve(n);
  Energies gone;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& x = bodies.x[k];
    // NaN compares false: a non-finite body stays, for the health check to name.
    const bool outside = (x.array() < zoneLo_.array()).any() || (x.array() > zoneHi_.array()).any();
    if (bodies.invMass[k] > 0 && outside) {
      const Scalar m = bodies.mass[k];
      const MotionKind& mk = motions[bodies.motion[k]];
      const Vec3 a = mk.fieldScale * field_ + mk.ownAcceleration;
      // Mid-step (a rebuild inside a round) the velocities lack the second
      // half kick; the energy the body takes away is the one it would have
      // at the full step, under the impacts it last felt.
      Vec3 v = bodies.v[k], w = bodies.w[k];
      if (midStep_) {
        const Scalar h = 0.5 * dt_;
        v += (bodies.f[k] * bodies.invMass[k] + a) * h;
        w += angularAcceleration(bodies.q[k], w, bodies.t[k], bodies.inertia[k],
                                 bodies.invInertia[k]) *
             h;
      }
      const Vec3 wb = bodies.q[k].conjugate() * w;
      gone.kineticTranslational += 0.5 * m * v.squaredNorm();
      gone.kineticRotational += 0.5 * wb.dot(bodies.inertia[k].cwiseProduct(wb));
      gone.potential -= m * a.dot(x);
    } else {
      keep.push_back(Index(k));
    }
  }
  const std::size_t removed = n - keep.size();
  if (removed == 0) return 0;
  keepBodies(keep);
  removed_ += removed;
  // The energy they carry leaves the system: booked as exchanged (work done
  // on the bodies, here negative), so that the balance still closes.
  exchanged_ -= gone.total();
  return removed;
}

void Simulation::keepBodies(const std::vector<Index>& keep) {
  std::unordered_set<BodyId> kept;
  kept.reserve(keep.size());
  for (Index k : keep) kept.insert(bodies.id[k]);
  // Bonds to a removed body go, with their state (bond p owns the slots
  // p * maxPoints ..., in bondIds order).
  for (InteractionGroup& G : groups) {
    if (!G.bonded) continue;
    const std::size_t mp = G.maxPoints, ss = G.stateSize;
    const bool hasState = G.state.size() == G.bondIds.size() * mp * ss && ss > 0;
    const bool hasLive = G.live.size() == G.bondIds.size() * mp;
    std::size_t out = 0;
    for (std::size_t p = 0; p < G.bondIds.size(); ++p) {
      if (!kept.count(G.bondIds[p].first) || !kept.count(G.bondIds[p].second)) continue;
      if (out != p) {
        G.bondIds[out] = G.bondIds[p];
        if (hasState)
          std::copy(G.state.begin() + std::ptrdiff_t(p * mp * ss),
                    G.state.begin() + std::ptrdiff_t((p + 1) * mp * ss),
                    G.state.begin() + std::ptrdiff_t(out * mp * ss));
        if (hasLive)
          std::copy(G.live.begin() + std::ptrdiff_t(p * mp),
                    G.live.begin() + std::ptrdiff_t((p + 1) * mp),
                    G.live.begin() + std::ptrdiff_t(out * mp));
      }
      ++out;
    }
    G.bondIds.resize(out);
    if (hasState) G.state.resize(out * mp * ss);
    if (hasLive) G.live.resize(out * mp);
    G.pairs.clear(); // re-indexed from bondIds by the rebuild
  }
  // Non-bonded pairs refer to old indices: the rebuild remakes them, and
  // their history is carried by body ids.
  for (InteractionGroup& G : groups)
    if (!G.bonded) G.pairs.clear();
  bodies.permute(keep);
  rebuildIdMap();
}

} // namespace vedo
