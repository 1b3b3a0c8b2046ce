// Meshes against the analytic walls they triangulate, with the linear
// spring-dashpot law:
//  - a closed mesh box and the box of six plates give the same rebound of a
//    sphere thrown at a face, and into a corner (three faces at once);
//  - a sphere dropped into a V-groove rests on both faces, each pushing
//    m g / (2 cos a) (statics, frictionless), with two contacts;
//  - a sphere resting inside a tube of N facets sits where the analytic
//    tube holds it to within the chord error s = R (1 - cos(pi / N)), and
//    exactly where statics puts it on the faceted surface: on a facet's
//    middle one contact, in the concave edge between two facets two.
#include "MeshTestSupport.hpp"
#include "ScenarioText.hpp"
#include "vedo/Simulation.hpp"

#include <catch2/catch.hpp>

using namespace vedo;
using namespace meshtest;

namespace {

const double g = 9.81, kn = 1e4;

std::string quat(const Quat& q) {
  std::ostringstream s;
  s.precision(17);
  s << "[" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z() << "]";
  return s.str();
}

// The velocity after the sphere has left every wall again.
Vec3 reboundVelocity(Simulation& s) {
  bool touched = false;
  while (s.time() < 1.0) {
    s.step();
    const std::size_t n = s.groups[0].contactsNow;
    touched = touched || n > 0;
    if (touched && n == 0) break;
  }
  REQUIRE(touched);
  return s.bodies.v[s.indexOf(1)];
}

void sameRebound(const Vec3& start, const Vec3& v) {
  loadMeshes();
  const double a = 0.05;
  const std::string file = writeObj(box(Vec3::Constant(a)), "box.obj");
  Ball b;
  b.x = start;
  b.v = v;
  const Vec3 none = Vec3::Zero();
  Assembly mesh = test::harness().assemble(
      scenario(b, "shape: mesh, file: " + file, {"position: [0, 0, 0]"}, 0.3, 0.4, none, kn));
  // Six plates on the faces: local +z along +-x, +-y, +-z.
  const Quat alongX(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));
  const Quat alongY(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()));
  std::vector<std::string> plates;
  for (int side : {-1, 1}) {
    plates.push_back("position: " + vec(Vec3(side * a, 0, 0)) + ", orientation: " + quat(alongX));
    plates.push_back("position: " + vec(Vec3(0, side * a, 0)) + ", orientation: " + quat(alongY));
    plates.push_back("position: " + vec(Vec3(0, 0, side * a)));
  }
  const std::string plate =
      "shape: plate, half_length_x: " + std::to_string(a) + ", half_length_y: " + std::to_string(a);
  Assembly plane = test::harness().assemble(scenario(b, plate, plates, 0.3, 0.4, none, kn));
  const Vec3 vm = reboundVelocity(*mesh.simulation), vp = reboundVelocity(*plane.simulation);
  const Vec3 wm = mesh.simulation->bodies.w[mesh.simulation->indexOf(1)];
  const Vec3 wp = plane.simulation->bodies.w[plane.simulation->indexOf(1)];
  INFO("mesh " << vm.transpose() << ", plates " << vp.transpose());
  // e across the +x face (which both throws hit).
  const double em = -vm.x() / v.x(), ep = -vp.x() / v.x();
  CHECK(em > 0.1);
  CHECK(em < 0.99);
  CHECK(std::abs(em - ep) <= 1e-9);
  CHECK((vm - vp).norm() <= 1e-9 * v.norm());
  CHECK((wm - wp).norm() <= 1e-9 * v.norm() / b.radius);
}

} // namespace

TEST_CASE("meshes: a closed mesh box and six plates give the same rebound off a face") {
  // Oblique, near a face's diagonal (the shared edge of its two triangles).
  sameRebound(Vec3(0.0, 0.01, 0.011), Vec3(0.8, 0.3, 0.31));
}

TEST_CASE("meshes: a closed mesh box and six plates give the same rebound out of a corner") {
  sameRebound(Vec3(0.02, 0.02, 0.02), Vec3(0.5, 0.45, 0.4));
}

TEST_CASE("meshes: a sphere in a V-groove rests on both faces with the forces of statics") {
  loadMeshes();
  const double angle = 0.5; // rad, faces from the horizontal
  const std::string file = writeAsciiStl(groove(angle, 0.05, 0.05), "groove.stl");
  Ball b;
  const double m = b.mass(), each = m * g / (2 * std::cos(angle)), delta = each / kn;
  const double zRest = (b.radius - delta) / std::cos(angle);
  b.x = Vec3(0.002, 0.01, zRest + 0.003);
  Assembly a = test::harness().assemble(scenario(
      b, "shape: mesh, file: " + file, {"position: [0, 0, 0]"}, 0.0, 0.7, Vec3(0, 0, -g), kn));
  Simulation& s = *a.simulation;
  s.setContactCapture(true);
  while (s.time() < 0.3) s.step();
  const Vec3 x = s.bodies.x[s.indexOf(1)];
  CHECK(std::abs(x.x()) <= 1e-9 * b.radius);
  CHECK(std::abs(x.z() - zRest) <= 1e-9 * b.radius);
  const auto& contacts = s.capturedContacts();
  REQUIRE(contacts.size() == 2);
  for (const ContactSample& c : contacts) {
    CHECK(c.force.norm() == Approx(each).epsilon(1e-9));
    CHECK(std::abs(c.force.y()) <= 1e-9 * each); // along the faces' normals
  }
  CHECK((contacts[0].force + contacts[1].force - Vec3(0, 0, m * g)).norm() <= 1e-9 * m * g);
}

namespace {
// Rest height of a sphere in a tube along world y (its bottom at -z).
double restInTube(const std::string& wall, double friction = 0) {
  Ball b;
  b.x = Vec3(0.0, 0.0, -0.09 + 0.002);
  Assembly a =
      test::harness().assemble(scenario(b, wall,
                                        {"position: [0, 0, 0], orientation: " +
                                         quat(Quat(Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX())))},
                                        friction, 0.7, Vec3(0, 0, -g), kn));
  Simulation& s = *a.simulation;
  while (s.time() < 0.3) s.step();
  CHECK(std::abs(s.bodies.x[s.indexOf(1)].x()) <= 1e-9);
  return s.bodies.x[s.indexOf(1)].z();
}
} // namespace

TEST_CASE("meshes: inside a faceted tube a sphere rests within the chord error of the analytic") {
  loadMeshes();
  const double R = 0.1, L = 0.05;
  const int N = 64;
  const double half = M_PI / N, chord = R * (1 - std::cos(half));
  Ball b;
  const double m = b.mass(), delta = m * g / kn;
  // Tube along local z, turned so that local z is world y and local +y is
  // world -z: the bottom is at angle pi/2 in the tube's frame.
  const double analytic = restInTube("shape: cylinder, radius: 0.1, half_length: 0.05, "
                                     "side: inner");
  CHECK(analytic == Approx(-(R - b.radius + delta)).epsilon(1e-9));
  {
    // A facet's middle at the bottom: one face at R cos(pi/N) from the axis.
    const std::string file =
        writeBinaryStl(tube(R, L, N, M_PI / 2 - half), "tube-facet-bottom.stl");
    const double z = restInTube("shape: mesh, file: " + file);
    // Binary STL stores float32 corners: the facet's plane is there to ~1e-8.
    CHECK(z == Approx(-(R * std::cos(half) - b.radius + delta)).epsilon(1e-6));
    CHECK(std::abs(z - analytic) <= chord);
  }
  {
    // An edge between two facets at the bottom: the sphere sits in the
    // concave edge on both, each pushing m g / (2 cos(pi/N)).
    const std::string file = writeObj(tube(R, L, N, M_PI / 2), "tube-edge-bottom.obj");
    const double each = m * g / (2 * std::cos(half)) / kn;
    const double rho = R - (b.radius - each) / std::cos(half);
    const double z = restInTube("shape: mesh, file: " + file);
    CHECK(z == Approx(-rho).epsilon(1e-9));
    CHECK(std::abs(z - analytic) <= chord);
  }
}
