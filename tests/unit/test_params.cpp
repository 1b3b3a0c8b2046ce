#include "vedo/Error.hpp"
#include "vedo/Params.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

using namespace vedo;

namespace {
RawParam num(double v, int line) {
  RawParam r;
  r.scalar = v;
  r.loc = {"s.yaml", line, 5};
  return r;
}
ParamSpecs specs() {
  return {requiredScalar("stiffness", "N/m", 0, 1e12, "spring constant"),
          scalarParam("friction", "-", 0.5, 0, 10, "Coulomb coefficient"),
          textParam("mode", "reduced", {"reduced", "mean"}, "damping convention")};
}
} // namespace

TEST_CASE("edit distance and suggestions") {
  CHECK(editDistance("kitten", "sitting") == 3);
  CHECK(editDistance("", "abc") == 3);
  const std::string s = suggest("shpere", {"sphere", "plate", "cylinder"});
  CHECK(s.find("did you mean 'sphere'") != std::string::npos);
  CHECK(s.find("allowed: sphere, plate, cylinder") != std::string::npos);
  CHECK(suggest("zzzzzzzz", {"sphere"}).find("did you mean") == std::string::npos);
}

TEST_CASE("parameters: defaults, required, unknown and out of range") {
  RawParams raw{{"stiffness", num(100, 3)}};
  Params p = Params::validate(specs(), raw, {"s.yaml", 2, 1}, "solver 'x'");
  CHECK(p.scalar("stiffness") == 100);
  CHECK(p.scalar("friction") == 0.5);
  CHECK(p.text("mode") == "reduced");
  CHECK(p.given("stiffness"));
  CHECK_FALSE(p.given("friction"));

  RawParams missing;
  try {
    Params::validate(specs(), missing, {"s.yaml", 2, 1}, "solver 'x'");
    FAIL("missing required parameter accepted");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("s.yaml:2:1") == 0);
    CHECK(std::string(e.what()).find("stiffness") != std::string::npos);
  }

  RawParams typo{{"stiffness", num(1, 3)}, {"frictoin", num(0.3, 4)}};
  try {
    Params::validate(specs(), typo, {"s.yaml", 2, 1}, "solver 'x'");
    FAIL("unknown parameter accepted");
  } catch (const InputError& e) {
    const std::string m = e.what();
    CHECK(m.find("s.yaml:4:5") == 0);
    CHECK(m.find("did you mean 'friction'") != std::string::npos);
  }

  RawParams range{{"stiffness", num(1, 3)}, {"friction", num(-1, 6)}};
  try {
    Params::validate(specs(), range, {"s.yaml", 2, 1}, "solver 'x'");
    FAIL("out-of-range parameter accepted");
  } catch (const InputError& e) {
    const std::string m = e.what();
    CHECK(m.find("s.yaml:6:5") == 0);
    CHECK(m.find("[0, 10]") != std::string::npos);
  }

  RawParam bad;
  bad.kind = ParamKind::Text;
  bad.text = "maen";
  bad.loc = {"s.yaml", 7, 9};
  RawParams choice{{"stiffness", num(1, 3)}, {"mode", bad}};
  CHECK_THROWS_WITH(Params::validate(specs(), choice, {"s.yaml", 2, 1}, "solver 'x'"),
                    Catch::Contains("s.yaml:7:9") && Catch::Contains("did you mean 'mean'"));
}

// Issue 17, point 10: `youngs_modulus: .inf` passed (an unbounded range let
// +inf through) while -.inf was refused. Non-finite values are refused with
// the allowed range unless the parameter declares that +inf means something.
TEST_CASE("parameters: non-finite values are refused unless the parameter allows +inf") {
  const double inf = std::numeric_limits<double>::infinity();
  ParamSpecs open{exclusiveMin(requiredScalar("youngs_modulus", "Pa", 0, inf, "stiffness"))};
  for (double bad : {inf, -inf, std::nan("")}) {
    INFO(bad);
    RawParams raw{{"youngs_modulus", num(bad, 7)}};
    CHECK_THROWS_WITH(Params::validate(open, raw, {"s.yaml", 2, 1}, "solver 'x'"),
                      Catch::Contains("s.yaml:7:5") &&
                          Catch::Contains("must be a finite number; allowed > 0 Pa"));
  }
  open[0].allowInfinite = true;
  RawParams raw{{"youngs_modulus", num(inf, 7)}};
  CHECK(Params::validate(open, raw, {"s.yaml", 2, 1}, "solver 'x'").scalar("youngs_modulus") ==
        inf);
}
