// Every bad mesh file is refused with the scenario location, the file and
// what is wrong, naming the triangle (and line, in text formats); the same
// triangles in every format read to the same mesh.
#include "MeshReader.hpp"
#include "MeshTestSupport.hpp"
#include "ScenarioText.hpp"
#include "TriangleMesh.hpp"

#include <catch2/catch.hpp>

using namespace vedo;
using namespace meshtest;
using Catch::Matchers::Contains;

namespace {
std::string loadError(const std::string& path, const std::string& extra = "") {
  loadMeshes();
  Ball b;
  b.x = Vec3(0, 0, 1);
  try {
    test::harness().assemble(scenario(b, "shape: mesh, file: " + path + extra,
                                      {"position: [0, 0, 0]"}, 0.3, 0.3, Vec3::Zero()));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
} // namespace

TEST_CASE("meshes: the three formats, told apart by content, read to the same mesh") {
  const Surface s = squareDelaunay(1.0, 40, 3);
  const std::string paths[3] = {writeObj(s, "same.obj"), writeAsciiStl(s, "same.stl"),
                                writeBinaryStl(s, "same.bin.stl")};
  // Extensions swapped: the content decides.
  std::filesystem::copy_file(paths[0], scratch("same-obj.stl"),
                             std::filesystem::copy_options::overwrite_existing);
  const char* formats[3] = {"OBJ", "ASCII STL", "binary STL"};
  for (int k = 0; k < 3; ++k) {
    const auto soup = meshes::parseMesh(meshes::readMeshBytes(paths[k], 1000), 1000);
    CHECK(soup.format == formats[k]);
    const auto m = meshes::buildMesh(soup, 2.0, paths[k]);
    CHECK(m.triangles.size() == s.t.size());
    CHECK(m.vertices.size() == s.v.size()); // STL's repeated corners welded
    CHECK(m.patches == 1);
    CHECK(m.inconsistentEdges == 0);
    CHECK(m.hi.x() == Approx(2.0).epsilon(1e-6)); // scaled
  }
  CHECK(meshes::parseMesh(meshes::readMeshBytes(scratch("same-obj.stl"), 1000), 1000).format ==
        "OBJ");
}

TEST_CASE("meshes: a missing or empty file is refused with the scenario location") {
  const std::string missing = loadError(scratch("no-such-file.stl"));
  CHECK_THAT(missing, Contains("test.yaml:"));
  CHECK_THAT(missing, Contains("no-such-file.stl': no such file"));
  CHECK_THAT(loadError(writeText("", "empty.stl")), Contains("empty.stl': the file is empty"));
  CHECK_THAT(loadError(writeText("solid x\nendsolid x\n", "nofacets.stl")),
             Contains("has no triangles"));
  CHECK_THAT(loadError(std::filesystem::temp_directory_path().string()),
             Contains("not a regular file"));
}

TEST_CASE("meshes: unreadable content names the line") {
  CHECK_THAT(loadError(writeText("solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"
                                 "   vertex 1 0 0\n   vertex 1 1 0\n   vertex 0 1 0\n",
                                 "quad.stl")),
             Contains("line 7: triangle 1 (STL facets are triangles: three vertices): expected "
                      "'endloop', found 'vertex'"));
  CHECK_THAT(loadError(writeText("v 0 0 0\nv 1 0 zero\n", "word.obj")),
             Contains("line 2: vertex 2: expected a number, found 'zero'"));
  CHECK_THAT(loadError(writeText("v 0 0 0\nv 1 0 0\nf 1 2 3\n", "range.obj")),
             Contains("line 3: face refers to vertex 3, but 2 vertices are defined above it"));
  CHECK_THAT(loadError(writeText("v 0 0 0\ncurv 0 1 2\n", "curve.obj")),
             Contains("line 2: 'curv' is not supported"));
  std::string binary(100, '\0');
  binary[3] = 7;
  CHECK_THAT(loadError(writeText(binary, "junk.bin")), Contains("neither a binary STL"));
}

TEST_CASE("meshes: NaN coordinates and degenerate triangles name the triangle") {
  CHECK_THAT(loadError(writeText("v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n", "nan.obj")),
             Contains("line 2: vertex 2: coordinate 'nan' is not a finite number"));
  Surface s = squareTwo(1.0);
  s.v[1].z() = std::nan("");
  CHECK_THAT(loadError(writeBinaryStl(s, "nan.stl")),
             Contains("triangle 1: vertex 2 has a coordinate that is not a finite number"));
  CHECK_THAT(
      loadError(writeText("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\n", "flat.obj")),
      Contains("flat.obj': triangle 2 (line 6) is degenerate"));
}

TEST_CASE("meshes: inconsistent normals are counted, the mesh still loads") {
  Surface s = squareFan(1.0, 2);
  std::swap(s.t[1][1], s.t[1][2]); // one triangle turned over: its two shared edges disagree
  const auto m = meshes::buildMesh(
      meshes::parseMesh(meshes::readMeshBytes(writeObj(s, "flipped.obj"), 100), 100), 1.0, "x");
  CHECK(m.inconsistentEdges == 2);
  CHECK(m.patches == 1); // still one flat patch: contact is two-sided
}

TEST_CASE("meshes: size caps refuse hostile files before reading them") {
  const Surface s = squareFan(1.0, 4); // 16 triangles
  const std::string path = writeBinaryStl(s, "cap.stl");
  CHECK_THAT(loadError(path, ", max_triangles: 8"),
             Contains("more than 8 triangles (max_triangles)"));
  // A text file larger than any file of 2 triangles can be.
  CHECK_THAT(
      loadError(writeText(std::string(5000, ' ') + "v 0 0 0\n", "big.obj"), ", max_triangles: 2"),
      Contains("more than"));
  // A binary header claiming 4e9 triangles on a short file is not binary.
  std::string lie(84 + 50, '\0');
  lie[80] = lie[81] = lie[82] = lie[83] = char(0xff);
  CHECK_THAT(loadError(writeText(lie, "lie.stl")), Contains("neither a binary STL"));
}
