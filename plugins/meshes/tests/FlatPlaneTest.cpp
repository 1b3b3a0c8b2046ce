// A sphere sliding, then rolling, across a flat square triangulated three
// ways (two triangles; a fan about the centre, so it crosses the centre
// vertex and many edges; a Delaunay triangulation of 500 random points, with
// its many slivers) follows the analytic plane step for step: force, torque,
// position, velocity and spin within 1e-12 relative over the whole path,
// with one contact at every step and an unbroken tangential history (a
// history reset at an edge would show in the torque at once).
#include "MeshTestSupport.hpp"
#include "ScenarioText.hpp"
#include "vedo/Simulation.hpp"

#include <catch2/catch.hpp>

using namespace vedo;
using namespace meshtest;

namespace {

const double h = 0.1; // half side of the square

// |a - b| against the scale of the quantity (a zero reference is compared
// with the quantity's typical size instead).
bool near(const Vec3& a, const Vec3& b, double scale) {
  return (a - b).norm() <= 1e-12 * std::max(b.norm(), scale);
}

void followsPlane(const Surface& s, const std::string& name, const Quat& tilt,
                  const std::string& behavior = "behavior: fixed") {
  loadMeshes();
  INFO(name << ": " << s.t.size() << " triangles");
  CHECK(area(s) == Approx(4 * h * h).epsilon(1e-12));
  const std::string file = writeObj(s, name + ".obj");
  Ball b;
  const double m = b.mass(), g = 9.81, kn = 1e4, delta = m * g / kn;
  // Across the square diagonally, starting to slide with back-spin so that
  // friction first brakes it, then it rolls.
  b.x = tilt * Vec3(-0.8 * h, -0.5 * h, b.radius - delta);
  b.v = tilt * Vec3(1.0, 0.6, 0.0);
  b.w = tilt * Vec3(5, -10, 5);
  const std::string pose = "position: [0, 0, 0], orientation: [" + std::to_string(tilt.w()) + ", " +
                           std::to_string(tilt.x()) + ", " + std::to_string(tilt.y()) + ", " +
                           std::to_string(tilt.z()) + "]";
  const Vec3 gravity(0, 0, -g);
  Assembly plane = test::harness().assemble(
      scenario(b, "shape: plane", {pose}, 0.3, 0.3, gravity, kn, 2e-5, behavior));
  Assembly mesh = test::harness().assemble(
      scenario(b, "shape: mesh, file: " + file, {pose}, 0.3, 0.3, gravity, kn, 2e-5, behavior));
  Simulation &a = *plane.simulation, &c = *mesh.simulation;
  const double fScale = m * g, tScale = m * g * b.radius;
  std::size_t steps = 0, worst = 0;
  double worstRel = 0;
  while (a.time() < 0.15) {
    a.step();
    c.step();
    ++steps;
    const Index ia = a.indexOf(1), ic = c.indexOf(1);
    const bool ok = c.groups[0].contactsNow == 1 && near(c.bodies.f[ic], a.bodies.f[ia], fScale) &&
                    near(c.bodies.t[ic], a.bodies.t[ia], tScale) &&
                    near(c.bodies.x[ic], a.bodies.x[ia], h) &&
                    near(c.bodies.v[ic], a.bodies.v[ia], 1.0) &&
                    near(c.bodies.w[ic], a.bodies.w[ia], 1.0 / b.radius);
    const double rel = (c.bodies.x[ic] - a.bodies.x[ia]).norm() / h;
    if (rel > worstRel) worstRel = rel, worst = steps;
    if (!ok) {
      INFO("step " << steps << " t " << a.time());
      CHECK(c.groups[0].contactsNow == 1);
      CHECK(c.bodies.f[ic] == a.bodies.f[ia]);
      CHECK(c.bodies.t[ic] == a.bodies.t[ia]);
      REQUIRE(ok);
    }
  }
  // The path crossed the square: from x = -0.8 h to beyond 0.
  const Vec3 end = tilt.conjugate() * c.bodies.x[c.indexOf(1)];
  if (behavior == "behavior: fixed") {
    CHECK(end.x() > 0);
    CHECK(end.y() > 0);
  }
  // It rolls at the end (v = w x r): friction did act, through the history.
  const Vec3 v = tilt.conjugate() * c.bodies.v[c.indexOf(1)],
             w = tilt.conjugate() * c.bodies.w[c.indexOf(1)];
  // (The tangential spring leaves a small elastic slip.)
  if (tilt.w() == 1 && behavior == "behavior: fixed")
    CHECK((v + w.cross(Vec3(0, 0, -b.radius))).norm() < 1e-2 * v.norm());
  CHECK(worstRel <= 1e-12);
  (void)worst;
}

} // namespace

TEST_CASE("meshes: a sphere on a square of two triangles follows the analytic plane") {
  followsPlane(squareTwo(h), "square-two", Quat::Identity());
}

TEST_CASE("meshes: a sphere on a fan-triangulated square follows the analytic plane") {
  followsPlane(squareFan(h, 8), "square-fan", Quat::Identity());
}

TEST_CASE("meshes: a sphere on a Delaunay triangulation of 500 points follows the plane") {
  followsPlane(squareDelaunay(h, 500, 7), "square-delaunay", Quat::Identity());
}

TEST_CASE("meshes: on a tilted, turned square the mesh still follows the tilted plane") {
  // A turned and tilted pose: the mesh's normal and the plane's come from
  // the same quaternion by different arithmetic, so equal to round-off only.
  const Quat tilt = Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 0.5).normalized()));
  followsPlane(squareDelaunay(h, 500, 7), "square-delaunay-tilted", tilt);
}

TEST_CASE("meshes: a turning, gliding triangulated square follows the same prescribed plane") {
  // Prescribed: turning about its normal (a turntable) and gliding along
  // it; the triangles move under the sphere, the grid stays in the body
  // frame, and the contact still equals the plane's.
  followsPlane(squareDelaunay(h, 500, 9), "square-turntable", Quat::Identity(),
               "behavior: {law: prescribed, angular_velocity: [0, 0, 3], velocity: [0.05, 0, 0]}");
}

TEST_CASE("meshes: a triangulated conveyor belt drives the sphere as the analytic belt does") {
  // surface_velocity: the triangles stay put while their surface moves (a
  // belt along x, and a spin about the normal, a turntable whose geometry
  // never turns); friction carries the sphere along with the plane's force.
  followsPlane(squareDelaunay(h, 500, 11), "square-belt", Quat::Identity(),
               "behavior: {law: surface_velocity, velocity: [-0.4, 0.2, 0], angular_velocity: "
               "[0, 0, 3]}");
}
