#include "Registration.hpp"

#include "Capsule.hpp"
#include "CapsuleCapsuleDetector.hpp"
#include "CapsulePlaneDetector.hpp"
#include "SphereCapsuleDetector.hpp"

namespace vedo::capsules {

namespace {
template <class D>
DetectorFactory detector(std::string name, std::string description, std::string shapeA) {
  DetectorFactory d;
  d.name = std::move(name);
  d.description = std::move(description);
  d.shapeA = std::move(shapeA);
  d.shapeB = "capsule"; // j is always a capsule
  d.make = [](const Params& p) -> std::unique_ptr<ContactDetector> {
    return std::make_unique<D>(p);
  };
  return d;
}
} // namespace

void registerAll(Registrar& r) {
  r.addShape(makeFactory<Capsule, DiscreteObjectType>(
      "capsule", "cylinder with hemispherical ends along local z", Capsule::specs()));
  r.addDetector(detector<SphereCapsuleDetector>(
      "sphere-capsule", "sphere against the nearest point of a capsule's axis segment", "sphere"));
  r.addDetector(detector<CapsuleCapsuleDetector>(
      "capsule-capsule", "two capsules: nearest points of their axis segments", "capsule"));
  // The walls plugin's plane (normal local +z, no row): i is the capsule.
  DetectorFactory plane = detector<CapsulePlaneDetector>(
      "capsule-plane", "capsule against a one-sided plane: a contact under each end that reaches it",
      "capsule");
  plane.shapeB = "plane";
  r.addDetector(std::move(plane));
}

} // namespace vedo::capsules
