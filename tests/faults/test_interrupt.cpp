// Ctrl-C is seen at the next step, not at the end of a batch of up to 64
// steps, and an interrupt landing on an output step writes no second frame
// of that step (issue 17, point 8). vedo-interrupt.so's motion law raises
// SIGINT while taking a chosen step, so the interrupt lands at a known step.
#include "Process.hpp"

#include <catch2/catch.hpp>

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

using vedo::test::TempDir;
using vedo::test::vedoSim;

namespace {

// 1000 beads apart from each other under the interrupting law: the run
// itself does nothing, for 100 000 steps unless interrupted.
std::string scenario(int step, const std::string& every) {
  return R"(vedo: 1
plugins: [spheres, interrupt]
system:
  dt: 1.0e-5
  end_time: 1
  output: {file: out.h5, every: )" +
         every + R"(, checkpoint: true}
models:
  bead: {shape: sphere, radius: 1.0e-3, density: 2500, group: beads,
         behavior: {law: interrupt-at, step: )" +
         std::to_string(step) + R"(}}
objects:
  - lattice: {model: bead, type: sc, origin: [0, 0, 0], spacing: 3.0e-3, count: [10, 10, 10]}
)";
}

template <class T> std::vector<T> readAll(const std::string& file, const char* name, hid_t type) {
  std::vector<T> v;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  REQUIRE(d >= 0);
  const hid_t s = H5Dget_space(d);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(s, &n, nullptr);
  v.resize(n);
  if (n > 0) REQUIRE(H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0);
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
  return v;
}

struct Frames {
  std::vector<std::uint64_t> steps;
  std::vector<std::uint8_t> valid;
};

Frames interruptedRun(int step, const std::string& every, const char* threads) {
  TempDir dir("vedo-interrupt");
  const auto f = dir.write("s.yaml", scenario(step, every));
  ::setenv("OMP_NUM_THREADS", threads, 1);
  const auto r = vedoSim({"run", "--progress", "never", "--plugin-path", VEDO_FAULT_PLUGIN_DIR, f},
                         dir.path().string());
  ::unsetenv("OMP_NUM_THREADS");
  INFO(r.all());
  CHECK(r.signal == 0);
  CHECK(r.code == 130);
  CHECK(r.out.find("interrupted: ") != std::string::npos);
  Frames fr;
  fr.steps = readAll<std::uint64_t>(dir.file("out.h5"), "/series/step", H5T_NATIVE_UINT64);
  fr.valid = readAll<std::uint8_t>(dir.file("out.h5"), "/checkpoint/valid", H5T_NATIVE_UINT8);
  return fr;
}

} // namespace

TEST_CASE("an interrupt stops the run after the step under way, not at the end of a batch") {
  // Outputs every 1000 steps; SIGINT while taking step 10 (to step 11).
  const Frames one = interruptedRun(10, "1.0e-2", "1");
  CHECK(one.steps == std::vector<std::uint64_t>{0, 11});
  // The interrupt frame is no restart point; the first frame is.
  CHECK(one.valid == std::vector<std::uint8_t>{1, 0});
  // With two threads the flag is read once per step by one thread for all:
  // a signal raised by the other may be seen one step later.
  const Frames two = interruptedRun(10, "1.0e-2", "2");
  REQUIRE(two.steps.size() == 2);
  CHECK(two.steps[1] >= 11);
  CHECK(two.steps[1] <= 12);
  CHECK(two.valid == std::vector<std::uint8_t>{1, 0});
}

TEST_CASE("an interrupt landing on an output step writes that frame once, as a restart point") {
  // Outputs every 10 steps; SIGINT while taking step 19, to the output step 20.
  const Frames fr = interruptedRun(19, "1.0e-4", "1");
  CHECK(fr.steps == std::vector<std::uint64_t>{0, 10, 20});
  CHECK(fr.valid == std::vector<std::uint8_t>{1, 1, 1});
}
