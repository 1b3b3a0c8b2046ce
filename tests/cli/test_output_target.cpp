// A run never replaces a file unasked (issue 17, point 1): an existing
// result or sidecar is refused without --overwrite, a device, a folder, a
// link to them and the run's own inputs are refused always, and `check`
// refuses all of it first, at the output.file key's line and column.
#include "Process.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <sys/stat.h>

using vedo::test::has;
using vedo::test::resultFrames;
using vedo::test::slurp;
using vedo::test::TempDir;
using vedo::test::vedoSim;

namespace {

std::string scenario(const std::string& outputFile) {
  return vedo::test::beadOverFloor("2.0e-4", "{file: " + outputFile + ", every: 1.0e-4}");
}

// Both commands refuse with exit 1 and the same message.
std::string refused(const TempDir& dir, std::vector<std::string> args, const std::string& file) {
  std::vector<std::string> check{"check"}, run{"run", "--quiet"};
  check.insert(check.end(), args.begin(), args.end());
  run.insert(run.end(), args.begin(), args.end());
  check.push_back(file);
  run.push_back(file);
  const auto c = vedoSim(check, dir.path().string());
  const auto r = vedoSim(run, dir.path().string());
  INFO("check: " << c.all() << "\nrun: " << r.all());
  CHECK(c.signal == 0);
  CHECK(c.code == 1);
  CHECK(r.code == 1);
  CHECK(c.err == r.err);
  return c.err;
}

} // namespace

TEST_CASE("an existing result file is refused at output.file unless --overwrite") {
  TempDir dir("vedo-out");
  const auto f = dir.write("s.yaml", scenario("out.h5"));
  const auto first = vedoSim({"run", "--quiet", f}, dir.path().string());
  REQUIRE(first.code == 0);
  REQUIRE(resultFrames(dir.file("out.h5")) == 3);
  struct stat before {};
  REQUIRE(::stat(dir.file("out.h5").c_str(), &before) == 0);
  // output: {file: out.h5 ...} is line 6, the value at column 18.
  const std::string err = refused(dir, {}, f);
  CHECK(has(err, "s.yaml:6:18: the output 'out.h5' exists; give --overwrite"));
  struct stat after {};
  REQUIRE(::stat(dir.file("out.h5").c_str(), &after) == 0);
  CHECK(after.st_ino == before.st_ino); // not replaced
  CHECK(resultFrames(dir.file("out.h5")) == 3);
  // Asked for: replaced.
  const auto again = vedoSim({"run", "--quiet", "--overwrite", f}, dir.path().string());
  INFO(again.all());
  CHECK(again.code == 0);
  CHECK(resultFrames(dir.file("out.h5")) == 3);
}

TEST_CASE("an existing sidecar alone is refused too") {
  TempDir dir("vedo-out");
  const auto f = dir.write("s.yaml", scenario("out.h5"));
  dir.write("out.xmf", "someone's file\n");
  CHECK(has(refused(dir, {}, f), "the output 'out.xmf' exists"));
  dir.write("other-contacts.xmf", "someone's file\n");
  CHECK(has(refused(dir, {"--output", "other.h5"}, f),
            "--output: the output 'other-contacts.xmf' exists"));
  CHECK(slurp(dir.file("out.xmf")) == "someone's file\n");
  CHECK(resultFrames(dir.file("out.h5")) == -1);
}

TEST_CASE("the scenario itself is never the output, by any name, even with --overwrite") {
  TempDir dir("vedo-out");
  const auto f = dir.write("s.yaml", scenario("s.yaml"));
  const std::string text = slurp(f);
  CHECK(
      has(refused(dir, {"--overwrite"}, f), "s.yaml:6:18: the output 's.yaml' is the run's input"));
  REQUIRE(::link(f.c_str(), dir.file("same.h5").c_str()) == 0);
  CHECK(has(refused(dir, {"--overwrite", "--output", "./same.h5"}, f),
            "the output './same.h5' is the run's input"));
  CHECK(slurp(f) == text);
}

TEST_CASE("a device, a folder or a link to one is never the output") {
  TempDir dir("vedo-out");
  const auto f = dir.write("s.yaml", scenario("out.h5"));
  REQUIRE(::symlink("/dev/null", dir.file("null.h5").c_str()) == 0);
  CHECK(has(refused(dir, {"--overwrite", "--output", "null.h5"}, f),
            "the output 'null.h5' is a symbolic link to a character device"));
  struct stat s {};
  REQUIRE(::stat("/dev/null", &s) == 0);
  CHECK(S_ISCHR(s.st_mode));
  REQUIRE(::mkdir(dir.file("d.h5").c_str(), 0755) == 0);
  CHECK(has(refused(dir, {"--overwrite", "--output", "d.h5"}, f), "the output 'd.h5' is a folder"));
  REQUIRE(::mkdir(dir.file("d.xmf").c_str(), 0755) == 0);
  CHECK(has(refused(dir, {"--overwrite", "--output", "d.h5x"}, f), "'d.xmf' is a folder"));
}

TEST_CASE("check names a missing output folder at output.file before anything else") {
  TempDir dir("vedo-out");
  // A misspelled plugin too: the output is reported first.
  std::string text = scenario("no/such/out.h5");
  text.replace(text.find("walls,"), 6, "wals,");
  const auto f = dir.write("s.yaml", text);
  CHECK(has(refused(dir, {}, f), "s.yaml:6:18: the output folder 'no/such' does not exist"));
}
