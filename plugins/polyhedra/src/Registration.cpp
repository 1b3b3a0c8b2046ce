#include "Registration.hpp"

#include "PolyhedralContact.hpp"
#include "Polyhedron.hpp"
#include "PolyhedronPlaneDetector.hpp"
#include "PolyhedronPlateDetector.hpp"
#include "PolyhedronPolyhedronDetector.hpp"
#include "PolyhedronSieveDetector.hpp"
#include "PolyhedronSphereDetector.hpp"
#include "Shaker.hpp"
#include "Sieve.hpp"
#include "SievePassing.hpp"
#include "SphereSieveDetector.hpp"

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
  {
    DetectorFactory d;
    d.name = "sphere-sieve";
    d.description = "each nearby wire as a box: the closest point to the sphere's centre, "
                    "faces shared by two wires skipped";
    d.shapeA = "sphere";
    d.shapeB = "sieve";
    d.make = [](const Params& p) -> std::unique_ptr<ContactDetector> {
      return std::make_unique<SphereSieveDetector>(p);
    };
    r.addDetector(std::move(d));
  }
  r.addSolver(makeFactory<PolyhedralContact, ImpactSolver>(
      "polyhedral-contact",
      "per contact point: linear spring on depth, pair-level damping, Coulomb friction with a "
      "tangential spring",
      PolyhedralContact::specs()));
  r.addMotionLaw(makeFactory<Shaker, MotionLaw>(
      "shaker",
      "sieve shaker: per axis x0 + A (sin(2 pi f t + phase) - sin(phase)), own amplitude, "
      "frequency and phase per axis; forces do not affect it",
      Shaker::specs()));
  r.addMeasurement(makeFactory<SievePassing, Measurement>(
      "sieve-passing",
      "sieve analysis: mass percent of a group of polyhedra passing each sieve over time; "
      "summary: final percent passing and input gradation per sieve, aggregates on the wrong "
      "side, time of the last change",
      SievePassing::specs()));
}

} // namespace vedo::poly
