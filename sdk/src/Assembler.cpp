#include "vedo/Assembler.hpp"

#include "vedo/BuiltinMeasurements.hpp"
#include "vedo/BuiltinMotion.hpp"
#include "vedo/Error.hpp"
#include "vedo/ExplicitMediator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>

namespace vedo {

void registerBuiltins(Registry& registry) {
  Registrar r(registry, "kernel");
  registerBuiltinMotion(r);
  registerExplicitMediator(r);
  registerBuiltinMeasurements(r);
}

namespace {

struct ModelInfo {
  std::uint32_t shape = 0;
  std::vector<Scalar> row;
  MassProperties mp;
  Scalar mass = 0;         // density x volume
  Scalar inertialMass = 0; // mass x density_factor
  std::uint32_t group = 0;
  bool responds = true;
};

bool declares(const ParamSpecs& specs, const std::string& name) {
  return std::any_of(specs.begin(), specs.end(),
                     [&](const ParamSpec& p) { return p.name == name; });
}

int indexIn(const std::vector<std::string>& v, const std::string& s) {
  auto it = std::find(v.begin(), v.end(), s);
  return it == v.end() ? -1 : int(it - v.begin());
}

// Pairs of bodies (from two groups) whose gap is at most `tol`: the initial
// neighbours that become bonds. Binned, so it is O(N).
std::vector<std::pair<BodyId, BodyId>> initialNeighbours(const BodyStore& b,
                                                         const std::vector<ShapeKind>& shapes,
                                                         std::uint32_t ga, std::uint32_t gb,
                                                         Scalar tol) {
  std::vector<Index> members;
  Scalar rmax = 0;
  for (std::size_t k = 0; k < b.size(); ++k)
    if ((b.group[k] == ga || b.group[k] == gb) && std::isfinite(b.radius[k])) {
      members.push_back(Index(k));
      rmax = std::max(rmax, b.radius[k]);
    }
  // A little wider than the reach: touching spheres one cell apart must not
  // fall two cells apart by rounding (a lattice at spacing 2r did).
  const Scalar cell = (2 * rmax + tol) * (1 + 1e-6);
  auto key = [&](const Vec3& x, int dx, int dy, int dz) {
    const auto ix = std::int64_t(std::floor(x.x() / cell)) + dx;
    const auto iy = std::int64_t(std::floor(x.y() / cell)) + dy;
    const auto iz = std::int64_t(std::floor(x.z() / cell)) + dz;
    return std::uint64_t(ix) * 73856093ull ^ std::uint64_t(iy) * 19349663ull ^
           std::uint64_t(iz) * 83492791ull;
  };
  std::unordered_map<std::uint64_t, std::vector<Index>> grid;
  for (Index k : members) grid[key(b.x[k], 0, 0, 0)].push_back(k);
  std::set<std::pair<BodyId, BodyId>> out;
  for (Index i : members)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = grid.find(key(b.x[i], dx, dy, dz));
          if (it == grid.end()) continue;
          for (Index j : it->second) {
            if (b.id[j] <= b.id[i]) continue;
            const bool cross =
                (b.group[i] == ga && b.group[j] == gb) || (b.group[i] == gb && b.group[j] == ga);
            if (!cross) continue;
            // Gap to the wider body's own surface: a cylinder's or a plate's
            // bounding radius is not its surface (it would bond every sphere
            // inside the bounding sphere). For two spheres this is |xi - xj| - ri - rj.
            const Index big = b.radius[i] >= b.radius[j] ? i : j, small = big == i ? j : i;
            const ShapeKind& sk = shapes[b.shape[big]];
            const Scalar gap =
                sk.type->surfaceDistance(b, big, sk.table.row(b.shapeRow[big]), b.x[small]) -
                b.radius[small];
            const Scalar slack = 1e-9 * (b.radius[i] + b.radius[j]);
            if (gap <= tol + slack) out.insert({b.id[i], b.id[j]});
          }
        }
  return {out.begin(), out.end()};
}

Assembly build(const DOWorld& w, const Registry& reg, bool makeBodies) {
  Assembly a;
  a.simulation = std::make_unique<Simulation>();
  Simulation& sim = *a.simulation;
  // The description without its body list: the bodies now live in the
  // BodyStore, and a second copy of 1e5 DOStatus records would dominate the
  // memory of a large run.
  sim.world.file = w.file;
  sim.world.text = w.text;
  sim.world.plugins = w.plugins;
  sim.world.system = w.system;
  sim.world.models = w.models;
  sim.world.interactions = w.interactions;
  sim.world.measurements = w.measurements;
  const SystemParameter& sys = w.system;
  if (!(sys.dt > 0)) throw InputError(sys.dtLoc, "system.dt must be > 0 s");
  if (!(sys.endTime > 0)) throw InputError(sys.endLoc, "system.end_time must be > 0 s");

  // Shapes in order of first use.
  std::vector<std::string> shapeNames;
  for (const auto& m : w.models)
    if (indexIn(shapeNames, m.shape) < 0) {
      const auto& f = reg.shape(m.shape, m.shapeLoc);
      shapeNames.push_back(m.shape);
      ShapeKind k;
      k.name = m.shape;
      k.type = f.make(Params());
      sim.shapes.push_back(std::move(k));
    }
  sim.groupNames = w.groups();
  if (w.models.empty()) throw InputError(w.system.loc, "the scenario defines no models");

  // Models: shape row, mass properties, motion law.
  std::vector<ModelInfo> info;
  for (const auto& m : w.models) {
    ModelInfo mi;
    mi.shape = std::uint32_t(indexIn(shapeNames, m.shape));
    const auto& sf = reg.shape(m.shape, m.shapeLoc);
    const Params sp = Params::validate(sf.params, m.shapeParams, m.loc,
                                       "shape '" + m.shape + "' of model '" + m.name + "'");
    try {
      mi.row = sim.shapes[mi.shape].type->shapeRow(sp);
      mi.mp = sim.shapes[mi.shape].type->massProperties(mi.row.data());
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      throw InputError(locationFor(m.shapeParams, e.what(), m.loc), e.what());
    }
    const auto& mf = reg.motion(m.behavior, m.behaviorLoc);
    const Params mp = Params::validate(mf.params, m.behaviorParams, m.behaviorLoc,
                                       "behavior '" + m.behavior + "' of model '" + m.name + "'");
    MotionKind mk;
    mk.law = m.behavior;
    mk.motion = mf.make(mp);
    mi.responds = mk.motion->respondsToForces();
    if (!(m.density >= 0) || !std::isfinite(m.density))
      throw InputError(m.densityLoc, "density of model '" + m.name + "' must be >= 0 kg/m^3");
    mi.mass = mi.mp.finite ? m.density * mi.mp.volume : 0;
    if (!(m.densityFactor > 0) || !std::isfinite(m.densityFactor))
      throw InputError(m.densityFactorLoc, "density_factor of model '" + m.name +
                                               "' must be > 0 (got " +
                                               std::to_string(m.densityFactor) + ")");
    if (mi.responds && !(mi.mass > 0))
      throw InputError(m.loc, "model '" + m.name + "' has behavior '" + m.behavior +
                                  "', which responds to forces, so it needs a finite mass: " +
                                  (mi.mp.finite ? "give a density > 0"
                                                : "shape '" + m.shape +
                                                      "' is unbounded; use behavior fixed or "
                                                      "prescribed"));
    // A finite shape whose mass or inertia overflows (a radius of 1e308 m)
    // would run with every energy 0 or NaN: refused here.
    if (mi.mp.finite && (!std::isfinite(mi.mass * m.densityFactor) ||
                         !(mi.mass * m.densityFactor * mi.mp.inertiaPerMass).allFinite()))
      throw InputError(m.loc, "model '" + m.name + "': its mass (density " +
                                  std::to_string(m.density) + " kg/m^3 x volume " +
                                  std::to_string(mi.mp.volume) +
                                  " m^3) or moments of inertia are not finite numbers; "
                                  "allowed: shape sizes and densities whose mass and inertia "
                                  "are below 1e308 (SI)");
    // Mass scaling and the external force, resolved once per model (see
    // MotionKind): the bodies carry the scaled inertia, the law receives one
    // acceleration per model.
    mi.inertialMass = mi.mass * m.densityFactor;
    if (mi.responds) {
      mk.fieldScale = 1 / m.densityFactor;
      if (declares(mf.params, kExternalForce))
        mk.ownAcceleration = mp.vector(kExternalForce) / mi.inertialMass;
    }
    mi.group = std::uint32_t(indexIn(sim.groupNames, m.group));
    sim.modelNames.push_back(m.name);
    sim.motions.push_back(std::move(mk));
    info.push_back(std::move(mi));
  }

  std::vector<std::vector<Index>> pendingRules;
  std::vector<std::vector<Scalar>> pendingMass;
  std::vector<BodyId> pendingFirst;
  // Bodies. A body with its own size (a size distribution) gets its own
  // shape row and mass properties: the model's with radius = size / 2.
  std::map<std::pair<std::uint32_t, Scalar>, ModelInfo> sized;
  const auto infoOf = [&](const DOStatus& s) -> const ModelInfo& {
    if (!(s.size > 0)) return info[s.model];
    const auto key = std::make_pair(s.model, s.size);
    if (auto it = sized.find(key); it != sized.end()) return it->second;
    const DOModel& m = w.models[s.model];
    ModelInfo mi = info[s.model];
    RawParams p = m.shapeParams;
    const auto radius = p.find("radius");
    if (radius == p.end())
      throw InputError(s.loc, "a size distribution sets the shape's 'radius'; shape '" + m.shape +
                                  "' of model '" + m.name + "' has none given");
    radius->second.kind = ParamKind::Scalar;
    radius->second.scalar = s.size / 2;
    const auto& sf = reg.shape(m.shape, m.shapeLoc);
    mi.row = sim.shapes[mi.shape].type->shapeRow(
        Params::validate(sf.params, p, s.loc, "shape '" + m.shape + "' of model '" + m.name + "'"));
    mi.mp = sim.shapes[mi.shape].type->massProperties(mi.row.data());
    mi.mass = mi.mp.finite ? m.density * mi.mp.volume : 0;
    mi.inertialMass = mi.mass * m.densityFactor;
    return sized.emplace(key, std::move(mi)).first->second;
  };
  if (makeBodies) {
    std::size_t nPending = 0;
    for (const auto& s : w.bodies) nPending += s.insert >= 0;
    BodyStore& pend = sim.pendingBodies;
    sim.bodies.resize(w.bodies.size() - nPending);
    pend.resize(nPending);
    std::vector<std::vector<Index>> ruleRows(w.inserts.size());
    std::vector<std::vector<Scalar>> ruleMass(w.inserts.size());
    std::vector<BodyId> ruleFirst(w.inserts.size(), 0);
    std::size_t nb = 0, np = 0;
    std::set<BodyId> used;
    for (const auto& s : w.bodies)
      if (s.id) used.insert(s.id);
    BodyId next = 1;
    std::set<BodyId> seen;
    for (std::size_t n = 0; n < w.bodies.size(); ++n) {
      const DOStatus& s = w.bodies[n];
      if (s.model >= info.size()) throw InputError(s.loc, "body refers to an unknown model");
      const ModelInfo& mi = infoOf(s);
      const bool later = s.insert >= 0;
      if (later && std::size_t(s.insert) >= w.inserts.size())
        throw InputError(s.loc, "body refers to an unknown insert rule");
      BodyStore& b = later ? pend : sim.bodies;
      const std::size_t k = later ? np++ : nb++;
      BodyId id = s.id;
      if (!id) {
        while (used.count(next)) ++next;
        id = next++;
      }
      if (!seen.insert(id).second)
        throw InputError(s.loc, "body id " + std::to_string(id) + " is used twice");
      b.id[k] = id;
      b.x[k] = s.position;
      b.x0[k] = s.position;
      b.v[k] = mi.responds ? s.velocity : Vec3::Zero();
      b.q[k] = s.orientation.normalized();
      b.w[k] = mi.responds ? s.angularVelocity : Vec3::Zero();
      b.mass[k] = mi.inertialMass;
      b.invMass[k] = mi.responds ? 1 / mi.inertialMass : 0;
      b.inertia[k] = mi.inertialMass * mi.mp.inertiaPerMass;
      for (int d = 0; d < 3; ++d)
        b.invInertia[k][d] = (mi.responds && b.inertia[k][d] > 0) ? 1 / b.inertia[k][d] : 0;
      b.radius[k] = mi.mp.boundingRadius;
      b.model[k] = s.model;
      b.group[k] = mi.group;
      b.shape[k] = mi.shape;
      b.motion[k] = s.model;
      b.shapeRow[k] = sim.shapes[mi.shape].table.addRow(mi.row);
      if (later) {
        const std::size_t r = std::size_t(s.insert);
        if (ruleRows[r].empty()) ruleFirst[r] = id;
        if (id != ruleFirst[r] + ruleRows[r].size())
          throw InputError(s.loc, "the bodies of an insert rule need consecutive ids");
        ruleRows[r].push_back(Index(k));
        ruleMass[r].push_back(mi.mass);
        b.x[k] = b.x0[k] = Vec3::Constant(std::numeric_limits<Scalar>::quiet_NaN());
      }
    }
    pendingRules = std::move(ruleRows);
    pendingMass = std::move(ruleMass);
    pendingFirst = std::move(ruleFirst);
    if (!used.empty() && *used.rbegin() > 100000000ull)
      throw InputError(w.bodies.front().loc, "body ids must be below 1e8");
  }

  // Which shapes appear in which group, and whether any member responds.
  const std::size_t nS = sim.shapes.size(), nG = sim.groupNames.size();
  std::vector<std::vector<bool>> present(nG, std::vector<bool>(nS, false));
  std::vector<std::vector<bool>> active(nG, std::vector<bool>(nS, false));
  for (std::size_t m = 0; m < w.models.size(); ++m) {
    present[info[m].group][info[m].shape] = true;
    if (info[m].responds) active[info[m].group][info[m].shape] = true;
  }

  // Interaction groups: one per (IactModel, shape pair present in its groups).
  std::vector<int> lookup(nS * nS * nG * nG, -1);
  auto at = [&](std::size_t si, std::size_t sj, std::size_t gi, std::size_t gj) -> int& {
    return lookup[((si * nS + sj) * nG + gi) * nG + gj];
  };
  std::map<std::pair<int, int>, SourceLoc> seenPairs;
  for (std::size_t k = 0; k < w.interactions.size(); ++k) {
    const IactModel& im = w.interactions[k];
    const int ga = indexIn(sim.groupNames, im.groupA), gb = indexIn(sim.groupNames, im.groupB);
    if (ga < 0)
      throw InputError(im.loc,
                       "unknown group '" + im.groupA + "'; " + suggest(im.groupA, sim.groupNames));
    if (gb < 0)
      throw InputError(im.loc,
                       "unknown group '" + im.groupB + "'; " + suggest(im.groupB, sim.groupNames));
    const auto gp = std::minmax(ga, gb);
    if (auto it = seenPairs.find(gp); it != seenPairs.end())
      throw InputError(im.loc, "groups '" + im.groupA + "' and '" + im.groupB +
                                   "' already interact (" + it->second.str() + ")");
    seenPairs[gp] = im.loc;
    const auto& sf = reg.solver(im.solver, im.solverLoc);
    const Params sp =
        Params::validate(sf.params, im.params, im.paramsLoc.line ? im.paramsLoc : im.loc,
                         "solver '" + im.solver + "'");
    for (std::size_t sa = 0; sa < nS; ++sa)
      for (std::size_t sb = 0; sb < nS; ++sb) {
        const bool here =
            (present[ga][sa] && present[gb][sb]) || (present[gb][sa] && present[ga][sb]);
        if (!here || sb < sa) continue;
        const bool canMove =
            (active[ga][sa] || active[gb][sb]) || (active[gb][sa] || active[ga][sb]);
        if (!canMove) continue; // walls against walls never need an Interaction
        const DetectorFactory* df = nullptr;
        if (!im.detector.empty()) {
          df = &reg.detector(im.detector, im.detectorLoc);
        } else {
          df = reg.detectorFor(shapeNames[sa], shapeNames[sb]);
        }
        if (!df) {
          std::vector<std::string> avail;
          for (auto& kv : reg.detectors.all())
            avail.push_back(kv.first + " (" + kv.second.shapeA + "|" + kv.second.shapeB + ")");
          throw InputError(im.loc, "no contact detector for shapes '" + shapeNames[sa] + "' and '" +
                                       shapeNames[sb] +
                                       "' (load a plugin that provides one); registered: " +
                                       suggest("", avail).substr(9));
        }
        if (!((df->shapeA == shapeNames[sa] && df->shapeB == shapeNames[sb]) ||
              (df->shapeA == shapeNames[sb] && df->shapeB == shapeNames[sa])))
          throw InputError(im.detectorLoc, "detector '" + df->name + "' serves shapes " +
                                               df->shapeA + "|" + df->shapeB + ", not " +
                                               shapeNames[sa] + "|" + shapeNames[sb]);
        InteractionGroup g;
        g.shapeA = std::uint32_t(indexIn(shapeNames, df->shapeA));
        g.shapeB = std::uint32_t(indexIn(shapeNames, df->shapeB));
        g.iactModel = std::uint32_t(k);
        g.detector = df->make(Params());
        g.solver = sf.make(sp);
        g.maxPoints = std::max(1u, g.detector->maxPoints());
        g.stateSize = g.solver->stateSize();
        g.maxGap = g.solver->maxGap();
        g.bonded = g.solver->bonded();
        g.name = df->shapeA + "|" + df->shapeB + " " + im.solver + " (" + im.groupA + "-" +
                 im.groupB + ")";
        if (g.bonded && im.bonds.kind == BondRule::Kind::None)
          throw InputError(im.loc,
                           "solver '" + im.solver +
                               "' acts on bonds only: give `bonds: initial-neighbours` or a "
                               "bond list");
        if (!g.bonded && im.bonds.kind != BondRule::Kind::None)
          throw InputError(im.bonds.loc, "solver '" + im.solver +
                                             "' is a contact law, not a bond; remove `bonds`");
        const int gi = int(sim.groups.size());
        // Both orders of shapes and groups map to this kind; bit 0 says
        // whether the pair must be swapped so that i has shape A.
        for (int o = 0; o < 2; ++o) {
          const std::size_t g1 = o ? gb : ga, g2 = o ? ga : gb;
          at(g.shapeA, g.shapeB, g1, g2) = gi << 1;
          if (g.shapeA != g.shapeB) at(g.shapeB, g.shapeA, g1, g2) = (gi << 1) | 1;
        }
        if (makeBodies && g.bonded) {
          if (im.bonds.kind == BondRule::Kind::InitialNeighbours) {
            auto all = initialNeighbours(sim.bodies, sim.shapes, std::uint32_t(ga),
                                         std::uint32_t(gb), im.bonds.tolerance);
            std::unordered_map<BodyId, Index> idx;
            for (std::size_t i = 0; i < sim.bodies.size(); ++i) idx[sim.bodies.id[i]] = Index(i);
            for (auto& [p, q] : all) {
              // Keep only the bonds of this shape pair, oriented as A, B.
              const auto s1 = sim.bodies.shape[idx[p]], s2 = sim.bodies.shape[idx[q]];
              if (s1 == g.shapeA && s2 == g.shapeB)
                g.bondIds.push_back({p, q});
              else if (s2 == g.shapeA && s1 == g.shapeB)
                g.bondIds.push_back({q, p});
            }
          } else {
            std::map<BodyId, Index> idx;
            for (std::size_t i = 0; i < sim.bodies.size(); ++i) idx[sim.bodies.id[i]] = Index(i);
            for (auto& [p, q] : im.bonds.pairs) {
              if (!idx.count(p) || !idx.count(q))
                throw InputError(im.bonds.loc, "bond " + std::to_string(p) + "-" +
                                                   std::to_string(q) +
                                                   " names a body id that does not exist");
              const auto s1 = sim.bodies.shape[idx[p]], s2 = sim.bodies.shape[idx[q]];
              if (s1 == g.shapeA && s2 == g.shapeB)
                g.bondIds.push_back({p, q});
              else if (s2 == g.shapeA && s1 == g.shapeB)
                g.bondIds.push_back({q, p});
            }
          }
        }
        sim.groups.push_back(std::move(g));
      }
  }

  const auto& medf = reg.mediator(sys.mediator, sys.loc);
  a.mediator = medf.make(Params::validate(medf.params, sys.mediatorParams, sys.loc,
                                          "mediator '" + sys.mediator + "'"));

  Vec3 field = Vec3::Zero();
  for (const auto& f : sys.fields) {
    if (!f.acceleration.allFinite()) throw InputError(f.loc, "field acceleration must be finite");
    field += f.acceleration;
  }
  Scalar rmin = std::numeric_limits<Scalar>::infinity();
  for (const auto& mi : info)
    if (std::isfinite(mi.mp.boundingRadius) && mi.mp.boundingRadius > 0)
      rmin = std::min(rmin, mi.mp.boundingRadius);
  for (const auto& [key, mi] : sized)
    if (std::isfinite(mi.mp.boundingRadius) && mi.mp.boundingRadius > 0)
      rmin = std::min(rmin, mi.mp.boundingRadius);
  const Scalar skin = sys.skin > 0 ? sys.skin : (std::isfinite(rmin) ? 0.2 * rmin : 1e-3);
  // Counts in floating point first: a cast of an unbounded ratio is undefined.
  const double steps = sys.endTime / sys.dt;
  if (sys.dt > sys.endTime || !(steps <= kMaxSteps))
    throw InputError(sys.dtLoc, "end_time / dt = " + std::to_string(steps) +
                                    " steps; allowed: dt <= end_time and at most 1e12 steps");
  const auto nSteps = std::max<std::uint64_t>(1, std::uint64_t(std::llround(steps)));
  const Scalar every = sys.outputEvery > 0 ? sys.outputEvery : sys.endTime / 100;
  const auto outEvery = std::uint64_t(std::llround(std::clamp(every / sys.dt, 1.0, 4e18)));
  const bool anyPeriodic = sys.periodic[0] || sys.periodic[1] || sys.periodic[2];
  if (anyPeriodic)
    for (int d = 0; d < 3; ++d)
      if (sys.periodic[d] && !(sys.boxHi[d] > sys.boxLo[d]))
        throw InputError(sys.periodicLoc, "the periodic cell needs hi > lo on every periodic axis");
  sim.configure(sys.dt, nSteps, outEvery, field, sys.seed, skin, sys.maxOverlapRatio, sys.sortEvery,
                sys.periodic, sys.boxLo, sys.boxHi);
  sim.setInteractionLookup(std::move(lookup), nS, nG);
  if (sys.zone) sim.setZone(sys.zoneLo, sys.zoneHi);
  for (std::size_t r = 0; r < pendingRules.size(); ++r)
    sim.addInsertion(w.inserts[r], pendingFirst[r], std::move(pendingRules[r]), pendingMass[r]);

  for (const auto& ms : w.measurements) {
    const auto& mf = reg.measurement(ms.type, ms.typeLoc);
    auto m = mf.make(Params::validate(mf.params, ms.params, ms.loc,
                                      "measurement '" + ms.name + "' (" + ms.type + ")"));
    m->bind(sim, ms.loc);
    a.measurements.push_back({ms.name, ms.type, std::move(m)});
  }
  bool contacts = sys.outputContacts;
  for (const auto& m : a.measurements) contacts = contacts || m.measurement->needsContacts();
  sim.setContactCapture(contacts);
  sim.setCheckpointing(sys.outputCheckpoint);
  return a;
}

// The bodies made and the first neighbour search done: every check of the
// input a run makes before its first step, `check` included.
Assembly assembleChecked(const DOWorld& world, const Registry& registry) {
  Assembly a = build(world, registry, true);
  if (a.simulation->bodies.size() == 0 && a.simulation->pendingBodies.size() == 0)
    throw InputError(world.system.loc, "the scenario places no bodies (objects: is empty)");
  const SystemParameter& sys = world.system;
  try {
    a.simulation->initialize();
  } catch (const InputError&) {
    throw;
  } catch (const SimulationFault&) {
    throw;
  } catch (const Error& e) {
    // The broad phase's refusals are about the system section (the
    // periodic cell against the search cells).
    const std::string what = e.what();
    throw InputError(what.find("periodic") != std::string::npos && sys.periodicLoc.line > 0
                         ? sys.periodicLoc
                         : sys.loc,
                     what);
  }
  return a;
}

} // namespace

Assembly assemble(const DOWorld& world, const Registry& registry) {
  Assembly a = assembleChecked(world, registry);
  const SystemParameter& sys = world.system;
  if (sys.relaxSteps > 0) a.simulation->relax(sys.relaxSteps, sys.relaxOverlap);
  return a;
}

void validate(const DOWorld& world, const Registry& registry) {
  assembleChecked(world, registry);
}

} // namespace vedo
