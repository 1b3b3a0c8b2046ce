#include "StepScratch.hpp"

#include "vedo/Error.hpp"

#include <omp.h>
#include <parallel/algorithm>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>
#include <unordered_map>

namespace vedo {

namespace {
std::uint64_t pairKey(BodyId a, BodyId b) {
  return (std::uint64_t(a) << 32) ^ std::uint64_t(b);
}
} // namespace

void Simulation::configure(Scalar dt, std::uint64_t nSteps, std::uint64_t outEvery,
                           const Vec3& field, std::uint64_t seed, Scalar skin,
                           Scalar maxOverlapRatio, int sortEvery,
                           const std::array<bool, 3>& periodic, const Vec3& boxLo,
                           const Vec3& boxHi) {
  dt_ = dt;
  nSteps_ = nSteps;
  outEvery_ = std::max<std::uint64_t>(1, outEvery);
  field_ = field;
  seed_ = seed;
  maxOverlapRatio_ = maxOverlapRatio;
  sortEvery_ = sortEvery;
  BroadPhase::Setup s;
  s.skin = skin;
  s.periodic = periodic;
  s.lo = boxLo;
  s.hi = boxHi;
  broad_.configure(s);
}

Index Simulation::indexOf(BodyId id) const {
  return id < idToIndex_.size() ? idToIndex_[id] : kNoIndex;
}

void Simulation::rebuildIdMap() {
  const std::size_t n = bodies.size(), nm = motions.size();
  const bool parallel = n > 8192;
  BodyId maxId = 0;
#pragma omp parallel for schedule(static) reduction(max : maxId) if (parallel)
  for (std::size_t k = 0; k < n; ++k) maxId = std::max(maxId, bodies.id[k]);
  idToIndex_.resize(std::size_t(maxId) + 1);
  // Each motion kind's bodies in index order: counted per thread over static
  // ranges, then written at each range's offset.
  const int nt = parallel ? omp_get_max_threads() : 1;
  std::vector<std::size_t> count(std::size_t(nt) * nm, 0); // [thread][kind]
#pragma omp parallel num_threads(nt) if (parallel)
  {
    const std::size_t t = std::size_t(omp_get_thread_num()), T = std::size_t(omp_get_num_threads());
    const std::size_t lo = n * t / T, hi = n * (t + 1) / T;
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < idToIndex_.size(); ++k) idToIndex_[k] = kNoIndex;
    for (std::size_t k = lo; k < hi; ++k) {
      idToIndex_[bodies.id[k]] = Index(k); // after the barrier of the fill
      ++count[t * nm + bodies.motion[k]];
    }
#pragma omp barrier
#pragma omp single
    for (std::size_t m = 0; m < nm; ++m) {
      std::size_t at = 0;
      for (std::size_t u = 0; u < T; ++u) {
        const std::size_t c = count[u * nm + m];
        count[u * nm + m] = at;
        at += c;
      }
      motions[m].bodies.resize(at);
    }
    std::vector<std::size_t> at(count.begin() + std::ptrdiff_t(t * nm),
                                count.begin() + std::ptrdiff_t((t + 1) * nm));
    for (std::size_t k = lo; k < hi; ++k)
      motions[bodies.motion[k]].bodies[at[bodies.motion[k]]++] = Index(k);
  }
}

// The live pairs' history, grouped by the first body's id (in pair order
// within one first body): a rebuild finds a pair's row among the few of its
// first body. Keys are unique, and the table depends only on the pair list.
GroupHistory Simulation::collectHistory(std::size_t g) const {
  const InteractionGroup& G = groups[g];
  GroupHistory h;
  const std::size_t block = std::size_t(G.maxPoints) * G.stateSize, mp = G.maxPoints;
  h.width = G.historyWidth();
  const std::size_t np = G.pairs.size();
  const auto isLive = [&](std::size_t p) {
    for (std::size_t m = 0; m < mp; ++m)
      if (G.live[p * mp + m]) return true;
    return false;
  };
  const bool parallel = np > 8192;
  const int nt = parallel ? omp_get_max_threads() : 1;
  std::vector<std::size_t> liveBefore(std::size_t(nt) + 1, 0);
  std::vector<std::size_t> live; // the live pairs, in pair order
#pragma omp parallel num_threads(nt) if (parallel)
  {
    const std::size_t t = std::size_t(omp_get_thread_num()), T = std::size_t(omp_get_num_threads());
    const std::size_t lo = np * t / T, hi = np * (t + 1) / T;
    std::size_t c = 0;
    for (std::size_t p = lo; p < hi; ++p) c += isLive(p);
    liveBefore[t + 1] = c;
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t u = 0; u < T; ++u) liveBefore[u + 1] += liveBefore[u];
      live.resize(liveBefore[T]);
    }
    std::size_t w = liveBefore[t];
    for (std::size_t p = lo; p < hi; ++p)
      if (isLive(p)) live[w++] = p;
  }
  // A counting sort by the first body's id (every id is below the id map's size).
  std::vector<std::size_t> start(idToIndex_.size() + 1, 0);
  for (std::size_t p : live) ++start[std::size_t(bodies.id[G.pairs[p].i]) + 1];
  for (std::size_t a = 1; a < start.size(); ++a) start[a] += start[a - 1];
  std::vector<std::size_t> order(live.size());
  for (std::size_t p : live) order[start[std::size_t(bodies.id[G.pairs[p].i])]++] = p;
  const std::int64_t nl = std::int64_t(live.size());
  h.keys.resize(live.size());
  h.rows.resize(live.size() * h.width);
#pragma omp parallel for schedule(static) if (parallel)
  for (std::int64_t e = 0; e < nl; ++e) {
    const std::size_t p = order[std::size_t(e)];
    h.keys[std::size_t(e)] = pairKey(bodies.id[G.pairs[p].i], bodies.id[G.pairs[p].j]);
    Scalar* row = h.rows.data() + std::size_t(e) * h.width;
    std::copy(G.state.begin() + std::ptrdiff_t(p * block),
              G.state.begin() + std::ptrdiff_t((p + 1) * block), row);
    for (std::size_t m = 0; m < mp; ++m) row[block + m] = G.live[p * mp + m];
  }
  return h;
}

void Simulation::refreshNeighbours(bool force, bool sort) {
  if (!force && !broad_.moved(bodies)) return;
  const auto t0 = StepClock::now();
  checkHealth();
  // Carry contact history across the rebuild, keyed by the pair of body ids
  // (indices change when bodies are re-sorted): the live contacts are saved
  // as a table grouped by the first body's id, where the new pairs look them
  // up. After a restore the table comes from the checkpoint.
  std::vector<GroupHistory> carried(groups.size());
  if (!pendingHistory_.empty()) {
    carried = std::move(pendingHistory_);
    pendingHistory_.clear();
  } else {
    for (std::size_t g = 0; g < groups.size(); ++g)
      if (!groups[g].bonded && groups[g].stateSize > 0) carried[g] = collectHistory(g);
  }

  // Bodies that left the zone of interest go now, while indices are being
  // remade anyway (their history above is keyed by ids, so it is unaffected).
  removeOutsideZone();
  minRadius_ = bodies.radius.empty()
                   ? Scalar(0)
                   : *std::min_element(bodies.radius.begin(), bodies.radius.end());
  broad_.wrap(bodies);
  bool grouped = false; // the outer bodies already go last (groupInOrder)
  const bool resort =
      sort || (sortEvery_ > 0 && broad_.rebuilds() % std::uint64_t(sortEvery_) == 0);
  if (resort) {
    std::vector<Index> order = broad_.mortonOrder(bodies);
    // Not when leaving a checkpointed state: a restored run, which has no
    // pairs yet to predict from, must come to the same order.
    grouped = !sort && groupInOrder(order);
    bodies.permute(order);
    rebuildIdMap();
  }
  broad_.build(bodies, shapes, groups);

  for (std::size_t g = 0; g < groups.size(); ++g) {
    InteractionGroup& G = groups[g];
    if (G.bonded) {
      // Bonds are explicit: re-index them, never search for them.
      G.pairs.resize(G.bondIds.size());
      for (std::size_t p = 0; p < G.bondIds.size(); ++p) {
        const Index i = indexOf(G.bondIds[p].first), j = indexOf(G.bondIds[p].second);
        G.pairs[p] = {i, j, broad_.nearestImage(bodies.x[i], bodies.x[j])};
      }
      if (G.state.size() != G.slots() * G.stateSize) {
        G.state.assign(G.slots() * G.stateSize, 0.0);
        G.live.assign(G.slots(), 0);
      }
      continue;
    }
    // The broad phase leaves the pairs ordered by i, which keeps each
    // thread's batches on its own bodies.
    const std::size_t block = std::size_t(G.maxPoints) * G.stateSize;
    const unsigned mp = G.maxPoints;
    // Sized, not filled: the loop below writes every element (the carried
    // history or zero), in parallel.
    G.state.resize(G.pairs.size() * block);
    G.live.resize(G.slots());
    const auto& keys = carried[g].keys;
    const bool carry = G.stateSize > 0 && !keys.empty();
    const std::size_t width = carried[g].width;
    // The carried rows of first body a are keys[first[a] .. first[a + 1]):
    // a pair is found among a handful of rows, not by a binary search over all.
    std::vector<std::uint32_t> first;
    if (carry) {
      // Every body's id is below the id map's size; a carried key may name a
      // body that is gone.
      std::uint64_t maxId = idToIndex_.size();
      for (std::uint64_t key : keys) maxId = std::max<std::uint64_t>(maxId, key >> 32);
      first.assign(std::size_t(maxId) + 2, 0);
      for (std::uint64_t key : keys) ++first[std::size_t(key >> 32) + 1];
      for (std::size_t a = 1; a < first.size(); ++a) first[a] += first[a - 1];
    }
    const std::int64_t np = std::int64_t(G.pairs.size());
#pragma omp parallel for schedule(static) if (np > 8192)
    for (std::int64_t p = 0; p < np; ++p) {
      Scalar* st = G.state.data() + std::size_t(p) * block;
      std::uint8_t* lv = G.live.data() + std::size_t(p) * mp;
      const Scalar* src = nullptr;
      if (carry) {
        const BodyId a = bodies.id[G.pairs[std::size_t(p)].i];
        const std::uint64_t key = pairKey(a, bodies.id[G.pairs[std::size_t(p)].j]);
        for (std::size_t e = first[std::size_t(a)]; e < first[std::size_t(a) + 1]; ++e)
          if (keys[e] == key) {
            src = carried[g].rows.data() + e * width;
            break;
          }
      }
      if (src) {
        std::copy(src, src + block, st);
        for (unsigned m = 0; m < mp; ++m) lv[m] = std::uint8_t(src[block + m]);
      } else {
        std::fill(st, st + block, 0.0);
        std::fill(lv, lv + mp, std::uint8_t(0));
      }
    }
  }
  if (grouped) {
    partitionWork(Split::SameBodies);
  } else if (!resort && part_->nt > 1 && part_->bodies == bodies.size()) {
    // Bodies stay where they are: so do the threads' ranges. Re-grouping the
    // outer bodies would permute every array for the few whose role changed.
    partitionWork(Split::SameBodies);
  } else {
    partitionWork();
    if (part_->nt > 1 && groupOuterBodies()) partitionWork(Split::Same);
  }
  timers_.neighbours += secondsSince(t0);
}

void Simulation::keepContacts(const Contact* rec, std::size_t n, std::uint32_t group,
                              std::vector<ContactSample>& out) const {
  for (std::size_t r = 0; r < n; ++r) {
    const Contact& c = rec[r];
    // A record carries a force (touching, bonded or ranged) or it is only a
    // candidate within the detector's reach: those are not part of the network.
    if (!(c.overlap > 0) && c.force.isZero(0) && c.couple.isZero(0)) continue;
    out.push_back({bodies.id[c.i], bodies.id[c.j], c.i, c.j, group, bodies.x[c.i] + c.ri, c.n,
                   c.force, c.ri, c.rj, c.overlap});
  }
}

void Simulation::setContactCapture(bool on) {
  captureContacts_ = on;
}

void Simulation::checkHealth() {
  enum Problem { kNone, kTooFast, kNotFinite };
  const auto problem = [&](std::size_t k) {
    if (!(bodies.x[k].allFinite() && bodies.v[k].allFinite() && bodies.w[k].allFinite()))
      return kNotFinite;
    // A body that crosses more than its own radius in one step can tunnel
    // through others: the run is no longer meaningful (checked at every
    // neighbour rebuild, which such a body triggers at once).
    if (bodies.invMass[k] > 0 && std::isfinite(bodies.radius[k]) &&
        bodies.v[k].norm() * dt_ > bodies.radius[k])
      return kTooFast;
    return kNone;
  };
  // A parallel pass says whether anything is wrong; only then does a serial
  // pass find the first such body (the same one for any thread count).
  const std::size_t n = bodies.size();
  int bad = 0;
#pragma omp parallel for schedule(static) reduction(| : bad) if (n > 8192)
  for (std::size_t k = 0; k < n; ++k)
    if (problem(k) != kNone) bad = 1;
  if (!bad) return;
  for (std::size_t k = 0; k < n; ++k) {
    const Problem p = problem(k);
    if (p == kNone) continue;
    std::ostringstream s;
    if (p == kTooFast)
      s << "step " << step_ << ", t = " << t_ << " s: body id " << bodies.id[k] << " moves "
        << bodies.v[k].norm() * dt_ << " m per step, more than its radius " << bodies.radius[k]
        << " m; the run blew up (time step too large for the stiffness?)";
    else
      s << "step " << step_ << ", t = " << t_ << " s: body id " << bodies.id[k] << " (model "
        << (bodies.model[k] < modelNames.size() ? modelNames[bodies.model[k]] : "?")
        << ") has a non-finite position or velocity; the run blew up";
    throw SimulationFault(s.str());
  }
}

Energies Simulation::energies() const {
  Energies e;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    if (bodies.invMass[k] == 0) continue;
    const Scalar m = bodies.mass[k];
    e.kineticTranslational += 0.5 * m * bodies.v[k].squaredNorm();
    const Vec3 wb = bodies.q[k].conjugate() * bodies.w[k];
    e.kineticRotational += 0.5 * wb.dot(bodies.inertia[k].cwiseProduct(wb));
    // The fields and the model's external force, as the law applies them.
    e.potential -= m * modelAcceleration(motions[bodies.motion[k]], field_).dot(bodies.x[k]);
  }
  for (const auto& g : groups) e.elastic += g.totals.elasticEnergy;
  e.dissipated = dissipated_;
  e.exchanged = exchanged_;
  return e;
}

std::uint64_t Simulation::contactCount() const {
  std::uint64_t c = 0;
  for (const auto& g : groups) c += g.contactsNow;
  return c;
}

std::uint64_t Simulation::pairCount() const {
  std::uint64_t c = 0;
  for (const auto& g : groups) c += g.pairs.size();
  return c;
}

} // namespace vedo
