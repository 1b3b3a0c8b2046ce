#include "Registration.hpp"

#include "Sphere.hpp"
#include "SphereSphereDetector.hpp"

namespace vedo::spheres {

void registerAll(Registrar& r) {
  r.addShape(makeFactory<Sphere, DiscreteObjectType>("sphere", "solid sphere", Sphere::specs()));

  DetectorFactory d;
  d.name = "sphere-sphere";
  d.description = "two spheres: contact on the line of centres";
  d.shapeA = "sphere";
  d.shapeB = "sphere";
  d.make = [](const Params& p) -> std::unique_ptr<ContactDetector> {
    return std::make_unique<SphereSphereDetector>(p);
  };
  r.addDetector(std::move(d));
}

} // namespace vedo::spheres
