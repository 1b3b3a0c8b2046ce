// Mesh files for the tests: triangulations written as ASCII STL, binary STL
// or OBJ into a scratch folder, and the squares, boxes, tubes and grooves
// the tests compare with the analytic walls.
#pragma once

#include "vedo/Types.hpp"
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace meshtest {

using vedo::Scalar;
using vedo::Vec3;
using Tri = std::array<int, 3>;

struct Surface {
  std::vector<Vec3> v;
  std::vector<Tri> t;
};

// One folder per test process, removed when it ends: ctest runs the test
// cases as separate processes in parallel, and two of them writing the same
// box.obj read each other's half-written file.
inline std::string scratch(const std::string& name) {
  struct Folder {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("vedo-meshes-test-" + std::to_string(::getpid()));
    Folder() { std::filesystem::create_directories(path); }
    ~Folder() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Folder dir;
  return (dir.path / name).string();
}

inline std::string writeObj(const Surface& s, const std::string& name) {
  const std::string path = scratch(name);
  std::ofstream o(path);
  o.precision(17);
  o << "# test mesh\no test\n";
  for (const Vec3& x : s.v) o << "v " << x.x() << " " << x.y() << " " << x.z() << "\n";
  for (const Tri& t : s.t) o << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return path;
}

inline std::string writeAsciiStl(const Surface& s, const std::string& name) {
  const std::string path = scratch(name);
  std::ofstream o(path);
  o.precision(17);
  o << "solid test\n";
  for (const Tri& t : s.t) {
    const Vec3 n = (s.v[t[1]] - s.v[t[0]]).cross(s.v[t[2]] - s.v[t[0]]).normalized();
    o << "  facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n    outer loop\n";
    for (int k : t)
      o << "      vertex " << s.v[k].x() << " " << s.v[k].y() << " " << s.v[k].z() << "\n";
    o << "    endloop\n  endfacet\n";
  }
  o << "endsolid test\n";
  return path;
}

// Binary STL; the header deliberately starts with "solid" (as SolidWorks'
// do) so that only the content tells the format.
inline std::string writeBinaryStl(const Surface& s, const std::string& name) {
  const std::string path = scratch(name);
  std::ofstream o(path, std::ios::binary);
  char header[80] = {};
  std::snprintf(header, sizeof header, "solid binary test mesh");
  o.write(header, 80);
  const std::uint32_t n = std::uint32_t(s.t.size());
  o.write(reinterpret_cast<const char*>(&n), 4);
  for (const Tri& t : s.t) {
    float rec[12] = {};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) rec[3 + 3 * k + c] = float(s.v[t[k]][c]);
    o.write(reinterpret_cast<const char*>(rec), 48);
    const std::uint16_t attr = 0;
    o.write(reinterpret_cast<const char*>(&attr), 2);
  }
  return path;
}

inline std::string writeText(const std::string& text, const std::string& name) {
  const std::string path = scratch(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The square [-h, h]^2 at z = 0, normal +z, in two triangles.
inline Surface squareTwo(Scalar h) {
  return {{Vec3(-h, -h, 0), Vec3(h, -h, 0), Vec3(h, h, 0), Vec3(-h, h, 0)}, {{0, 1, 2}, {0, 2, 3}}};
}

// The same square as a fan about its centre with `perSide` segments per side.
inline Surface squareFan(Scalar h, int perSide) {
  Surface s;
  s.v.push_back(Vec3::Zero());
  const Vec3 corner[4] = {Vec3(-h, -h, 0), Vec3(h, -h, 0), Vec3(h, h, 0), Vec3(-h, h, 0)};
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < perSide; ++k)
      s.v.push_back(corner[side] + (corner[(side + 1) % 4] - corner[side]) * (Scalar(k) / perSide));
  const int ring = 4 * perSide;
  for (int k = 0; k < ring; ++k) s.t.push_back({0, 1 + k, 1 + (k + 1) % ring});
  return s;
}

// The Delaunay triangulation (Bowyer-Watson) of the square's corners and
// `points` - 4 random points inside it, drawn with `seed`.
inline Surface squareDelaunay(Scalar h, int points, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Scalar> u(-0.98 * h, 0.98 * h);
  std::vector<Vec3> p{Vec3(-h, -h, 0), Vec3(h, -h, 0), Vec3(h, h, 0), Vec3(-h, h, 0)};
  while (int(p.size()) < points) p.push_back(Vec3(u(rng), u(rng), 0));
  // A super triangle far outside.
  const Scalar big = 1e3 * h;
  const int n = int(p.size());
  p.push_back(Vec3(-big, -big, 0));
  p.push_back(Vec3(big, -big, 0));
  p.push_back(Vec3(0, big, 0));
  std::vector<Tri> tris{{n, n + 1, n + 2}};
  auto inCircle = [&](const Tri& t, const Vec3& q) {
    const Vec3 &a = p[t[0]], &b = p[t[1]], &c = p[t[2]];
    const Scalar ax = a.x() - q.x(), ay = a.y() - q.y(), bx = b.x() - q.x(), by = b.y() - q.y(),
                 cx = c.x() - q.x(), cy = c.y() - q.y();
    const Scalar det = (ax * ax + ay * ay) * (bx * cy - cx * by) -
                       (bx * bx + by * by) * (ax * cy - cx * ay) +
                       (cx * cx + cy * cy) * (ax * by - bx * ay);
    const Scalar orient = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    return orient > 0 ? det > 0 : det < 0;
  };
  for (int k = 0; k < n; ++k) {
    std::vector<Tri> keep, bad;
    for (const Tri& t : tris) (inCircle(t, p[k]) ? bad : keep).push_back(t);
    std::vector<std::array<int, 2>> edges;
    for (const Tri& t : bad)
      for (int e = 0; e < 3; ++e) {
        const std::array<int, 2> ed{t[e], t[(e + 1) % 3]};
        bool shared = false;
        for (const Tri& o : bad) {
          if (&o == &t) continue;
          for (int f = 0; f < 3; ++f)
            shared = shared || (o[f] == ed[1] && o[(f + 1) % 3] == ed[0]) ||
                     (o[f] == ed[0] && o[(f + 1) % 3] == ed[1]);
        }
        if (!shared) edges.push_back(ed);
      }
    for (const auto& ed : edges) keep.push_back({ed[0], ed[1], k});
    tris.swap(keep);
  }
  Surface s;
  s.v.assign(p.begin(), p.begin() + n);
  for (Tri t : tris) {
    if (t[0] >= n || t[1] >= n || t[2] >= n) continue;
    // Counter-clockwise seen from +z: normal +z.
    const Vec3 &a = p[t[0]], &b = p[t[1]], &c = p[t[2]];
    if ((b - a).cross(c - a).z() < 0) std::swap(t[1], t[2]);
    s.t.push_back(t);
  }
  return s;
}

inline Scalar area(const Surface& s) {
  Scalar a = 0;
  for (const Tri& t : s.t) a += 0.5 * (s.v[t[1]] - s.v[t[0]]).cross(s.v[t[2]] - s.v[t[0]]).norm();
  return a;
}

// The closed box [-h, h]^3, faces outward, two triangles per face.
inline Surface box(const Vec3& h) {
  Surface s;
  for (int k = 0; k < 8; ++k)
    s.v.push_back(Vec3(k & 1 ? h.x() : -h.x(), k & 2 ? h.y() : -h.y(), k & 4 ? h.z() : -h.z()));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    s.t.push_back({q[0], q[1], q[2]});
    s.t.push_back({q[0], q[2], q[3]});
  }
  return s;
}

// An open tube of radius R (vertices on the circle), half length L along z,
// `facets` flat facets, the first corner at angle `start`.
inline Surface tube(Scalar R, Scalar L, int facets, Scalar start) {
  Surface s;
  for (int k = 0; k < facets; ++k) {
    const Scalar a = start + 2 * M_PI * k / facets;
    s.v.push_back(Vec3(R * std::cos(a), R * std::sin(a), -L));
    s.v.push_back(Vec3(R * std::cos(a), R * std::sin(a), L));
  }
  for (int k = 0; k < facets; ++k) {
    const int a = 2 * k, b = 2 * ((k + 1) % facets);
    s.t.push_back({a, b, b + 1});
    s.t.push_back({a, b + 1, a + 1});
  }
  return s;
}

// A V-groove along y: two faces rising at `angle` from the horizontal on
// either side of the line x = z = 0, each `w` wide (horizontally) and 2 L long.
inline Surface groove(Scalar angle, Scalar w, Scalar L) {
  const Scalar z = w * std::tan(angle);
  return {{Vec3(0, -L, 0), Vec3(0, L, 0), Vec3(-w, -L, z), Vec3(-w, L, z), Vec3(w, -L, z),
           Vec3(w, L, z)},
          {{0, 1, 3}, {0, 3, 2}, {0, 4, 5}, {0, 5, 1}}};
}

} // namespace meshtest
