#include "Mesh.hpp"

#include "MeshContacts.hpp"
#include "MeshLibrary.hpp"
#include "vedo/Error.hpp"
#include <filesystem>
#include <iostream>
#include <limits>
#include <string_view>

namespace vedo::meshes {

ParamSpecs Mesh::specs() {
  const double inf = std::numeric_limits<double>::infinity();
  return {
      requiredText("file", "STL (binary or ASCII) or Wavefront OBJ file, relative to the "
                           "scenario's folder; the format is read from the content"),
      exclusiveMin(scalarParam("scale", "-", 1.0, 0.0, inf,
                               "factor from the file's units to m (0.001 for a CAD file in mm)")),
      scalarParam("max_triangles", "-", 2e7, 1, 2e9,
                  "refuse files with more triangles (or larger than such a file can be)"),
  };
}

std::vector<Scalar> Mesh::shapeRow(const Params& p) const {
  const SourceLoc at = p.loc("file");
  const std::string& given = p.text("file");
  namespace fs = std::filesystem;
  // Relative to the scenario file, as body files are.
  const fs::path base = fs::path(at.file).parent_path();
  const std::string path =
      (fs::path(given).is_absolute() ? fs::path(given) : base / given).lexically_normal().string();
  const Scalar scale = p.scalar("scale");
  const std::size_t cap = std::size_t(p.scalar("max_triangles"));
  try {
    const std::string bytes = readMeshBytes(path, cap);
    const std::uint64_t hash = std::hash<std::string_view>{}(bytes);
    const std::size_t idx = MeshLibrary::instance().add(hash, bytes.size(), scale, [&] {
      TriangleMesh m = buildMesh(parseMesh(bytes, cap), scale, path);
      if (m.inconsistentEdges > 0)
        std::cerr << at.str() << ": warning: mesh file '" << path << "': " << m.inconsistentEdges
                  << " shared edges join triangles of opposite orientation (inconsistent "
                     "normals); contact is two-sided and unaffected, but the faces' normals "
                     "in the output do not all point the same way\n";
      return m;
    });
    return {Scalar(idx), scale, Scalar(MeshLibrary::instance().get(idx).triangles.size())};
  } catch (const MeshFileError& e) {
    throw InputError(at, "mesh file '" + path + "': " + e.what());
  }
}

const TriangleMesh& Mesh::mesh(const Scalar* row) {
  return MeshLibrary::instance().get(std::size_t(row[Library]));
}

MassProperties Mesh::massProperties(const Scalar* row) const {
  MassProperties m;
  // A surface: no volume, so no mass; the kernel then allows only fixed and
  // prescribed behaviours.
  m.volume = 0;
  m.inertiaPerMass = Vec3::Zero();
  m.boundingRadius = mesh(row).radius;
  m.finite = true;
  return m;
}

Scalar Mesh::surfaceDistance(const BodyStore& b, Index body, const Scalar* row,
                             const Vec3& p) const {
  thread_local std::vector<Index> near;
  const Vec3 local = b.q[body].conjugate() * (p - b.x[body]);
  return surfaceDistanceBound(mesh(row), local, near);
}

bool Mesh::surfaceWithin(const BodyStore& b, Index body, const Scalar* row, const Vec3& p,
                         Scalar reach) const {
  const Vec3 local = b.q[body].conjugate() * (p - b.x[body]);
  return meshes::surfaceWithin(mesh(row), local, reach);
}

void Mesh::bounds(const BodyStore& b, Index body, const Scalar* row, Vec3& lo, Vec3& hi) const {
  const TriangleMesh& m = mesh(row);
  const Mat3 rot = b.q[body].toRotationMatrix();
  const Vec3 centre = 0.5 * (m.lo + m.hi), half = 0.5 * (m.hi - m.lo);
  const Vec3 e = rot.cwiseAbs() * half;
  lo = b.x[body] + rot * centre - e;
  hi = b.x[body] + rot * centre + e;
}

SurfaceTriangles Mesh::surfaceTriangles(const Scalar* row, const DrawingRegion&) const {
  const TriangleMesh& m = mesh(row);
  return {m.vertices, m.triangles};
}

Scalar Mesh::displaySize(const Scalar* row) const {
  return mesh(row).radius;
}

} // namespace vedo::meshes
