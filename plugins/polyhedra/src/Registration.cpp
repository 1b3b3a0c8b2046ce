#include "Registration.hpp"

#include "PolyhedralContact.hpp"
#include "Polyhedron.hpp"
#include "PolyhedronPlaneDetector.hpp"
#include "PolyhedronPlateDetector.hpp"
#include "PolyhedronPolyhedronDetector.hpp"
#include "PolyhedronSieveDetector.hpp"
#include "PolyhedronSphereDetector.hpp"
#include "Sieve.hpp"

namespace vedo::poly {

namespace {
template <class D>
DetectorFactory detector(std::string name, std::string description, std::string other) {
  DetectorFactory d;
  d.name = std::move(name);
  d.description = std::move(description);
  d.shapeA = "polyhedron"; // i is always the polyhedron
  d.shapeB = std::move(other);
  d.make = [](const Params& p) -> std::unique_ptr<ContactDetector> {
    return std::make_unique<D>(p);
  };
  return d;
}
} // namespace

void registerAll(Registrar& r) {
  r.addShape(makeFactory<Polyhedron, DiscreteObjectType>(
      "polyhedron", "convex polyhedron (box, vertex list or random aggregate), principal frame",
      Polyhedron::specs()));
  r.addShape(makeFactory<Sieve, DiscreteObjectType>(
      "sieve", "square-mesh screen in the local x-y plane (wires of square section)",
      Sieve::specs()));
  r.addDetector(detector<PolyhedronPolyhedronDetector>(
      "polyhedron-polyhedron", "separating axes (faces, Minkowski edge pairs) and face clipping",
      "polyhedron"));
  r.addDetector(detector<PolyhedronPlateDetector>(
      "polyhedron-plate", "the plate as a box: separating axes and face clipping", "plate"));
  r.addDetector(detector<PolyhedronPlaneDetector>("polyhedron-plane",
                                                  "vertices below a one-sided plane", "plane"));
  r.addDetector(detector<PolyhedronSphereDetector>(
      "polyhedron-sphere", "nearest surface point to the sphere centre", "sphere"));
  r.addDetector(detector<PolyhedronSieveDetector>(
      "polyhedron-sieve", "each nearby wire as a box: separating axes and face clipping", "sieve"));
  r.addSolver(makeFactory<PolyhedralContact, ImpactSolver>(
      "polyhedral-contact",
      "per contact point: linear spring on depth, pair-level damping, Coulomb friction with a "
      "tangential spring",
      PolyhedralContact::specs()));
}

} // namespace vedo::poly
