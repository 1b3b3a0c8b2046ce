// Command-line conventions (issue 22): --opt=value, -o and -q, a repeated
// option is an error rather than the last one silently winning, and
// `plugins NAME` lists that plugin only.
#include "Process.hpp"

#include <catch2/catch.hpp>

#include <string>

using vedo::test::has;
using vedo::test::resultFrames;
using vedo::test::TempDir;
using vedo::test::vedoSim;

namespace {

const std::string kScenario = vedo::test::beadOverFloor();

} // namespace

TEST_CASE("options take \"--opt=value\", and -o and -q work like their long forms") {
  TempDir dir("vedo-conv");
  const auto f = dir.write("s.yaml", kScenario);
  const auto a =
      vedoSim({"run", "--output=a.h5", "--progress=never", "-q", f}, dir.path().string());
  INFO(a.all());
  CHECK(a.code == 0);
  CHECK(a.err.empty()); // -q: no banner
  CHECK(resultFrames(dir.file("a.h5")) == 3);
  const auto b = vedoSim({"run", "-q", "-o", "b.h5", f}, dir.path().string());
  CHECK(b.code == 0);
  CHECK(resultFrames(dir.file("b.h5")) == 3);
  CHECK(resultFrames(dir.file("out.h5")) == -1);
}

TEST_CASE("a repeated option or a value given to a flag is a usage error") {
  TempDir dir("vedo-conv");
  const auto f = dir.write("s.yaml", kScenario);
  const auto twice = vedoSim({"run", "-o", "a.h5", "--output=b.h5", f}, dir.path().string());
  CHECK(twice.code == 2);
  CHECK(has(twice.err, "--output is given twice"));
  const auto q = vedoSim({"run", "--quiet", "-q", f}, dir.path().string());
  CHECK(q.code == 2);
  CHECK(has(q.err, "--quiet is given twice"));
  const auto v = vedoSim({"run", "--overwrite=yes", f}, dir.path().string());
  CHECK(v.code == 2);
  CHECK(has(v.err, "--overwrite takes no value"));
  const auto empty = vedoSim({"run", "--output=", f}, dir.path().string());
  CHECK(empty.code == 2);
  CHECK(resultFrames(dir.file("a.h5")) == -1);
  CHECK(resultFrames(dir.file("b.h5")) == -1);
  CHECK(resultFrames(dir.file("out.h5")) == -1);
}

TEST_CASE("plugins NAME lists that plugin only, and a wrong name gets the closest") {
  TempDir dir("vedo-conv");
  const auto r = vedoSim({"plugins", "contact-laws"}, dir.path().string());
  INFO(r.all());
  CHECK(r.code == 0);
  CHECK(has(r.out, "\ncontact-laws  "));
  CHECK(has(r.out, "solver hertz-mindlin:"));
  CHECK(!has(r.out, "\nspheres  "));
  CHECK(!has(r.out, "\nkernel  "));
  CHECK(!has(r.out, "shape sphere:"));
  const auto w = vedoSim({"plugins", "contact-law"}, dir.path().string());
  CHECK(w.code == 1);
  CHECK(has(w.err, "no plugin 'contact-law'"));
  CHECK(has(w.err, "did you mean 'contact-laws'"));
}
