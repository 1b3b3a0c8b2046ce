#include "Registration.hpp"

#include "Cylinder.hpp"
#include "Plane.hpp"
#include "Plate.hpp"
#include "SphereCylinderDetector.hpp"
#include "SpherePlaneDetector.hpp"
#include "SpherePlateDetector.hpp"

namespace vedo::walls {

namespace {
template <class D>
DetectorFactory detector(std::string name, std::string description, std::string shape) {
  DetectorFactory d;
  d.name = std::move(name);
  d.description = std::move(description);
  d.shapeA = "sphere"; // i is always the sphere
  d.shapeB = std::move(shape);
  d.make = [](const Params& p) -> std::unique_ptr<ContactDetector> {
    return std::make_unique<D>(p);
  };
  return d;
}
} // namespace

void registerAll(Registrar& r) {
  r.addShape(makeFactory<Plate, DiscreteObjectType>(
      "plate", "rectangle in the local x-y plane (normal local +z), optionally thick",
      Plate::specs()));
  r.addShape(makeFactory<Plane, DiscreteObjectType>(
      "plane", "unbounded plane through the body position, normal local +z", Plane::specs()));
  r.addShape(makeFactory<Cylinder, DiscreteObjectType>(
      "cylinder", "finite cylinder along local z, touched from outside or inside",
      Cylinder::specs()));

  r.addDetector(detector<SpherePlateDetector>(
      "sphere-plate", "sphere against the nearest point of a plate (faces, edges, corners)",
      "plate"));
  r.addDetector(
      detector<SpherePlaneDetector>("sphere-plane", "sphere against a one-sided plane", "plane"));
  r.addDetector(detector<SphereCylinderDetector>(
      "sphere-cylinder", "sphere against a cylinder's outside (with caps) or a tube's inside",
      "cylinder"));
}

} // namespace vedo::walls
