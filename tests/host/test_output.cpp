// The result file: layout, values in body-id order after re-sorting, the
// XDMF sidecar, and that a killed or failing run leaves a readable file.
#include "output/OrderedDriver.hpp"
#include "output/ResultWriter.hpp"

#include "vedo/Simulation.hpp"

#include <catch2/catch.hpp>
#include <hdf5.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using vedo::BodyId;
using vedo::Index;
using vedo::Scalar;
using vedo::Vec3;
using vedo::host::ResultOptions;
using vedo::host::ResultWriter;

namespace {

// A sphere whose table row is {radius, something else}; displaySize is row[0].
class TestSphere : public vedo::DiscreteObjectType {
public:
  std::vector<Scalar> shapeRow(const vedo::Params&) const override { return {0, 0}; }
  vedo::MassProperties massProperties(const Scalar* row) const override {
    vedo::MassProperties m;
    m.volume = 4.0 / 3.0 * 3.14159 * row[0] * row[0] * row[0];
    m.inertiaPerMass = Vec3::Constant(0.4 * row[0] * row[0]);
    m.boundingRadius = row[0];
    return m;
  }
  Scalar surfaceDistance(const vedo::BodyStore& b, Index i, const Scalar* row,
                         const Vec3& p) const override {
    return (p - b.x[i]).norm() - row[0];
  }
  void bounds(const vedo::BodyStore& b, Index i, const Scalar* row, Vec3& lo,
              Vec3& hi) const override {
    lo = b.x[i] - Vec3::Constant(row[0]);
    hi = b.x[i] + Vec3::Constant(row[0]);
  }
  std::vector<std::string> rowNames() const override { return {"radius", "extra"}; }
};

// Leaves the bodies where they are: the tests set the state of each frame.
class Frozen : public vedo::MotionLaw {
public:
  Scalar kickDrift(const vedo::MotionContext&, vedo::BodyStore&, const Index*,
                   std::size_t) const override {
    return 0;
  }
  Scalar kick(const vedo::MotionContext&, vedo::BodyStore&, const Index*,
              std::size_t) const override {
    return 0;
  }
};

// The state every body should have in frame f, by id: written in whatever
// order the bodies are held, read back in id order.
Vec3 posOf(BodyId id, int f) {
  return Vec3(double(id), 10.0 * f, -0.5 * double(id) + f);
}
Vec3 velOf(BodyId id, int f) {
  return Vec3(0.1 * double(id), f, 1);
}
Vec3 omegaOf(BodyId id, int f) {
  return Vec3(f, -double(id), 2);
}
vedo::Quat quatOf(BodyId id, int f) {
  return vedo::Quat(Eigen::AngleAxisd(0.1 * double(id) + f, Vec3(0, 0, 1).normalized()));
}
Scalar radiusOf(BodyId id) {
  return 0.01 * double(id);
}

void setFrame(vedo::Simulation& sim, int f) {
  auto& b = sim.bodies;
  for (std::size_t k = 0; k < b.size(); ++k) {
    b.x[k] = posOf(b.id[k], f);
    b.v[k] = velOf(b.id[k], f);
    b.w[k] = omegaOf(b.id[k], f);
    b.q[k] = quatOf(b.id[k], f);
  }
}

// n bodies with ids `ids` (in index order); two shape kinds, body id even ->
// shape 1. Table rows are deliberately not in id order.
void fill(vedo::Simulation& sim, const std::vector<BodyId>& ids) {
  const std::size_t n = ids.size();
  sim.bodies.resize(n);
  auto& b = sim.bodies;
  for (int s = 0; s < 2; ++s) {
    sim.shapes.emplace_back();
    sim.shapes.back().name = s == 0 ? "sphere" : "ball";
    sim.shapes.back().type = std::make_unique<TestSphere>();
    sim.shapes.back().table.stride = 2;
  }
  sim.motions.emplace_back();
  sim.motions.back().law = "frozen";
  sim.motions.back().motion = std::make_unique<Frozen>();
  sim.modelNames = {"grains", "big"};
  sim.groupNames = {"g0", "g1", "g2"};
  for (std::size_t k = 0; k < n; ++k) {
    const BodyId id = ids[k];
    b.id[k] = id;
    b.shape[k] = std::uint32_t(id % 2 == 0 ? 1 : 0);
    b.model[k] = std::uint32_t(id % 2);
    b.group[k] = std::uint32_t(id % 3);
    b.motion[k] = 0;
    b.mass[k] = 1.5 * double(id);
    b.invMass[k] = 1 / b.mass[k];
    b.radius[k] = 99; // bounding radius: must not be what /static/radius holds
    b.inertia[k] = b.invInertia[k] = Vec3::Ones();
    b.f[k] = b.t[k] = Vec3::Zero();
    b.x0[k] = Vec3::Zero();
    auto& table = sim.shapes[b.shape[k]].table;
    b.shapeRow[k] = Index(table.rows());
    table.data.push_back(radiusOf(id));
    table.data.push_back(1000.0 + double(id));
  }
  sim.world.text = "system:\n  dt: 1e-5\n# scenario text with \"quotes\" & <angles>\n";
  sim.world.file = "scenarios/test.yaml";
  setFrame(sim, 0);
}

// Gives the run a time step and a field, so that time, step and potential
// energy are not all zero in the file.
void configure(vedo::Simulation& sim) {
  sim.configure(1e-3, 100, 1, Vec3(0, 0, -9.81), 1, 0.01, 0.5, 0, {false, false, false},
                Vec3::Zero(), Vec3::Zero());
  // No interaction groups: no shape pair interacts.
  sim.setInteractionLookup(std::vector<int>(2 * 2 * 3 * 3, -1), 2, 3);
  sim.initialize();
}

// One kernel step (time and step index advance); the test then sets the state.
void advance(vedo::Simulation& sim) {
  sim.step();
}

fs::path tempDir(const std::string& name) {
  fs::path d =
      fs::temp_directory_path() / ("vedo-test-output-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// --- reading back with the plain C API, independent of the writer's wrapper ---

struct H5 {
  hid_t id;
  herr_t (*close)(hid_t);
  ~H5() {
    if (id >= 0) close(id);
  }
};

std::vector<hsize_t> dimsOf(hid_t file, const char* path) {
  H5 d{H5Dopen2(file, path, H5P_DEFAULT), H5Dclose};
  REQUIRE(d.id >= 0);
  H5 s{H5Dget_space(d.id), H5Sclose};
  std::vector<hsize_t> dims(std::size_t(H5Sget_simple_extent_ndims(s.id)));
  H5Sget_simple_extent_dims(s.id, dims.data(), nullptr);
  return dims;
}

template <class T> std::vector<T> readAll(hid_t file, const char* path, hid_t type) {
  H5 d{H5Dopen2(file, path, H5P_DEFAULT), H5Dclose};
  REQUIRE(d.id >= 0);
  H5 s{H5Dget_space(d.id), H5Sclose};
  std::vector<T> out(std::size_t(H5Sget_simple_extent_npoints(s.id)));
  if (!out.empty()) REQUIRE(H5Dread(d.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) >= 0);
  return out;
}
std::vector<double> doubles(hid_t f, const char* p) {
  return readAll<double>(f, p, H5T_NATIVE_DOUBLE);
}
std::vector<std::uint64_t> u64s(hid_t f, const char* p) {
  return readAll<std::uint64_t>(f, p, H5T_NATIVE_UINT64);
}
std::vector<std::uint32_t> u32s(hid_t f, const char* p) {
  return readAll<std::uint32_t>(f, p, H5T_NATIVE_UINT32);
}

hid_t vlenString() {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8); // HDF5 does not convert between ASCII and UTF-8
  return t;
}

std::vector<std::string> strings(hid_t file, const char* path) {
  H5 t{vlenString(), H5Tclose};
  auto raw = readAll<char*>(file, path, t.id);
  std::vector<std::string> out;
  for (char* p : raw) {
    out.emplace_back(p);
    H5free_memory(p);
  }
  return out;
}

std::vector<std::string> stringAttrs(hid_t obj, const char* objPath, const char* name) {
  H5 a{H5Aopen_by_name(obj, objPath, name, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  REQUIRE(a.id >= 0);
  H5 s{H5Aget_space(a.id), H5Sclose};
  H5 t{vlenString(), H5Tclose};
  std::vector<char*> raw(std::size_t(H5Sget_simple_extent_npoints(s.id)));
  REQUIRE(H5Aread(a.id, t.id, raw.data()) >= 0);
  std::vector<std::string> out;
  for (char* p : raw) {
    out.emplace_back(p);
    H5free_memory(p);
  }
  return out;
}
std::string stringAttr(hid_t obj, const char* objPath, const char* name) {
  auto v = stringAttrs(obj, objPath, name);
  REQUIRE(v.size() == 1);
  return v[0];
}

template <class T> T numberAttr(hid_t obj, const char* objPath, const char* name, hid_t type) {
  H5 a{H5Aopen_by_name(obj, objPath, name, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  REQUIRE(a.id >= 0);
  T v{};
  REQUIRE(H5Aread(a.id, type, &v) >= 0);
  return v;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

bool haveTool(const char* name) {
  return std::system(("command -v " + std::string(name) + " >/dev/null 2>&1").c_str()) == 0;
}

// Every [T...] dataset of the file has T = frames; returns T.
hsize_t checkConsistentFrames(hid_t f, hsize_t n) {
  const hsize_t t = dimsOf(f, "/series/time")[0];
  for (const char* s : {"step", "time", "kinetic_translational", "kinetic_rotational", "potential",
                        "elastic", "dissipated", "exchanged", "total", "contacts", "pairs"}) {
    CHECK(dimsOf(f, ("/series/" + std::string(s)).c_str()) == std::vector<hsize_t>{t});
  }
  CHECK(dimsOf(f, "/frames/position") == std::vector<hsize_t>{t, n, 3});
  CHECK(dimsOf(f, "/frames/velocity") == std::vector<hsize_t>{t, n, 3});
  CHECK(dimsOf(f, "/frames/angular_velocity") == std::vector<hsize_t>{t, n, 3});
  CHECK(dimsOf(f, "/frames/orientation") == std::vector<hsize_t>{t, n, 4});
  return t;
}

// The frames f in [0, t) hold posOf(...) etc. for the ids 1..n in row order.
void checkFrames(hid_t f, const std::vector<BodyId>& idsSorted, int t) {
  const std::size_t n = idsSorted.size();
  const auto x = doubles(f, "/frames/position");
  const auto v = doubles(f, "/frames/velocity");
  const auto w = doubles(f, "/frames/angular_velocity");
  const auto q = doubles(f, "/frames/orientation");
  REQUIRE(x.size() == std::size_t(t) * n * 3);
  REQUIRE(q.size() == std::size_t(t) * n * 4);
  for (int fr = 0; fr < t; ++fr) {
    for (std::size_t r = 0; r < n; ++r) {
      const BodyId id = idsSorted[r];
      const std::size_t o = (std::size_t(fr) * n + r) * 3;
      CHECK(Vec3(x[o], x[o + 1], x[o + 2]) == posOf(id, fr));
      CHECK(Vec3(v[o], v[o + 1], v[o + 2]) == velOf(id, fr));
      CHECK(Vec3(w[o], w[o + 1], w[o + 2]) == omegaOf(id, fr));
      const std::size_t o4 = (std::size_t(fr) * n + r) * 4;
      const vedo::Quat e = quatOf(id, fr);
      CHECK(q[o4] == e.w());
      CHECK(q[o4 + 1] == e.x());
      CHECK(q[o4 + 2] == e.y());
      CHECK(q[o4 + 3] == e.z());
    }
  }
}

} // namespace

TEST_CASE("result file: layout, values and id order after re-sorting", "[output]") {
  const fs::path dir = tempDir("layout");
  const std::string path = (dir / "run.h5").string();
  const std::size_t n = 7;
  std::vector<BodyId> ids(n);
  std::iota(ids.begin(), ids.end(), 1);
  std::shuffle(ids.begin(), ids.end(), std::mt19937(42)); // held out of id order from the start

  vedo::Simulation sim;
  fill(sim, ids);
  configure(sim);
  std::vector<vedo::Energies> energies;
  std::vector<std::uint64_t> contacts, pairs, steps;
  std::vector<double> times;
  {
    ResultWriter out(path, sim, "spheres@1.0, contact-laws@1.0");
    CHECK(out.path() == path);
    CHECK(out.xdmfPath() == (dir / "run.xmf").string());
    for (int f = 0; f < 3; ++f) {
      if (f > 0) {
        // The kernel re-sorts bodies in space: the file must not notice.
        std::vector<Index> perm(n);
        std::iota(perm.begin(), perm.end(), 0);
        std::shuffle(perm.begin(), perm.end(), std::mt19937(f));
        sim.bodies.permute(perm);
        advance(sim);
      }
      setFrame(sim, f);
      out.write(sim);
      energies.push_back(sim.energies());
      contacts.push_back(sim.contactCount());
      pairs.push_back(sim.pairCount());
      steps.push_back(sim.stepIndex());
      times.push_back(sim.time());
    }
    CHECK(out.frames() == 3);
    out.close();
    out.close(); // idempotent
    CHECK_THROWS_AS(out.write(sim), std::runtime_error);
  }

  H5 f{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  REQUIRE(f.id >= 0);

  // /meta
  CHECK(stringAttr(f.id, "/meta", "format") == "vedo-results");
  CHECK(numberAttr<std::uint32_t>(f.id, "/meta", "format_version", H5T_NATIVE_UINT32) == 1);
  CHECK(stringAttr(f.id, "/meta", "code_version") == VEDO_VERSION);
  CHECK(stringAttr(f.id, "/meta", "scenario") == sim.world.text);
  CHECK(stringAttr(f.id, "/meta", "scenario_file") == "scenarios/test.yaml");
  CHECK(stringAttr(f.id, "/meta", "plugins") == "spheres@1.0, contact-laws@1.0");
  CHECK(numberAttr<double>(f.id, "/meta", "dt", H5T_NATIVE_DOUBLE) == sim.dt());
  const std::string created = stringAttr(f.id, "/meta", "created");
  CHECK(created.size() == 20);
  CHECK(created[10] == 'T');
  CHECK(created.back() == 'Z');

  // /static, in id order
  std::vector<BodyId> sorted(n);
  std::iota(sorted.begin(), sorted.end(), 1);
  CHECK(u64s(f.id, "/static/id") == sorted);
  const auto model = u32s(f.id, "/static/model");
  const auto group = u32s(f.id, "/static/group");
  const auto shape = u32s(f.id, "/static/shape");
  const auto radius = doubles(f.id, "/static/radius");
  const auto diameter = doubles(f.id, "/static/diameter");
  const auto mass = doubles(f.id, "/static/mass");
  REQUIRE(radius.size() == n);
  for (std::size_t r = 0; r < n; ++r) {
    const BodyId id = sorted[r];
    CHECK(model[r] == id % 2);
    CHECK(group[r] == id % 3);
    CHECK(shape[r] == (id % 2 == 0 ? 1u : 0u));
    CHECK(radius[r] == radiusOf(id)); // displaySize of the shape row, not bodies.radius
    CHECK(diameter[r] == 2 * radiusOf(id));
    CHECK(mass[r] == 1.5 * double(id));
  }
  CHECK(strings(f.id, "/static/model_names") == std::vector<std::string>{"grains", "big"});
  CHECK(strings(f.id, "/static/group_names") == std::vector<std::string>{"g0", "g1", "g2"});
  CHECK(strings(f.id, "/static/shape_names") == std::vector<std::string>{"sphere", "ball"});
  // Per shape: the rows of its bodies, in id order.
  CHECK(u64s(f.id, "/static/shapes/sphere/id") == std::vector<std::uint64_t>{1, 3, 5, 7});
  CHECK(u64s(f.id, "/static/shapes/ball/id") == std::vector<std::uint64_t>{2, 4, 6});
  CHECK(dimsOf(f.id, "/static/shapes/ball/table") == std::vector<hsize_t>{3, 2});
  CHECK(doubles(f.id, "/static/shapes/ball/table") ==
        std::vector<double>{radiusOf(2), 1002, radiusOf(4), 1004, radiusOf(6), 1006});
  CHECK(stringAttrs(f.id, "/static/shapes/sphere/table", "columns") ==
        std::vector<std::string>{"radius", "extra"});

  // /series
  REQUIRE(checkConsistentFrames(f.id, n) == 3);
  CHECK(steps == std::vector<std::uint64_t>{0, 1, 2});
  CHECK(times[2] == Approx(2e-3));
  CHECK(energies[1].potential != 0);
  CHECK(u64s(f.id, "/series/step") == steps);
  CHECK(doubles(f.id, "/series/time") == times);
  CHECK(u64s(f.id, "/series/contacts") == contacts);
  CHECK(u64s(f.id, "/series/pairs") == pairs);
  const auto kt = doubles(f.id, "/series/kinetic_translational");
  const auto kr = doubles(f.id, "/series/kinetic_rotational");
  const auto pot = doubles(f.id, "/series/potential");
  const auto el = doubles(f.id, "/series/elastic");
  const auto dis = doubles(f.id, "/series/dissipated");
  const auto ex = doubles(f.id, "/series/exchanged");
  const auto tot = doubles(f.id, "/series/total");
  for (std::size_t t = 0; t < 3; ++t) {
    CHECK(kt[t] == energies[t].kineticTranslational);
    CHECK(kr[t] == energies[t].kineticRotational);
    CHECK(pot[t] == energies[t].potential);
    CHECK(el[t] == energies[t].elastic);
    CHECK(dis[t] == energies[t].dissipated);
    CHECK(ex[t] == energies[t].exchanged);
    CHECK(tot[t] == energies[t].total());
  }

  // /frames: values by id, chunked one frame per chunk, deflate + shuffle.
  checkFrames(f.id, sorted, 3);
  {
    H5 d{H5Dopen2(f.id, "/frames/position", H5P_DEFAULT), H5Dclose};
    H5 p{H5Dget_create_plist(d.id), H5Pclose};
    hsize_t chunk[3];
    REQUIRE(H5Pget_chunk(p.id, 3, chunk) == 3);
    CHECK(chunk[0] == 1);
    CHECK(chunk[1] == n);
    CHECK(chunk[2] == 3);
    REQUIRE(H5Pget_nfilters(p.id) == 2);
    unsigned flags = 0, cd[4];
    std::size_t ncd = 4;
    CHECK(H5Pget_filter2(p.id, 0, &flags, &ncd, cd, 0, nullptr, nullptr) == H5Z_FILTER_SHUFFLE);
    ncd = 4;
    CHECK(H5Pget_filter2(p.id, 1, &flags, &ncd, cd, 0, nullptr, nullptr) == H5Z_FILTER_DEFLATE);
  }

  // The sidecar: well-formed, one Uniform grid per frame.
  const fs::path xmf = dir / "run.xmf";
  REQUIRE(fs::exists(xmf));
  CHECK_FALSE(fs::exists(dir / "run.xmf.tmp"));
  const std::string text = slurp(xmf);
  CHECK(count(text, "GridType=\"Uniform\"") == 3);
  CHECK(count(text, "CollectionType=\"Temporal\"") == 1);
  CHECK(count(text, "<Time Value=") == 3);
  CHECK(count(text, "run.h5:/frames/position") == 3);
  CHECK(text.find("Dimensions=\"3 7 3\"") != std::string::npos);
  CHECK(text.find(">2 0 0 1 1 1 1 7 3<") != std::string::npos); // the last frame's hyperslab
  if (haveTool("xmllint")) {
    CHECK(std::system(("xmllint --noout '" + xmf.string() + "'").c_str()) == 0);
  } else {
    WARN("xmllint not found: XDMF well-formedness not checked");
  }
  fs::remove_all(dir);
}

TEST_CASE("result file: ids that are not 1..N, compression off", "[output]") {
  const fs::path dir = tempDir("sparse");
  const std::string path = (dir / "sparse.h5").string();
  const std::vector<BodyId> ids{40, 10, 30, 20};
  vedo::Simulation sim;
  fill(sim, ids);
  ResultOptions o;
  o.deflate = 0;
  {
    ResultWriter out(path, sim, "", o);
    out.write(sim);
    sim.bodies.permute({3, 2, 1, 0});
    out.write(sim);
  }
  H5 f{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  REQUIRE(f.id >= 0);
  CHECK(u64s(f.id, "/static/id") == std::vector<std::uint64_t>{10, 20, 30, 40});
  const auto x = doubles(f.id, "/frames/position");
  REQUIRE(x.size() == 2 * 4 * 3);
  for (std::size_t r = 0; r < 4; ++r) CHECK(x[12 + 3 * r] == double(10 * (r + 1)));
  H5 d{H5Dopen2(f.id, "/frames/position", H5P_DEFAULT), H5Dclose};
  H5 p{H5Dget_create_plist(d.id), H5Pclose};
  CHECK(H5Pget_nfilters(p.id) == 0);
  fs::remove_all(dir);
}

TEST_CASE("result file: a failed write leaves the frames before it intact", "[output]") {
  const fs::path dir = tempDir("fail");
  const std::string path = (dir / "fail.h5").string();
  std::vector<BodyId> ids{1, 2, 3};
  vedo::Simulation sim;
  fill(sim, ids);
  ResultWriter out(path, sim, "");
  out.write(sim);
  // A body that was not in the run: refused before the file is touched.
  sim.bodies.id[1] = 77;
  CHECK_THROWS_WITH(out.write(sim), Catch::Contains("77"));
  sim.bodies.id[1] = 2;
  sim.bodies.resize(4);
  CHECK_THROWS_WITH(out.write(sim), Catch::Contains("bodies"));
  sim.bodies.resize(3);
  setFrame(sim, 1);
  out.write(sim);
  out.close();
  H5 f{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  REQUIRE(f.id >= 0);
  REQUIRE(checkConsistentFrames(f.id, 3) == 2);
  checkFrames(f.id, {1, 2, 3}, 2);
  fs::remove_all(dir);
}

TEST_CASE("result file: a process killed while writing leaves a readable file", "[output]") {
  const fs::path dir = tempDir("kill");
  const std::size_t n = 20000; // frames of ~2 MB, so a kill often lands inside a write
  std::vector<BodyId> ids(n);
  std::iota(ids.begin(), ids.end(), 1);
  int opened = 0;
  for (int attempt = 0; attempt < 6; ++attempt) {
    const std::string path = (dir / ("kill" + std::to_string(attempt) + ".h5")).string();
    int toParent[2];
    REQUIRE(::pipe(toParent) == 0);
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      ::close(toParent[0]);
      // The child writes frames until it is killed; it never closes the file.
      try {
        vedo::Simulation sim;
        fill(sim, ids);
        ResultWriter out(path, sim, "");
        for (int f = 0;; ++f) {
          setFrame(sim, f % 1000);
          out.write(sim);
          if (f == 0) {
            const char ready = 1; // the file exists, with its first frame
            if (::write(toParent[1], &ready, 1) != 1) ::_exit(4);
          }
        }
      } catch (...) {
      }
      ::_exit(3);
    }
    ::close(toParent[1]);
    // Wait (without a clock: a loaded machine may take long) until the child
    // has written its first frame, let it write more for a while that differs
    // per attempt, then kill it without warning.
    char ready = 0;
    const bool started = ::read(toParent[0], &ready, 1) == 1;
    ::close(toParent[0]);
    if (started) ::usleep(useconds_t(20000 + 90000 * attempt));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    REQUIRE(started);
    REQUIRE(WIFSIGNALED(status));
    H5 f{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    REQUIRE(f.id >= 0);
    ++opened;
    const hsize_t t = checkConsistentFrames(f.id, n);
    INFO("attempt " << attempt << ": " << t << " frames survived");
    // Check the first and the last surviving frames in full.
    const auto x = doubles(f.id, "/frames/position");
    REQUIRE(x.size() == t * n * 3);
    for (hsize_t fr : {hsize_t(0), t ? t - 1 : 0}) {
      if (fr >= t) continue;
      for (std::size_t r = 0; r < n; r += 997) {
        const std::size_t o = (fr * n + r) * 3;
        CHECK(Vec3(x[o], x[o + 1], x[o + 2]) == posOf(r + 1, int(fr)));
      }
    }
    // The sidecar never names a frame the file does not hold.
    const std::string text = slurp(dir / ("kill" + std::to_string(attempt) + ".xmf"));
    CHECK(count(text, "GridType=\"Uniform\"") <= t);
  }
  CHECK(opened == 6);
  CHECK_FALSE(fs::exists(dir / "kill5.h5.partial"));
  fs::remove_all(dir);
}

TEST_CASE("result file: a kill at any metadata write of a flush keeps every earlier frame",
          "[output]") {
  // The driver's hook ends the child at write k of flush c (OrderedDriver.hpp):
  // every place a kill can land inside a flush, early and around the flush
  // where the chunk B-trees' roots split (one chunk a frame: the 129th).
  const fs::path dir = tempDir("killat");
  const std::size_t n = 5;
  std::vector<BodyId> ids(n);
  std::iota(ids.begin(), ids.end(), 1);
  int runs = 0;
  for (int c : {3, 4, 128, 129, 130, 131, 132, 200}) {
    for (std::size_t k = 0;; ++k) {
      const std::string path =
          (dir / ("k" + std::to_string(c) + "-" + std::to_string(k) + ".h5")).string();
      const pid_t child = ::fork();
      REQUIRE(child >= 0);
      if (child == 0) {
        int flush = 0;
        vedo::host::h5::setOrderedWriteHook([&](std::size_t index) {
          if (index == 0) ++flush;
          if (flush == c && index == k) ::_exit(0);
        });
        try {
          vedo::Simulation sim;
          fill(sim, ids);
          ResultWriter out(path, sim, "");
          for (int f = 0; f < c + 2; ++f) {
            setFrame(sim, f);
            out.write(sim);
          }
        } catch (...) {
          ::_exit(4);
        }
        ::_exit(3); // flush c has fewer than k + 1 writes
      }
      int status = 0;
      ::waitpid(child, &status, 0);
      REQUIRE(WIFEXITED(status));
      if (WEXITSTATUS(status) == 3) break;
      REQUIRE(WEXITSTATUS(status) == 0);
      ++runs;
      INFO("killed at write " << k << " of flush " << c);
      H5 f{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
      REQUIRE(f.id >= 0);
      // The sidecar names the frames whose flush was complete: all there.
      const std::size_t named =
          count(slurp(dir / ("k" + std::to_string(c) + "-" + std::to_string(k) + ".xmf")),
                "GridType=\"Uniform\"");
      const hsize_t t = dimsOf(f.id, "/frames/position").at(0);
      CHECK(t >= named);
      CHECK(t <= named + 1);
      const auto x = doubles(f.id, "/frames/position");
      const auto time = doubles(f.id, "/series/time");
      REQUIRE(x.size() == t * n * 3);
      REQUIRE(time.size() >= named);
      bool intact = true;
      for (std::size_t fr = 0; fr < named; ++fr)
        for (std::size_t r = 0; r < n; ++r) {
          const std::size_t o = (fr * n + r) * 3;
          intact = intact && Vec3(x[o], x[o + 1], x[o + 2]) == posOf(BodyId(r + 1), int(fr));
        }
      CHECK(intact);
    }
  }
  CHECK(runs >= 16);
  fs::remove_all(dir);
}

TEST_CASE("result file: ParaView reads the sidecar (skipped without pvpython)", "[output]") {
  if (!haveTool("pvpython")) {
    WARN("pvpython not found: ParaView check skipped");
    return;
  }
  const fs::path dir = tempDir("paraview");
  const std::string path = (dir / "pv.h5").string();
  std::vector<BodyId> ids{5, 3, 1, 2, 4};
  vedo::Simulation sim;
  fill(sim, ids);
  configure(sim);
  {
    ResultWriter out(path, sim, "");
    for (int f = 0; f < 3; ++f) {
      if (f > 0) advance(sim);
      setFrame(sim, f);
      out.write(sim);
    }
  }
  const Vec3 first = posOf(1, 2); // id 1 is point 0 at the last frame
  std::ostringstream cmd;
  cmd.precision(17);
  cmd << "pvpython '" << VEDO_SOURCE_DIR << "/tests/host/pvpython_check.py' '" << dir.string()
      << "/pv.xmf' 5 3 " << first.x() << " " << first.y() << " " << first.z() << " 2>&1";
  CHECK(std::system(cmd.str().c_str()) == 0);
  fs::remove_all(dir);
}

// Not run by ctest (hidden tag): `test-host "[.output-bench]"`.
TEST_CASE("result file: cost of a write, of compression and of flushing", "[.output-bench]") {
  const fs::path dir = tempDir("bench");
  const std::size_t n = 100000;
  const int frames = 20;
  std::vector<BodyId> ids(n);
  std::iota(ids.begin(), ids.end(), 1);
  std::shuffle(ids.begin(), ids.end(), std::mt19937(1));
  vedo::Simulation sim;
  fill(sim, ids);
  struct Case {
    const char* name;
    int deflate;
    bool shuffle, flush;
  };
  for (const Case& c : {Case{"deflate 1 + shuffle, flush each", 1, true, true},
                        Case{"deflate 1 + shuffle, no flush", 1, true, false},
                        Case{"uncompressed, flush each", 0, false, true},
                        Case{"uncompressed, no flush", 0, false, false}}) {
    const std::string path = (dir / "bench.h5").string();
    ResultOptions o;
    o.deflate = c.deflate;
    o.shuffle = c.shuffle;
    o.flushEachWrite = c.flush;
    double s = 0; // in write() only, not in making the data
    {
      ResultWriter out(path, sim, "", o);
      for (int f = 0; f < frames; ++f) {
        // Plausible DEM data: a jittered lattice, small velocities.
        auto& b = sim.bodies;
        std::mt19937 rng{unsigned(f)};
        std::normal_distribution<double> g(0, 1e-3);
        for (std::size_t k = 0; k < n; ++k) {
          const double id = double(b.id[k]);
          b.x[k] =
              Vec3(std::fmod(id, 100) * 0.02, std::fmod(id / 100, 100) * 0.02, id / 1e4 * 0.02) +
              Vec3(g(rng), g(rng), g(rng));
          b.v[k] = Vec3(g(rng), g(rng), g(rng));
          b.w[k] = Vec3(g(rng), g(rng), g(rng));
        }
        const auto t0 = std::chrono::steady_clock::now();
        out.write(sim);
        s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      }
    }
    std::printf("%-34s %7.1f ms/frame, %6.1f MB\n", c.name, 1e3 * s / frames,
                double(fs::file_size(path)) / 1e6);
  }
  fs::remove_all(dir);
}
