#include "Registration.hpp"

#include "Cylinder.hpp"
#include "Plane.hpp"
#include "Plate.hpp"
#include "PlateWithHole.hpp"
#include "RoundedPlate.hpp"
#include "SphereCylinderDetector.hpp"
#include "SpherePlaneDetector.hpp"
#include "SpherePlateDetector.hpp"
#include "SpherePlateWithHoleDetector.hpp"
#include "SphereRoundedPlateDetector.hpp"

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
  r.addShape(makeFactory<RoundedPlate, DiscreteObjectType>(
      "rounded-plate", "rectangle in the local x-y plane swept by a sphere (rounded edges)",
      RoundedPlate::specs()));
  r.addShape(makeFactory<PlateWithHole, DiscreteObjectType>(
      "plate-with-hole", "plate with a circular hole centred on the body position (outlets)",
      PlateWithHole::specs()));

  r.addDetector(detector<SpherePlateDetector>(
      "sphere-plate", "sphere against the nearest point of a plate (faces, edges, corners)",
      "plate"));
  r.addDetector(
      detector<SpherePlaneDetector>("sphere-plane", "sphere against a one-sided plane", "plane"));
  r.addDetector(detector<SphereCylinderDetector>(
      "sphere-cylinder", "sphere against a cylinder's outside (with caps) or a tube's inside",
      "cylinder"));
  r.addDetector(detector<SphereRoundedPlateDetector>(
      "sphere-rounded-plate", "sphere against a rounded plate (flat faces, rounded edges)",
      "rounded-plate"));
  r.addDetector(detector<SpherePlateWithHoleDetector>(
      "sphere-plate-with-hole",
      "sphere against a plate with a hole; a sphere seated in the hole rests on the rim circle",
      "plate-with-hole"));
}

} // namespace vedo::walls
