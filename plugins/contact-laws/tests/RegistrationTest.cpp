#include "Registration.hpp"
#include <catch2/catch.hpp>

TEST_CASE("contact-laws: registers the five mechanisms with documented parameters") {
  vedo::Registry reg;
  vedo::Registrar r(reg, "contact-laws");
  vedo::laws::registerContactLaws(r);
  for (const char* name : {"spring-dashpot-friction", "hertz-mindlin", "one-way-spring",
                           "two-way-spring", "parallel-bond"}) {
    INFO(name);
    const auto* f = reg.solvers.find(name);
    REQUIRE(f != nullptr);
    CHECK(f->plugin == "contact-laws");
    CHECK_FALSE(f->description.empty());
    CHECK_FALSE(f->params.empty());
    for (const auto& p : f->params) {
      INFO(p.name);
      CHECK_FALSE(p.unit.empty());
      CHECK_FALSE(p.description.empty());
    }
  }
  CHECK(reg.solvers.names().size() == 5);
  // The factory builds a working solver from validated parameters.
  const auto* hm = reg.solvers.find("hertz-mindlin");
  vedo::RawParams raw;
  for (const char* n : {"youngs_modulus", "poisson_ratio", "restitution", "friction"}) {
    vedo::RawParam v;
    v.scalar = std::string(n) == "youngs_modulus" ? 5e6 : 0.3;
    raw[n] = v;
  }
  auto solver = hm->make(vedo::Params::validate(hm->params, raw, {}, "hertz-mindlin"));
  CHECK(solver->stateSize() == 3);
}
