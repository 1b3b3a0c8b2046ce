#include "PlateWithHole.hpp"

#include "HoleSurface.hpp"
#include "vedo/Error.hpp"
#include <cmath>
#include <limits>
#include <sstream>

namespace vedo::walls {

ParamSpecs PlateWithHole::specs() {
  ParamSpecs s = Plate::specs();
  ParamSpec r = requiredScalar("hole_radius", "m", 0.0, std::numeric_limits<double>::infinity(),
                               "radius of the hole centred on the body position; below both "
                               "half lengths");
  r.minExclusive = true;
  s.push_back(r);
  return s;
}

std::vector<Scalar> PlateWithHole::shapeRow(const Params& p) const {
  std::vector<Scalar> row = Plate::shapeRow(p);
  const Scalar R = p.scalar("hole_radius");
  if (!(R > 0) || !std::isfinite(R)) throw Error("plate-with-hole: hole_radius must be positive");
  // A hole reaching an edge would cut the rim circle open; the geometry
  // (and the detector) assume a whole circle inside the plate.
  if (!(R < std::min(row[HalfX], row[HalfY]))) {
    std::ostringstream m;
    m << "plate-with-hole: hole_radius " << R << " m must be below both half lengths ("
      << row[HalfX] << " and " << row[HalfY] << " m), so that the hole lies inside the plate";
    throw InputError(p.loc("hole_radius"), m.str());
  }
  row.push_back(R);
  return row;
}

MassProperties PlateWithHole::massProperties(const Scalar* row) const {
  // The plate's less a cylinder of the plate's thickness (a lamina's, per
  // area, when the thickness is 0).
  MassProperties m = Plate::massProperties(row);
  const Scalar a = 2 * row[HalfX], b = 2 * row[HalfY], t = row[Thickness], R = row[HoleRadius];
  const Scalar plate = a * b, hole = M_PI * R * R; // areas
  const Vec3 holeInertia(R * R / 4 + t * t / 12, R * R / 4 + t * t / 12, R * R / 2);
  m.inertiaPerMass = (plate * m.inertiaPerMass - hole * holeInertia) / (plate - hole);
  m.volume = (plate - hole) * t;
  return m;
}

Scalar PlateWithHole::surfaceDistance(const BodyStore& b, Index body, const Scalar* row,
                                      const Vec3& p) const {
  const Vec3 local = b.q[body].conjugate() * (p - b.x[body]);
  return nearestOnHoledPlate(local, halfExtents(row), row[HoleRadius]).distance;
}

std::vector<std::string> PlateWithHole::rowNames() const {
  std::vector<std::string> names = Plate::rowNames();
  names.push_back("hole_radius");
  return names;
}

} // namespace vedo::walls
