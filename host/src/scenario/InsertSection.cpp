// `insert:` -> InsertSpec and the bodies it brings in, drawn here in advance
// (sizes from the distribution, masses, ids after every other body) so that
// the run knows every body from the start and places them at run time
// (sdk/src/Insertion.cpp).
#include "scenario/BodyFrame.hpp"
#include "scenario/Sections.hpp"
#include "vedo/Random.hpp"
#include "vedo/SizeDistribution.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace vedo::host::scenario {

namespace {

using Kind = SizeDistribution::Kind;
using Basis = SizeDistribution::Basis;

constexpr long long kMaxBodies = 100000000;

std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::vector<double> sizeList(const Entry& e) {
  std::vector<double> out;
  for (const Entry& item : listItems(e, "diameters in m")) out.push_back(positive(item, "m"));
  if (out.empty()) expected(e, "at least one diameter");
  return out;
}

std::vector<double> fractionList(const Entry& e) {
  std::vector<double> out;
  for (const Entry& item : listItems(e, "fractions")) out.push_back(nonNegative(item, ""));
  return out;
}

SizeDistribution readDistribution(const Entry& e) {
  const MapView m(e,
                  {"type", "sizes", "number_fractions", "mass_fractions", "min_size", "max_size",
                   "median", "sigma", "d63", "n", "basis", "min", "max"},
                  "{type: discrete|uniform|log-normal|rosin-rammler, ...}");
  SizeDistribution d;
  const Entry& type = m.require("type", "discrete, uniform, log-normal or rosin-rammler");
  const std::string t = text(type, "a distribution type");
  const std::vector<std::string> kinds{"discrete", "uniform", "log-normal", "rosin-rammler"};
  if (std::find(kinds.begin(), kinds.end(), t) == kinds.end())
    fail(type.loc, "unknown distribution '" + t + "'; " + suggest(t, kinds));
  // Keys of the other kinds are refused by name: a typo must not pass silently.
  const std::map<std::string, std::vector<std::string>> own{
      {"discrete", {"sizes", "number_fractions", "mass_fractions"}},
      {"uniform", {"min_size", "max_size", "basis"}},
      {"log-normal", {"median", "sigma", "basis"}},
      {"rosin-rammler", {"d63", "n", "basis"}}};
  for (const Entry& k : m.entries()) {
    if (k.key == "type" || k.key == "min" || k.key == "max") continue;
    const auto& mine = own.at(t);
    if (std::find(mine.begin(), mine.end(), k.key) == mine.end())
      fail(k.keyLoc, e.path + ": '" + k.key + "' is not a parameter of a " + t +
                         " distribution; allowed: type, " + join(mine) + ", min, max");
  }
  const Entry* frac = nullptr;
  if (t == "discrete") {
    d.kind = Kind::Discrete;
    const Entry& sizes = m.require("sizes", "the diameters of the classes in m");
    d.sizes = sizeList(sizes);
    const Entry* nf = m.find("number_fractions");
    const Entry* mf = m.find("mass_fractions");
    if (!nf == !mf)
      fail(e.loc, e.path + ": give exactly one of 'number_fractions' or 'mass_fractions'");
    frac = nf ? nf : mf;
    d.basis = nf ? Basis::Number : Basis::Mass;
    d.fractions = fractionList(*frac);
    if (d.fractions.size() != d.sizes.size())
      fail(frac->loc, frac->path + ": " + std::to_string(d.fractions.size()) + " fractions for " +
                          std::to_string(d.sizes.size()) + " sizes; give one per size");
    double sum = 0;
    for (double f : d.fractions) sum += f;
    if (!(std::abs(sum - 1) <= 1e-6))
      fail(frac->loc, frac->path + ": the fractions sum to " + num(sum) + ", not 1");
  } else {
    if (const Entry* b = m.find("basis")) {
      const std::string v = text(*b, "number or mass");
      if (v != "number" && v != "mass")
        fail(b->loc, b->path + ": the basis is 'number' or 'mass', not '" + v + "'");
      d.basis = v == "mass" ? Basis::Mass : Basis::Number;
    }
    if (t == "uniform") {
      d.kind = Kind::Uniform;
      d.a = positive(m.require("min_size", "the smallest diameter in m"), "m");
      const Entry& hi = m.require("max_size", "the largest diameter in m");
      d.b = positive(hi, "m");
      if (!(d.b >= d.a)) fail(hi.loc, hi.path + ": max_size must be >= min_size");
    } else if (t == "log-normal") {
      d.kind = Kind::LogNormal;
      d.a = positive(m.require("median", "the median diameter in m (of the basis)"), "m");
      d.b = positive(m.require("sigma", "the standard deviation of ln d"), "");
    } else {
      d.kind = Kind::RosinRammler;
      d.a = positive(m.require("d63", "the diameter with 63.2 % below it, m"), "m");
      d.b = positive(m.require("n", "the spread exponent"), "");
    }
  }
  if (const Entry* lo = m.find("min")) d.min = nonNegative(*lo, "m");
  if (const Entry* hi = m.find("max")) d.max = positive(*hi, "m");
  try {
    checkDistribution(d);
  } catch (const Error& err) {
    fail(e.loc, e.path + ": " + err.what());
  }
  return d;
}

// Mass and bounding radius of a body of the model with diameter `size`
// (0: the model's own size), through the shape plugin's factory.
struct BodyMass {
  Scalar mass = 0, volume = 0, radius = 0;
};

class Sizer {
public:
  Sizer(const Context& c, const DOModel& m, const SourceLoc& at) : m_(m), at_(at) {
    const auto& f = c.registry.shape(m.shape, m.shapeLoc);
    factory_ = &f;
    type_ = f.make(Params::validate(f.params, m.shapeParams, m.loc, owner()));
  }
  bool hasRadius() const { return m_.shapeParams.count("radius") > 0; }
  BodyMass of(Scalar size) const {
    RawParams p = m_.shapeParams;
    if (size > 0) {
      p["radius"].kind = ParamKind::Scalar;
      p["radius"].scalar = size / 2;
      p["radius"].loc = at_;
    }
    const Params v = Params::validate(factory_->params, p, at_, owner());
    const auto row = type_->shapeRow(v);
    const MassProperties mp = type_->massProperties(row.data());
    if (!mp.finite || !std::isfinite(mp.boundingRadius))
      fail(at_, "model '" + m_.name + "' (shape '" + m_.shape +
                    "') is unbounded; only bounded bodies can be inserted");
    return {m_.density * mp.volume, mp.volume, mp.boundingRadius};
  }

private:
  std::string owner() const { return "shape '" + m_.shape + "' of model '" + m_.name + "'"; }
  const DOModel& m_;
  SourceLoc at_;
  const Factory<DiscreteObjectType>* factory_ = nullptr;
  std::unique_ptr<DiscreteObjectType> type_;
};

Vec3 direction(const Entry& e) {
  const Vec3 v = vector3(e);
  if (!(v.norm() > 1e-12)) fail(e.loc, e.path + ": a zero vector is no direction");
  return v.normalized();
}

// The region or face; returns its volume (or area for a face).
double readRegion(const MapView& m, const Entry& item, InsertSpec& s, const Entry*& where) {
  where = nullptr;
  for (const char* key : {"box", "cylinder", "face", "disc"})
    if (const Entry* r = m.find(key)) {
      if (where)
        fail(r->keyLoc, item.path +
                            ": give one region ('box', 'cylinder', 'face' or 'disc'), "
                            "not '" +
                            where->key + "' and '" + r->key + "'");
      where = r;
    }
  if (!where)
    fail(item.loc, item.path +
                       ": missing where the bodies enter: 'box: {lo, hi}', 'cylinder: "
                       "{base, axis, radius, height}', 'face: {centre, normal, "
                       "half_length_x, half_length_y}' or 'disc: {centre, normal, radius}'");
  const Entry& r = *where;
  if (r.key == "box") {
    const MapView b(r, {"lo", "hi"}, "{lo: [x, y, z], hi: [x, y, z]} in m");
    s.region = InsertSpec::Region::Box;
    s.lo = vector3(b.require("lo", "the lower corner [x, y, z] in m"));
    const Entry& hi = b.require("hi", "the upper corner [x, y, z] in m");
    s.hi = vector3(hi);
    if (!(s.hi.array() > s.lo.array()).all()) fail(hi.loc, hi.path + ": hi must be > lo");
    return (s.hi - s.lo).prod();
  }
  if (r.key == "cylinder") {
    const MapView b(r, {"base", "axis", "radius", "height"},
                    "{base: [x, y, z], axis: [x, y, z], radius: m, height: m}");
    s.region = InsertSpec::Region::Cylinder;
    s.centre = vector3(b.require("base", "the centre of the bottom disc [x, y, z] in m"));
    if (const Entry* a = b.find("axis")) s.axis = direction(*a);
    s.radius = positive(b.require("radius", "the radius in m"), "m");
    s.height = positive(b.require("height", "the length along the axis in m"), "m");
    const Quat q = bodyFrame(s.axis);
    s.ex = q * Vec3::UnitX();
    s.ey = q * Vec3::UnitY();
    return M_PI * s.radius * s.radius * s.height;
  }
  const bool disc = r.key == "disc";
  const MapView b(r,
                  disc ? std::vector<std::string>{"centre", "normal", "radius"}
                       : std::vector<std::string>{"centre", "normal", "half_length_x",
                                                  "half_length_y", "x_axis"},
                  disc ? "{centre: [x, y, z], normal: [x, y, z], radius: m}"
                       : "{centre: [x, y, z], normal: [x, y, z], half_length_x: m, "
                         "half_length_y: m, x_axis: [x, y, z]}");
  s.centre = vector3(b.require("centre", "the centre of the face [x, y, z] in m"));
  const Entry& n = b.require("normal", "the direction the bodies enter along [x, y, z]");
  s.axis = direction(n);
  std::optional<Vec3> hint;
  if (const Entry* xa = b.find("x_axis")) {
    hint = vector3(*xa);
    if (inPlane(*hint, s.axis).isZero(0))
      fail(xa->loc, xa->path + ": x_axis must not be zero or parallel to the normal");
  }
  const Quat q = bodyFrame(s.axis, hint); // the plates' rule (BodyFrame.hpp)
  s.ex = q * Vec3::UnitX();
  s.ey = q * Vec3::UnitY();
  if (disc) {
    s.region = InsertSpec::Region::Disc;
    s.radius = positive(b.require("radius", "the radius in m"), "m");
    return M_PI * s.radius * s.radius;
  }
  s.region = InsertSpec::Region::Rectangle;
  s.hx = positive(b.require("half_length_x", "half side along the face's x in m"), "m");
  s.hy = positive(b.require("half_length_y", "half side along the face's y in m"), "m");
  return 4 * s.hx * s.hy;
}

void readInsert(Context& c, const Entry& item, int index, BodyId& nextId) {
  const MapView m(item,
                  {"model", "box", "cylinder", "face", "disc", "count", "mass", "rate", "mass_rate",
                   "start", "end", "every", "velocity", "distribution", "seed", "attempts",
                   "min_gap"},
                  "{model, box|cylinder|face|disc, count|mass|rate|mass_rate, start, end, ...}");
  InsertSpec s;
  s.loc = item.loc;
  const Entry& modelEntry = m.require("model", "the name of a model");
  s.model = text(modelEntry, "a model name");
  const int mk = c.world.modelIndex(s.model);
  if (mk < 0) {
    std::vector<std::string> names;
    for (const auto& md : c.world.models) names.push_back(md.name);
    fail(modelEntry.loc, "unknown model '" + s.model + "'; " + suggest(s.model, names));
  }
  const DOModel& model = c.world.models[std::size_t(mk)];
  const Entry* regionEntry = nullptr;
  const double capacity = readRegion(m, item, s, regionEntry);
  const bool face =
      s.region == InsertSpec::Region::Rectangle || s.region == InsertSpec::Region::Disc;

  // How many: exactly one of count, mass, rate, mass_rate.
  const Entry* how = nullptr;
  for (const char* key : {"count", "mass", "rate", "mass_rate"})
    if (const Entry* h = m.find(key)) {
      if (how)
        fail(h->keyLoc, item.path +
                            ": give one of count, mass, rate (bodies/s) or mass_rate "
                            "(kg/s), not '" +
                            how->key + "' and '" + h->key + "'");
      how = h;
    }
  if (!how) fail(item.loc, item.path + ": missing how many: count, mass, rate or mass_rate");
  const SystemParameter& sys = c.world.system;
  if (const Entry* st = m.find("start")) s.start = nonNegative(*st, "s");
  s.end = s.start;
  const Entry* endEntry = m.find("end");
  if (endEntry) {
    s.end = nonNegative(*endEntry, "s");
    if (!(s.end >= s.start)) fail(endEntry->loc, endEntry->path + ": end must be >= start");
  }
  const bool atRate = how->key == "rate" || how->key == "mass_rate";
  if (atRate && !endEntry)
    fail(how->keyLoc, item.path + ": a rate needs 'end' (s), the time it stops");
  if (atRate && !(s.end > s.start))
    fail(endEntry->loc, endEntry->path + ": a rate needs end > start");
  if (s.start > sys.endTime)
    fail(m.find("start")->loc, item.path + ": start " + num(s.start) +
                                   " s is after the run's end_time " + num(sys.endTime) + " s");
  s.byMass = how->key == "mass" || how->key == "mass_rate";
  const double amount = positive(*how, how->key == "count"  ? ""
                                       : how->key == "mass" ? "kg"
                                       : how->key == "rate" ? "bodies/s"
                                                            : "kg/s");
  if (atRate) s.rate = amount;
  if (const Entry* v = m.find("velocity")) s.velocity = vector3(*v);
  if (face && !(s.velocity.dot(s.axis) > 0))
    fail(m.find("velocity") ? m.find("velocity")->loc : item.loc,
         item.path + ": bodies enter through a face moving along its normal: give a velocity "
                     "with a positive component along the normal");
  s.seed = sys.seed;
  if (const Entry* sd = m.find("seed")) s.seed = unsigned64(*sd);
  if (const Entry* a = m.find("attempts")) s.attempts = int(integer(*a, 1, 1000000));
  if (const Entry* g = m.find("min_gap")) s.gap = nonNegative(*g, "m");

  // The sizes, drawn in the order the bodies will enter.
  const Sizer sizer(c, model, item.loc);
  std::optional<SizeSampler> sampler;
  const Entry* distEntry = m.find("distribution");
  if (distEntry) {
    if (!sizer.hasRadius())
      fail(distEntry->keyLoc, item.path +
                                  ": a distribution sets the diameter through the "
                                  "shape's 'radius'; model '" +
                                  model.name + "' gives none (shape '" + model.shape + "')");
    sampler.emplace(readDistribution(*distEntry));
  }
  // The run's steps (as the kernel takes them): the last insertion step
  // and the amount due by then.
  const double dt = sys.dt;
  const double tLast = std::floor(s.end / dt + 1e-9) * dt;
  const double tFirst = std::ceil(s.start / dt - 1e-9) * dt;
  double target = amount; // bodies or kg
  if (atRate) target = amount * (std::max(tLast, tFirst) - s.start);
  if (how->key == "count" && std::floor(amount) != amount)
    fail(how->loc, how->path + ": a count is a whole number");
  // A bound before drawing: no unbounded allocation from a typo.
  const BodyMass typical = sizer.of(sampler ? std::cbrt(sampler->meanCube()) : 0.0);
  const double expect = s.byMass ? target / std::max(typical.mass, 1e-300) : target;
  if (!(expect <= double(kMaxBodies)))
    fail(how->loc, how->path + ": that is about " + num(expect) + " bodies; at most " +
                       num(double(kMaxBodies)) + " can be inserted");
  if (s.byMass && !(model.density > 0))
    fail(how->keyLoc, item.path + ": insertion by mass needs a model with a density > 0");
  std::uint64_t rng = hashKeys(s.seed, 0x1A5E27ull, std::uint64_t(index));
  s.first = c.world.bodies.size();
  double drawnMass = 0, drawnVolume = 0, largest = 0;
  std::map<double, BodyMass> cache;
  const auto massOf = [&](double size) -> const BodyMass& {
    auto it = cache.find(size);
    return it != cache.end() ? it->second : cache.emplace(size, sizer.of(size)).first->second;
  };
  for (long long n = 0; n < kMaxBodies; ++n) {
    if (!s.byMass && double(n) >= std::floor(target + 1e-9)) break;
    const double size = sampler ? sampler->quantile(uniform01(rng)) : 0.0;
    const BodyMass& bm = massOf(size);
    // By mass: bodies while the total stays within the target (within one body below it).
    if (s.byMass && drawnMass + bm.mass > target * (1 + 1e-12)) break;
    DOStatus b;
    b.model = std::uint32_t(mk);
    b.size = size;
    b.insert = index;
    b.id = nextId++;
    b.loc = item.loc;
    c.world.bodies.push_back(b);
    drawnMass += bm.mass;
    drawnVolume += face ? M_PI * bm.radius * bm.radius : bm.volume;
    largest = std::max(largest, bm.radius);
  }
  s.count = c.world.bodies.size() - s.first;
  s.totalMass = drawnMass;
  if (s.count == 0)
    fail(how->loc, how->path + ": that inserts no body (one body of this model weighs " +
                       num(typical.mass) + " kg)");
  // The region must hold the largest body at all, and a single batch must
  // fit: random placement without overlap jams at a packing fraction of
  // about 0.38 in a volume and 0.547 on a face (random sequential adsorption).
  const Entry& r = *regionEntry;
  bool fits = true;
  switch (s.region) {
  case InsertSpec::Region::Box:
    fits = ((s.hi - s.lo).array() >= 2 * largest).all();
    break;
  case InsertSpec::Region::Cylinder:
    fits = s.radius >= largest && s.height >= 2 * largest;
    break;
  case InsertSpec::Region::Rectangle:
    fits = s.hx >= largest && s.hy >= largest;
    break;
  case InsertSpec::Region::Disc:
    fits = s.radius >= largest;
    break;
  }
  if (!fits)
    fail(r.loc, r.path + ": the region cannot hold a body of bounding diameter " +
                    num(2 * largest) + " m");
  const double jam = face ? 0.547 : 0.38;
  if (!atRate && drawnVolume > jam * capacity)
    fail(r.loc, r.path + ": the " + std::to_string(s.count) + " bodies need " +
                    num(drawnVolume / capacity) + " of the region's " + (face ? "area" : "volume") +
                    ", more than random placement can fill (" + num(jam) +
                    "); enlarge it or insert at a rate");
  // Insertion steps. At a rate, in batches, as LIGGGHTS' insert_every: each
  // insertion step adds bodies (and costs a neighbour rebuild), so a body a
  // step would rebuild every step. A batch waits until the one before has
  // moved a largest diameter on (clear of the next), and is at most half of
  // what random placement can fill, so it finds room; at least one body and
  // one step apart. All at once: once at start, then retried up to 20 times
  // until end.
  if (const Entry* ev = m.find("every")) {
    s.every = positive(*ev, "s");
  } else if (atRate) {
    const double bodiesPerSecond = double(s.count) / std::max(tLast - s.start, dt);
    const double speed = face ? s.velocity.dot(s.axis) : s.velocity.norm();
    const double clear = speed > 0 ? 2 * largest / speed : INFINITY;
    const double perBody = drawnVolume / double(s.count); // area on a face
    const double fit = 0.5 * jam * capacity / perBody / bodiesPerSecond;
    s.every = std::max({dt, 1 / bodiesPerSecond, std::min(clear, fit)});
    s.every = std::min(s.every, std::max(dt, tLast - s.start)); // one at start, one at end
  } else if (s.end > s.start) {
    s.every = std::max(dt, (s.end - s.start) / 20);
  }
  c.world.inserts.push_back(s);
}

} // namespace

void readInserts(Context& c, const Entry& e) {
  BodyId next = 1;
  for (const DOStatus& b : c.world.bodies) next = std::max(next, b.id + 1);
  int index = 0;
  for (const Entry& item : listItems(e, "insert rules {model, box|cylinder|face|disc, ...}"))
    readInsert(c, item, index++, next);
}

} // namespace vedo::host::scenario
