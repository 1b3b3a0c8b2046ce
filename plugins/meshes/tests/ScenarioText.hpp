// Scenario text for the mesh tests: one sphere and walls of any shape, with
// the linear spring-dashpot-friction law, run in-process by the harness.
#pragma once

#include "Harness.hpp"
#include <sstream>
#include <string>

namespace meshtest {

inline std::string vec(const vedo::Vec3& v) {
  std::ostringstream s;
  s.precision(17);
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

inline void loadMeshes() {
  static bool once = [] {
    vedo::test::harness().loader().load("meshes", vedo::SourceLoc{"test", 0, 0});
    return true;
  }();
  (void)once;
}

struct Ball {
  double radius = 0.01, density = 2500;
  vedo::Vec3 x = vedo::Vec3::Zero(), v = vedo::Vec3::Zero(), w = vedo::Vec3::Zero();
  double mass() const { return 4.0 / 3.0 * M_PI * radius * radius * radius * density; }
};

// `wallModel` is the wall model's map body ("shape: mesh, file: ..."),
// `walls` the object lines for it (each "{model: wall, ...}").
inline std::string scenario(const Ball& b, const std::string& wallModel,
                            const std::vector<std::string>& walls, double friction,
                            double dampingRatio, const vedo::Vec3& g, double kn = 1e4,
                            double dt = 2e-5, const std::string& behavior = "behavior: fixed") {
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres, walls, meshes, contact-laws]\n"
    << "system: {dt: " << dt << ", end_time: 10, fields: [{type: gravity, g: " << vec(g) << "}]}\n"
    << "models:\n  ball: {shape: sphere, radius: " << b.radius << ", density: " << b.density
    << "}\n"
    << "  wall: {" << wallModel << ", density: 0, " << behavior << "}\n"
    << "objects:\n  - {model: ball, id: 1, position: " << vec(b.x) << ", velocity: " << vec(b.v)
    << ", angular_velocity: " << vec(b.w) << "}\n";
  int id = 2;
  for (const std::string& w : walls) y << "  - {model: wall, id: " << id++ << ", " << w << "}\n";
  y << "interactions:\n  - between: [ball, wall]\n"
    << "    solver: spring-dashpot-friction\n"
    << "    params: {kn: " << kn << ", damping_ratio: " << dampingRatio
    << ", friction: " << friction << "}\n";
  return y.str();
}

} // namespace meshtest
