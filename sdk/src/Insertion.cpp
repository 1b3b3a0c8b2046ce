// Insertion: bodies that enter during the run (a silo filled by a stream, a
// mill charged). The bodies are made at assembly, with their sizes and ids,
// and wait outside the simulation; at each insertion step the ones due by
// then are placed where they overlap nothing and appended, and the round
// rebuilds its neighbour lists. The random positions of body k at step s
// come from hashKeys(seed, s, k) alone, and whether a position is free
// depends only on positions and radii, so the same state places the same
// bodies: a run restored from a checkpoint (which records how many of each
// rule are in) inserts exactly what the uninterrupted run did.
#include "StepScratch.hpp"

#include "vedo/Error.hpp"
#include "vedo/Random.hpp"

#include <algorithm>
#include <cmath>

namespace vedo {

namespace {

using Region = InsertSpec::Region;

// A point of the region for a body of bounding radius r, wholly inside it
// (box, cylinder) or with its centre on the face (rectangle, disc) and its
// outline within the face's edge. False if the region cannot hold it.
bool samplePoint(const InsertSpec& s, Scalar r, std::uint64_t& rng, Vec3& p) {
  const auto u = [&] { return uniform01(rng); };
  switch (s.region) {
  case Region::Box: {
    const Vec3 lo = (s.lo.array() + r).matrix(), hi = (s.hi.array() - r).matrix();
    if (!(hi.array() >= lo.array()).all()) return false;
    const Scalar a = u(), b = u(), c = u();
    p = lo + Vec3(a, b, c).cwiseProduct(hi - lo);
    return true;
  }
  case Region::Rectangle: {
    const Scalar hx = s.hx - r, hy = s.hy - r;
    if (hx < 0 || hy < 0) return false;
    const Scalar a = u(), b = u();
    p = s.centre + (2 * a - 1) * hx * s.ex + (2 * b - 1) * hy * s.ey;
    return true;
  }
  case Region::Cylinder:
  case Region::Disc: {
    const Scalar R = s.radius - r;
    const Scalar h = s.region == Region::Cylinder ? s.height - 2 * r : 0;
    if (R < 0 || h < 0) return false;
    // Uniform in the disc: radius sqrt(u) R.
    const Scalar a = u(), b = u(), c = u();
    const Scalar rho = R * std::sqrt(a), phi = 2 * M_PI * b;
    p = s.centre + rho * (std::cos(phi) * s.ex + std::sin(phi) * s.ey);
    if (s.region == Region::Cylinder) p += (r + c * h) * s.axis;
    return true;
  }
  }
  return false;
}

// The region's bounding box grown by `pad`.
void regionBox(const InsertSpec& s, Scalar pad, Vec3& lo, Vec3& hi) {
  switch (s.region) {
  case Region::Box:
    lo = s.lo, hi = s.hi;
    break;
  case Region::Rectangle: {
    const Vec3 e = s.hx * s.ex.cwiseAbs() + s.hy * s.ey.cwiseAbs();
    lo = s.centre - e, hi = s.centre + e;
    break;
  }
  case Region::Cylinder:
  case Region::Disc: {
    const Vec3 top = s.centre + (s.region == Region::Cylinder ? s.height : 0) * s.axis;
    lo = (s.centre.cwiseMin(top).array() - s.radius).matrix();
    hi = (s.centre.cwiseMax(top).array() + s.radius).matrix();
    break;
  }
  }
  lo.array() -= pad;
  hi.array() += pad;
}

} // namespace

void Simulation::addInsertion(const InsertSpec& spec, BodyId firstId, std::vector<Index> rows,
                              const std::vector<Scalar>& masses) {
  InsertionState r;
  r.spec = spec;
  r.rows = std::move(rows);
  r.firstId = firstId;
  Scalar m = 0;
  for (Scalar mk : masses) r.cumMass.push_back(m += mk);
  r.firstStep = std::uint64_t(std::max(0.0, std::ceil(spec.start / dt_ - 1e-9)));
  r.lastStep = std::max(r.firstStep, std::uint64_t(std::floor(spec.end / dt_ + 1e-9)));
  r.everySteps = spec.every > 0 ? std::max<std::uint64_t>(1, std::llround(spec.every / dt_))
                                : r.lastStep - r.firstStep + 1;
  insertions.push_back(std::move(r));
}

bool Simulation::isInsertionStep(const InsertionState& r, std::uint64_t s) const {
  if (r.inserted >= r.count() || s < r.firstStep || s > r.lastStep) return false;
  return (s - r.firstStep) % r.everySteps == 0 || s == r.lastStep;
}

std::uint64_t Simulation::dueAt(const InsertionState& r, std::uint64_t s) const {
  const InsertSpec& p = r.spec;
  if (!(p.rate > 0) || s >= r.lastStep) return r.count();
  const Scalar elapsed = Scalar(s) * dt_ - p.start;
  if (!p.byMass)
    return std::min<std::uint64_t>(
        r.count(), std::uint64_t(std::max(0.0, std::floor(p.rate * elapsed + 1e-9))));
  // By mass: every body whose cumulative mass is within what the rate gave.
  const Scalar target = p.rate * elapsed * (1 + 1e-12);
  return std::uint64_t(std::upper_bound(r.cumMass.begin(), r.cumMass.end(), target) -
                       r.cumMass.begin());
}

bool Simulation::insertionDueAt(std::uint64_t s) const {
  for (const InsertionState& r : insertions)
    if (isInsertionStep(r, s) && dueAt(r, s) > r.inserted) return true;
  return false;
}

Index Simulation::pendingRow(BodyId id) const {
  for (const InsertionState& r : insertions)
    if (id >= r.firstId && id < r.firstId + r.count()) {
      const std::uint64_t seq = id - r.firstId;
      return seq >= r.inserted ? r.rows[seq] : kNoIndex;
    }
  return kNoIndex;
}

std::size_t Simulation::pendingCount() const {
  std::size_t n = 0;
  for (const InsertionState& r : insertions) n += r.count() - r.inserted;
  return n;
}

void Simulation::appendPending(const InsertionState& r, std::uint64_t seq, const Vec3& x) {
  const Index row = r.rows[seq];
  bodies.append(pendingBodies, row);
  const std::size_t k = bodies.size() - 1;
  bodies.x[k] = x;
  bodies.x0[k] = x;
  const bool responds = bodies.invMass[k] > 0;
  bodies.v[k] = responds ? r.spec.velocity : Vec3::Zero();
  bodies.w[k] = Vec3::Zero();
  bodies.f[k] = Vec3::Zero();
  bodies.t[k] = Vec3::Zero();
  if (responds) {
    // The energy the body brings is work done on the system from outside,
    // booked as exchanged (as the zone of interest books what leaves).
    const Scalar m = bodies.mass[k];
    const Vec3 a = modelAcceleration(motions[bodies.motion[k]], field_);
    exchanged_ += 0.5 * m * bodies.v[k].squaredNorm() - m * a.dot(x);
  }
}

std::size_t Simulation::insertDue() {
  std::size_t added = 0;
  for (InsertionState& r : insertions) {
    if (!isInsertionStep(r, step_)) continue;
    const std::uint64_t due = dueAt(r, step_);
    if (due <= r.inserted) continue;
    const InsertSpec& p = r.spec;
    // What a new body could touch: large bodies (walls, unbounded) by their
    // surface distance; bounded ones near the region by their bounding sphere.
    Scalar rmax = 0;
    for (std::uint64_t q = r.inserted; q < due; ++q)
      rmax = std::max(rmax, pendingBodies.radius[r.rows[q]]);
    std::vector<Index> large;
    std::vector<Vec3> cx;
    std::vector<Scalar> cr;
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    regionBox(p, 2 * rmax + p.gap, lo, hi);
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      const Scalar R = bodies.radius[k];
      if (!std::isfinite(R) || R > 4 * rmax) {
        large.push_back(Index(k));
        continue;
      }
      const Vec3& x = bodies.x[k];
      if (((x.array() + R) < lo.array()).any() || ((x.array() - R) > hi.array()).any()) continue;
      cx.push_back(x);
      cr.push_back(R);
    }
    const auto isFree = [&](const Vec3& c, Scalar rad) {
      for (std::size_t j = 0; j < cx.size(); ++j) {
        const Scalar reach = rad + cr[j] + p.gap;
        if ((c - cx[j]).squaredNorm() < reach * reach) return false;
      }
      for (Index k : large) {
        const ShapeKind& sk = shapes[bodies.shape[k]];
        if (sk.type->surfaceWithin(bodies, k, sk.table.row(bodies.shapeRow[k]), c, rad + p.gap))
          return false;
      }
      return true;
    };
    for (std::uint64_t seq = r.inserted; seq < due; ++seq) {
      const Scalar rad = pendingBodies.radius[r.rows[seq]];
      std::uint64_t rng = hashKeys(p.seed, step_, seq);
      bool placed = false;
      Vec3 c;
      for (int a = 0; a < p.attempts && !placed; ++a)
        placed = samplePoint(p, rad, rng, c) && isFree(c, rad);
      if (!placed) {
        // In order: a body that does not fit holds back the ones after it,
        // so that the sizes that enter keep the requested distribution.
        ++r.failedSteps;
        break;
      }
      appendPending(r, seq, c);
      cx.push_back(c);
      cr.push_back(rad);
      ++r.inserted;
      ++added;
    }
  }
  if (added) rebuildIdMap();
  return added;
}

SizeStatistics Simulation::insertedStatistics(std::size_t k) const {
  const InsertionState& r = insertions.at(k);
  std::vector<Scalar> d, m;
  for (std::uint64_t seq = 0; seq < r.inserted; ++seq) {
    const Index row = r.rows[seq];
    const ShapeKind& sk = shapes[pendingBodies.shape[row]];
    d.push_back(2 * sk.type->displaySize(sk.table.row(pendingBodies.shapeRow[row])));
    m.push_back(r.cumMass[seq] - (seq ? r.cumMass[seq - 1] : 0));
  }
  return sizeStatistics(std::move(d), m);
}

void Simulation::restoreInsertions(const std::vector<std::uint64_t>& inserted,
                                   const std::vector<std::uint64_t>& failedSteps) {
  if (inserted.size() != insertions.size() || failedSteps.size() != insertions.size())
    throw Error("checkpoint: " + std::to_string(inserted.size()) + " insert rules in the file, " +
                "the scenario has " + std::to_string(insertions.size()));
  for (std::size_t k = 0; k < insertions.size(); ++k) {
    InsertionState& r = insertions[k];
    if (inserted[k] > r.count())
      throw Error("checkpoint: insert rule " + std::to_string(k) + " has " +
                  std::to_string(inserted[k]) + " bodies in, the scenario makes " +
                  std::to_string(r.count()));
    // The positions come from the checkpoint's frame, by id.
    for (std::uint64_t seq = r.inserted; seq < inserted[k]; ++seq) {
      bodies.append(pendingBodies, r.rows[seq]);
    }
    r.inserted = inserted[k];
    r.failedSteps = failedSteps[k];
  }
  rebuildIdMap();
}

} // namespace vedo
