// `vedo-sim view RESULT.h5`: the page holds the scene and three.js and loads
// nothing; it is written like any output (never over an existing file
// unasked, never over the result); a damaged or hostile result file is
// refused with a message that names it, and strings from it cannot end the
// page's script.
#include "Process.hpp"

#include <catch2/catch.hpp>

#include <string>

using vedo::test::has;
using vedo::test::slurp;
using vedo::test::TempDir;
using vedo::test::vedoSim;

namespace {

// A finished run of three beads over a floor, in `dir`/out.h5.
std::string result(const TempDir& dir) {
  std::string s = vedo::test::beadOverFloor("3.0e-4");
  const std::string bead = "  - {model: bead, position: [0, 0, 0.002]}\n";
  s.replace(s.find(bead), bead.size(),
            bead + "  - {model: bead, position: [0.003, 0, 0.002]}\n"
                   "  - {model: bead, position: [0, 0.003, 0.002]}\n");
  dir.write("s.yaml", s);
  const auto r = vedoSim({"run", "--quiet", "s.yaml"}, dir.path().string());
  REQUIRE(r.code == 0);
  return dir.file("out.h5");
}

// Replaces dataset `name` of `file` by a 1-D string table or a float array.
void replaceStrings(const std::string& file, const char* name,
                    const std::vector<std::string>& values) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(f >= 0);
  REQUIRE(H5Ldelete(f, name, H5P_DEFAULT) >= 0);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  const hsize_t n = values.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t d = H5Dcreate2(f, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  std::vector<const char*> p;
  for (const auto& v : values) p.push_back(v.c_str());
  REQUIRE(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()) >= 0);
  H5Dclose(d);
  H5Sclose(space);
  H5Tclose(type);
  H5Fclose(f);
}

void replaceReals(const std::string& file, const char* name, const std::vector<hsize_t>& dims) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(f >= 0);
  REQUIRE(H5Ldelete(f, name, H5P_DEFAULT) >= 0);
  const hid_t space = H5Screate_simple(int(dims.size()), dims.data(), nullptr);
  const hid_t d = H5Dcreate2(f, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(d >= 0);
  H5Dclose(d);
  H5Sclose(space);
  H5Fclose(f);
}

} // namespace

TEST_CASE("view writes one self-contained page beside the result, with the bodies and three.js") {
  TempDir dir("vedo-view");
  const std::string h5 = result(dir);
  const auto r = vedoSim({"view", "out.h5"}, dir.path().string());
  INFO(r.all());
  REQUIRE(r.code == 0);
  CHECK(has(r.out, "view: "));
  CHECK(has(r.out, "(3 bodies, 4 of 4 frames"));
  const std::string page = slurp(dir.file("out.html"));
  CHECK(has(page, "\"bodies\":3"));
  CHECK(has(page, "\"groupNames\":[\"beads\",\"walls\"]"));
  CHECK(has(page, "OrbitControls"));
  CHECK(has(page, "WebGLRenderer"));
  // It loads nothing: no script or link from elsewhere.
  CHECK_FALSE(has(page, "<script src"));
  CHECK_FALSE(has(page, "<link "));
  CHECK_FALSE(has(page, "<img "));
}

TEST_CASE("view never replaces a file unasked, nor the result it reads") {
  TempDir dir("vedo-view");
  result(dir);
  dir.write("out.html", "mine");
  auto r = vedoSim({"view", "out.h5"}, dir.path().string());
  CHECK(r.code == 1);
  CHECK(has(r.err, "exists; give --overwrite"));
  CHECK(slurp(dir.file("out.html")) == "mine");
  r = vedoSim({"view", "--output", "out.h5", "out.h5"}, dir.path().string());
  CHECK(r.code == 1);
  CHECK(has(r.err, "is the run's input"));
  r = vedoSim({"view", "--overwrite", "out.h5"}, dir.path().string());
  CHECK(r.code == 0);
  CHECK(slurp(dir.file("out.html")) != "mine");
}

TEST_CASE("view refuses files that are not results, and bad options, with a message") {
  TempDir dir("vedo-view");
  dir.write("junk.h5", "not an HDF5 file");
  auto r = vedoSim({"view", "junk.h5"}, dir.path().string());
  CHECK(r.code == 1);
  CHECK(has(r.err, "junk.h5: cannot view this file: not a readable HDF5 file"));
  CHECK_FALSE(std::filesystem::exists(dir.file("junk.html")));
  r = vedoSim({"view"}, dir.path().string());
  CHECK(r.code == 2);
  CHECK(has(r.err, "view needs a result file"));
  result(dir);
  r = vedoSim({"view", "--colour", "temperature", "out.h5"}, dir.path().string());
  CHECK(r.code == 1);
  CHECK(has(r.err, "--colour takes speed, radius or group, not 'temperature'"));
  r = vedoSim({"view", "--frames", "0", "out.h5"}, dir.path().string());
  CHECK(r.code == 2);
  r = vedoSim({"run", "--frames", "3", "s.yaml"}, dir.path().string());
  CHECK(r.code == 2);
  CHECK(has(r.err, "--colour and --frames go with view"));
}

TEST_CASE("view checks the shapes of a damaged result before reading it") {
  TempDir dir("vedo-view");
  const std::string h5 = result(dir);
  replaceReals(h5, "/frames/velocity", {4, 4, 2}); // 2 columns, one body too many
  const auto r = vedoSim({"view", "out.h5"}, dir.path().string());
  CHECK(r.code == 1);
  CHECK(has(r.err, "cannot view this file: dataset /frames/velocity has shape [4, 4, 2]"));
  CHECK(r.signal == 0);
}

TEST_CASE("a group name from a result file cannot end the page's script") {
  TempDir dir("vedo-view");
  const std::string h5 = result(dir);
  replaceStrings(h5, "/static/group_names", {"</script><script>alert(1)</script>", "walls"});
  const auto r = vedoSim({"view", "out.h5"}, dir.path().string());
  INFO(r.all());
  REQUIRE(r.code == 0);
  const std::string page = slurp(dir.file("out.html"));
  CHECK_FALSE(has(page, "alert(1)</script>"));
  CHECK(has(page, "\\u003c/script\\u003e\\u003cscript\\u003ealert(1)"));
}
