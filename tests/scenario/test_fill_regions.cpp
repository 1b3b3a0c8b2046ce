// The scenario side of the generators: random_fill with a cylinder or a cone
// instead of a box, and rings of plates; bad input names its line.
#include "Harness.hpp"
#include "vedo/Error.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

using namespace vedo;

namespace {

const std::string kHead = "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
                          "system: {dt: 1.0e-5, end_time: 1}\n"
                          "models:\n"
                          "  grain: {shape: sphere, radius: 0.004, density: 2500}\n"
                          "  stave: {shape: plate, half_length_x: 0.0267949192431123, "
                          "half_length_y: 0.05, density: 0, behavior: fixed}\n"
                          "objects:\n";

std::string errorOf(const std::string& yaml) {
  try {
    test::harness().read(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST_CASE("random_fill in a cylinder and a cone; a drum of plates around them") {
  const std::string yaml =
      kHead +
      "  - random_fill: {model: grain, count: 300, seed: 5,\n"
      "                  cylinder: {base: [0, 0, 0], axis: [0, 0, 1], radius: 0.1, height: 0.1}}\n"
      "  - random_fill: {model: grain, count: 200, min_gap: 0.001,\n"
      "                  cone: {base: [0, 0, 0.2], axis: [0, 0, 1], radius_base: 0.02,\n"
      "                         radius_top: 0.08, height: 0.1}}\n"
      "  - ring: {model: stave, count: 12, centre: [0, 0, 0.05], radius: 0.1}\n";
  const DOWorld w = test::harness().read(yaml);
  REQUIRE(w.bodies.size() == 512);
  const double r = 0.004;
  int outside = 0;
  for (std::size_t k = 0; k < 300; ++k) {
    const Vec3& p = w.bodies[k].position;
    if (std::hypot(p.x(), p.y()) > 0.1 - r + 1e-12 || p.z() < r || p.z() > 0.1 - r) ++outside;
  }
  const double cosine = 0.1 / std::hypot(0.1, 0.06);
  for (std::size_t k = 300; k < 500; ++k) {
    const Vec3& p = w.bodies[k].position;
    const double z = p.z() - 0.2, wall = 0.02 + 0.6 * z;
    if ((wall - std::hypot(p.x(), p.y())) * cosine < r - 1e-12 || z < r || z > 0.1 - r) ++outside;
  }
  CHECK(outside == 0);
  for (std::size_t k = 500; k < 512; ++k) {
    const DOStatus& b = w.bodies[k];
    CHECK(w.models[b.model].name == "stave");
    const Vec3 radial(b.position.x(), b.position.y(), 0);
    CHECK(radial.norm() == Approx(0.1).epsilon(1e-14));
    CHECK(b.position.z() == Approx(0.05).epsilon(1e-15));
    CHECK((b.orientation * Vec3::UnitZ() + radial / 0.1).norm() < 1e-14); // faces the axis
  }
}

TEST_CASE("random_fill and ring: bad regions name their line and what is allowed") {
  std::string m = errorOf(kHead + "  - random_fill: {model: grain, count: 3,\n"
                                  "      box: {lo: [0, 0, 0], hi: [1, 1, 1]},\n"
                                  "      cylinder: {base: [0, 0, 0], radius: 1, height: 1}}\n");
  INFO(m);
  CHECK(m.find("test.yaml:10") != std::string::npos);
  CHECK(m.find("not 'box' and 'cylinder'") != std::string::npos);
  m = errorOf(kHead + "  - random_fill: {model: grain, count: 3}\n");
  CHECK(m.find("test.yaml:8") != std::string::npos);
  CHECK(m.find("cone: {base, axis, radius_base, radius_top, height}") != std::string::npos);
  m = errorOf(kHead + "  - random_fill: {model: grain, count: 3, cone: {base: [0, 0, 0],\n"
                      "      radius_base: 0, radius_top: 0, height: 1}}\n");
  CHECK(m.find("test.yaml:9") != std::string::npos);
  CHECK(m.find("cannot both be 0") != std::string::npos);
  m = errorOf(kHead + "  - random_fill: {model: grain, count: 3, cylinder: {base: [0, 0, 0],\n"
                      "      radius: 1, hieght: 1}}\n");
  CHECK(m.find("test.yaml:9") != std::string::npos);
  CHECK(m.find("height") != std::string::npos);
  m = errorOf(kHead + "  - random_fill: {model: grain, count: 3000, cylinder: {base: [0, 0, 0],\n"
                      "      radius: 0.01, height: 0.01}}\n");
  CHECK(m.find("test.yaml:8") != std::string::npos);
  CHECK(m.find("too full") != std::string::npos);
  m = errorOf(kHead + "  - ring: {model: stave, count: 4, centre: [0, 0, 0], radius: 0.1,\n"
                      "           tilt: 2}\n");
  CHECK(m.find("test.yaml:9") != std::string::npos);
  CHECK(m.find("(-pi/2, pi/2)") != std::string::npos);
  m = errorOf(kHead + "  - ring: {model: stave, count: 0, centre: [0, 0, 0], radius: 0.1}\n");
  CHECK(m.find("test.yaml:8") != std::string::npos);
}
