// `objects:` -> DOStatus: single bodies and the generators (lattice,
// random_fill, file) that expand into many.
#include "scenario/BodyFile.hpp"
#include "scenario/BodyFrame.hpp"
#include "scenario/Sections.hpp"
#include "vedo/Generators.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unordered_map>

namespace vedo::host::scenario {

namespace {

const std::vector<std::string> kBodyKeys{"model",       "position", "velocity", "angular_velocity",
                                         "orientation", "axis",     "x_axis",   "id"};
const std::vector<std::string> kGenerators{"lattice", "random_fill", "file", "ring"};

std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// Before a generator allocates `more` bodies: the total stays within
// system.max_bodies, so a mistyped count fails here with an estimate of what
// it would have cost instead of allocating 10^15 bodies.
void admit(const Context& c, double more, const Entry& e) {
  const double total = double(c.world.bodies.size()) + more;
  const double limit = double(c.world.system.maxBodies);
  if (total <= limit) return;
  fail(e.loc, e.path + ": " + shortNumber(more) + " bodies (" + shortNumber(total) +
                  " in all, about " + shortNumber(total * kBytesPerBody / 1e9) +
                  " GB of memory) exceed the limit of " + shortNumber(limit) +
                  " bodies; raise it with system: {max_bodies: N} (up to " +
                  shortNumber(double(kMaxMaxBodies)) + ") if the machine has the memory");
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

std::uint32_t modelRef(const Context& c, const Entry& e) {
  const std::string name = text(e, "a model name");
  const int k = c.world.modelIndex(name);
  if (k < 0) {
    std::vector<std::string> names;
    for (const auto& m : c.world.models) names.push_back(m.name);
    fail(e.loc, "unknown model '" + name + "'; " + suggest(name, names));
  }
  return std::uint32_t(k);
}

const DOModel& modelOf(const Context& c, std::uint32_t k) {
  return c.world.models[k];
}

Quat orientationOf(const Entry& e) {
  const auto q = numbers(e, 4, "a quaternion of 4 numbers [w, x, y, z]");
  const Quat r(q[0], q[1], q[2], q[3]);
  if (!(r.norm() > 1e-12)) fail(e.loc, e.path + ": a zero quaternion is no orientation");
  return r.normalized();
}

// Local z along `axis`, the in-plane turn by `x_axis` or the rule of
// BodyFrame.hpp (local y up).
Quat axisOrientation(const Entry& e, const Entry* xAxis) {
  const Vec3 a = vector3(e);
  if (!(a.norm() > 1e-12)) fail(e.loc, e.path + ": a zero vector is no direction");
  if (!xAxis) return bodyFrame(a);
  const Vec3 x = vector3(*xAxis);
  if (inPlane(x, a.normalized()).isZero(0))
    fail(xAxis->loc, xAxis->path + ": x_axis must not be zero or parallel to 'axis' (" +
                         e.loc.str() + "); it is projected onto the plane normal to the axis");
  return bodyFrame(a, x);
}

void readBody(Context& c, const Entry& item) {
  std::vector<std::string> allowed = kBodyKeys;
  allowed.insert(allowed.end(), kGenerators.begin(), kGenerators.end());
  const MapView m(item, allowed);
  DOStatus b;
  b.loc = item.loc;
  b.model = modelRef(c, m.require("model", "the name of a model"));
  b.position = vector3(m.require("position", "the centre [x, y, z] in m"));
  if (const Entry* v = m.find("velocity")) b.velocity = vector3(*v);
  if (const Entry* w = m.find("angular_velocity")) b.angularVelocity = vector3(*w);
  const Entry* q = m.find("orientation");
  const Entry* axis = m.find("axis");
  if (q && axis) { // point at the second one: the first was fine on its own
    const bool axisLast = std::make_pair(axis->keyLoc.line, axis->keyLoc.column) >
                          std::make_pair(q->keyLoc.line, q->keyLoc.column);
    const Entry& later = axisLast ? *axis : *q;
    const Entry& earlier = axisLast ? *q : *axis;
    fail(later.keyLoc, item.path + ": give 'orientation' or 'axis', not both ('" + earlier.key +
                           "' at " + earlier.keyLoc.str() + ")");
  }
  const Entry* xAxis = m.find("x_axis");
  if (xAxis && !axis)
    fail(xAxis->keyLoc, item.path + ": 'x_axis' turns a body about its 'axis'; give 'axis' too");
  if (q) b.orientation = orientationOf(*q);
  if (axis) b.orientation = axisOrientation(*axis, xAxis);
  if (const Entry* id = m.find("id")) {
    b.id = unsigned64(*id);
    if (b.id == 0) expected(*id, "an id >= 1");
  }
  c.world.bodies.push_back(b);
}

std::array<int, 3> cellCounts(const Entry& e) {
  const std::string what = "3 counts [nx, ny, nz], each an integer >= 1";
  if (!e.node.IsSequence() || e.node.size() != 3) expected(e, what);
  std::array<int, 3> n{};
  const auto items = listItems(e, "counts");
  for (std::size_t k = 0; k < 3; ++k) n[k] = int(integer(items[k], 1, 1000000));
  return n;
}

void readLattice(Context& c, const Entry& e) {
  const MapView m(e, {"model", "type", "origin", "spacing", "count", "velocity"},
                  "{model, type, origin, spacing, count}");
  DOStatus b;
  b.loc = e.loc;
  b.model = modelRef(c, m.require("model", "the name of a model"));
  const Entry& type = m.require("type", "sc, fcc or hcp");
  LatticeType lt{};
  try {
    lt = latticeType(text(type, "a lattice type (sc, fcc or hcp)"));
  } catch (const InputError&) {
    throw;
  } catch (const Error& err) {
    fail(type.loc, err.what());
  }
  const Vec3 origin = vector3(m.require("origin", "the first site [x, y, z] in m"));
  const Scalar spacing = positive(m.require("spacing", "nearest-site distance in m"), "m");
  const Entry& countEntry = m.require("count", "cells per axis [nx, ny, nz]");
  const auto count = cellCounts(countEntry);
  admit(c, double(count[0]) * count[1] * count[2] * (lt == LatticeType::FCC ? 4 : 1), countEntry);
  if (const Entry* v = m.find("velocity")) b.velocity = vector3(*v);
  for (const Vec3& x : latticeSites(lt, origin, spacing, count)) {
    b.position = x;
    c.world.bodies.push_back(b);
  }
}

// cylinder: {base, axis, radius, height}; cone: {base, axis, radius_base,
// radius_top, height}. The axis defaults to +z.
Frustum readFrustum(const Entry& e) {
  const bool cone = e.key == "cone";
  const MapView m(
      e,
      cone ? std::vector<std::string>{"base", "axis", "radius_base", "radius_top", "height"}
           : std::vector<std::string>{"base", "axis", "radius", "height"},
      cone ? "{base: [x, y, z], axis: [x, y, z], radius_base: m, radius_top: m, "
             "height: m}"
           : "{base: [x, y, z], axis: [x, y, z], radius: m, height: m}");
  Frustum f;
  f.base = vector3(m.require("base", "the centre of the bottom disc [x, y, z] in m"));
  if (const Entry* a = m.find("axis")) {
    f.axis = vector3(*a);
    if (!(f.axis.norm() > 1e-12)) fail(a->loc, a->path + ": a zero vector is no direction");
  }
  if (cone) {
    f.radiusBase = nonNegative(m.require("radius_base", "the radius at the base in m"), "m");
    const Entry& top = m.require("radius_top", "the radius at the top in m");
    f.radiusTop = nonNegative(top, "m");
    if (!(f.radiusBase > 0 || f.radiusTop > 0))
      fail(top.loc, e.path + ": radius_base and radius_top cannot both be 0");
  } else {
    f.radiusBase = f.radiusTop = positive(m.require("radius", "the radius in m"), "m");
  }
  f.height = positive(m.require("height", "the length along the axis in m"), "m");
  return f;
}

void readRandomFill(Context& c, const Entry& e) {
  const MapView m(e, {"models", "model", "count", "box", "cylinder", "cone", "seed", "min_gap"},
                  "{model, count, box: {lo, hi}} or {models: [{model, count}, ...], box: ...}; "
                  "cylinder: {base, axis, radius, height} or cone: {base, axis, radius_base, "
                  "radius_top, height} instead of box");
  struct Part {
    std::uint32_t model;
    long long count;
    SourceLoc loc;
  };
  std::vector<Part> parts;
  const auto part = [&](const MapView& pm) {
    const Entry& model = pm.require("model", "the name of a model");
    const std::uint32_t k = modelRef(c, model);
    parts.push_back(
        Part{k, integer(pm.require("count", "how many bodies"), 1, 100000000), model.loc});
  };
  const Entry* models = m.find("models");
  if (models) {
    for (const char* key : {"model", "count"})
      if (const Entry* extra = m.find(key))
        fail(extra->keyLoc, e.path + ": give either 'models: [{model, count}, ...]' or "
                                     "'model' and 'count', not both");
    for (const Entry& item : listItems(*models, "{model: name, count: n}"))
      part(MapView(item, {"model", "count"}));
  } else {
    part(m);
  }
  // The region: exactly one of box, cylinder, cone.
  const Entry* region = nullptr;
  for (const char* key : {"box", "cylinder", "cone"})
    if (const Entry* r = m.find(key)) {
      if (region)
        fail(r->keyLoc, e.path + ": give one region ('box', 'cylinder' or 'cone'), not '" +
                            region->key + "' and '" + r->key + "'");
      region = r;
    }
  if (!region)
    fail(e.loc, e.path + ": missing the region: 'box: {lo, hi}', 'cylinder: {base, axis, radius, "
                         "height}' or 'cone: {base, axis, radius_base, radius_top, height}'");
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  Frustum frustum;
  if (region->key == "box") {
    const MapView box(*region, {"lo", "hi"}, "{lo: [x, y, z], hi: [x, y, z]} in m");
    lo = vector3(box.require("lo", "the lower corner [x, y, z] in m"));
    const Entry& hiEntry = box.require("hi", "the upper corner [x, y, z] in m");
    hi = vector3(hiEntry);
    if (!(hi.array() >= lo.array()).all()) fail(hiEntry.loc, hiEntry.path + ": hi must be >= lo");
  } else {
    frustum = readFrustum(*region);
  }
  std::uint64_t seed = c.world.system.seed;
  if (const Entry* s = m.find("seed")) seed = unsigned64(*s);
  Scalar gap = 0;
  if (const Entry* g = m.find("min_gap")) gap = nonNegative(*g, "m");

  double total = 0;
  for (const Part& p : parts) total += double(p.count);
  admit(c, total, e);
  std::vector<Scalar> radii;
  for (const Part& p : parts) {
    const Scalar r = c.shapes.boundingRadius(modelOf(c, p.model), p.loc);
    radii.insert(radii.end(), std::size_t(p.count), r);
  }
  std::vector<Vec3> centres;
  try {
    centres = region->key == "box" ? randomFill(lo, hi, radii, seed, gap)
                                   : randomFillFrustum(frustum, radii, seed, gap);
  } catch (const InputError&) {
    throw;
  } catch (const Error& err) {
    fail(e.loc, e.path + ": " + err.what());
  }
  std::size_t k = 0;
  for (const Part& p : parts)
    for (long long n = 0; n < p.count; ++n, ++k) {
      DOStatus b;
      b.loc = e.loc;
      b.model = p.model;
      b.position = centres[k];
      c.world.bodies.push_back(b);
    }
}

// ring: {model, count, centre, axis, radius, tilt, phase}: plates around an
// axis (a drum, or tilted, a funnel wall).
void readRing(Context& c, const Entry& e) {
  const MapView m(e, {"model", "count", "centre", "axis", "radius", "tilt", "phase"},
                  "{model, count, centre: [x, y, z], axis: [x, y, z], radius: m, tilt: rad, "
                  "phase: rad}");
  const std::uint32_t model = modelRef(c, m.require("model", "the name of a (plate) model"));
  const int count = int(integer(m.require("count", "how many plates around the axis"), 1, 100000));
  const Vec3 centre = vector3(m.require("centre", "a point on the axis [x, y, z] in m"));
  Vec3 axis = Vec3::UnitZ();
  if (const Entry* a = m.find("axis")) {
    axis = vector3(*a);
    if (!(axis.norm() > 1e-12)) fail(a->loc, a->path + ": a zero vector is no direction");
  }
  const Scalar radius =
      positive(m.require("radius", "distance of the plate centres from the axis in m"), "m");
  Scalar tilt = 0, phase = 0;
  if (const Entry* t = m.find("tilt")) {
    tilt = number(*t);
    if (!(std::abs(tilt) < M_PI / 2))
      fail(t->loc,
           t->path + ": tilt must lie in (-pi/2, pi/2) rad (0: walls parallel to the axis)");
  }
  if (const Entry* p = m.find("phase")) phase = number(*p);
  for (const PlatePose& pose : plateRing(centre, axis, radius, count, tilt, phase)) {
    DOStatus b;
    b.loc = e.loc;
    b.model = model;
    b.position = pose.position;
    b.orientation = pose.orientation;
    c.world.bodies.push_back(b);
  }
}

std::vector<std::string> readColumns(const Entry& e) {
  std::vector<std::string> out;
  for (const Entry& item : listItems(e, "column names")) {
    const std::string n = text(item, "a column name");
    if (!contains(bodyFileColumns(), n))
      fail(item.loc, "unknown column '" + n + "'; " + suggest(n, bodyFileColumns()));
    if (contains(out, n)) fail(item.loc, "column '" + n + "' is listed twice");
    out.push_back(n);
  }
  for (const char* need : {"x", "y", "z"})
    if (!contains(out, need)) fail(e.loc, e.path + ": the columns must include x, y and z");
  return out;
}

void readFile(Context& c, const Entry& e) {
  const MapView m(e, {"path", "model", "columns"}, "{path, model, columns}");
  const Entry& pathEntry = m.require("path", "the body file, relative to the scenario's folder");
  namespace fs = std::filesystem;
  const fs::path given = text(pathEntry, "a file path");
  const std::string path = (fs::path(c.baseDir) / given).lexically_normal().string();
  const Entry& modelEntry = m.require("model", "the name of a model");
  const std::uint32_t model = modelRef(c, modelEntry);
  std::vector<std::string> columns{"x", "y", "z"};
  if (const Entry* cols = m.find("columns")) columns = readColumns(*cols);
  const std::uint64_t room = c.world.system.maxBodies > c.world.bodies.size()
                                 ? c.world.system.maxBodies - c.world.bodies.size()
                                 : 0;
  const auto rows = readBodyFile(path, columns, pathEntry.loc, room);
  const bool radiusGiven = contains(columns, "radius");
  const Scalar radius =
      radiusGiven ? c.shapes.boundingRadius(modelOf(c, model), modelEntry.loc) : 0;
  for (const BodyRow& row : rows) {
    // The model fixes the size; a differing column means the file was made
    // for another model, which must not pass silently.
    if (radiusGiven && !(std::abs(row.radius - radius) <= 1e-9 * radius))
      fail(row.radiusLoc, "radius " + std::to_string(row.radius) +
                              " differs from the bounding "
                              "radius " +
                              std::to_string(radius) + " of model '" + modelOf(c, model).name +
                              "' (" + modelEntry.loc.str() + ")");
    DOStatus b;
    b.loc = row.loc;
    b.model = model;
    b.id = row.id;
    b.position = row.x;
    b.velocity = row.v;
    b.angularVelocity = row.w;
    c.world.bodies.push_back(b);
  }
}

void readObject(Context& c, const Entry& item) {
  if (!item.node.IsMap()) expected(item, "a body {model: ..., position: [...]} or a generator");
  const MapView m(item, {});
  const Entry* gen = nullptr;
  for (const Entry& k : m.entries())
    if (contains(kGenerators, k.key)) gen = &k;
  if (!gen) return readBody(c, item);
  for (const Entry& k : m.entries())
    if (&k != gen)
      fail(k.keyLoc, item.path + ": a '" + gen->key + "' entry holds only '" + gen->key + ":'; '" +
                         k.key + "' belongs inside it or in its own entry");
  if (gen->key == "lattice") readLattice(c, *gen);
  if (gen->key == "random_fill") readRandomFill(c, *gen);
  if (gen->key == "file") readFile(c, *gen);
  if (gen->key == "ring") readRing(c, *gen);
}

} // namespace

void readObjects(Context& c, const Entry& e) {
  for (const Entry& item : listItems(e, "bodies and generators")) readObject(c, item);
  if (c.world.bodies.empty()) fail(e.loc, e.path + ": the objects make no bodies");
  // A body without an id gets its position in the list, so ids stay
  // predictable for bond lists; a clash with a given id is an error.
  std::unordered_map<BodyId, std::size_t> seen;
  for (std::size_t k = 0; k < c.world.bodies.size(); ++k) {
    DOStatus& b = c.world.bodies[k];
    if (b.id == 0) b.id = BodyId(k + 1);
    auto [it, fresh] = seen.emplace(b.id, k);
    if (!fresh)
      fail(b.loc, "duplicate body id " + std::to_string(b.id) + ": body " + std::to_string(k + 1) +
                      " has the id of body " + std::to_string(it->second + 1) + " (" +
                      c.world.bodies[it->second].loc.str() +
                      "); bodies without an id get their position 1..N in objects");
  }
}

} // namespace vedo::host::scenario
