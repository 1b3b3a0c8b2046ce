// What the spheres plugin registers, through the Registrar the host uses.
#include "Registration.hpp"
#include <catch2/catch.hpp>

using namespace vedo;

TEST_CASE("spheres plugin registers the sphere shape and its detector", "[spheres]") {
  Registry registry;
  Registrar r(registry, "spheres");
  spheres::registerAll(r);
  const auto* shape = registry.shapes.find("sphere");
  REQUIRE(shape != nullptr);
  CHECK(shape->plugin == "spheres");
  REQUIRE(shape->params.size() == 1);
  CHECK(shape->params[0].name == "radius");
  CHECK(shape->params[0].unit == "m");
  CHECK(shape->params[0].required);
  CHECK(shape->make(Params()) != nullptr);
  const DetectorFactory* d = registry.detectorFor("sphere", "sphere");
  REQUIRE(d != nullptr);
  CHECK(d->name == "sphere-sphere");
  auto detector = d->make(Params());
  REQUIRE(detector != nullptr);
  CHECK(detector->maxPoints() == 1);
}
