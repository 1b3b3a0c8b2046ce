// Wall shapes: parameters, mass properties against numerical integration,
// bounds and surface distance against sampled surfaces.
#include "Cylinder.hpp"
#include "Plane.hpp"
#include "Plate.hpp"
#include "WallTestSupport.hpp"
#include "vedo/Error.hpp"
#include <catch2/catch.hpp>
#include <cmath>

using namespace vedo;
using namespace walltest;
using vedo::walls::Cylinder;
using vedo::walls::Plate;

namespace {
RawParam scalar(double v) {
  return rawScalar(v);
}
RawParam text(std::string v) {
  RawParam p;
  p.kind = ParamKind::Text;
  p.text = std::move(v);
  return p;
}
} // namespace

TEST_CASE("plate parameters: half lengths required and positive, thickness defaults to 0",
          "[walls]") {
  Plate plate{Params()};
  const ParamSpecs specs = Plate::specs();
  const Params p = Params::validate(
      specs, {{"half_length_x", scalar(1.5)}, {"half_length_y", scalar(0.5)}}, {}, "plate");
  CHECK(plate.shapeRow(p) == std::vector<Scalar>{1.5, 0.5, 0.0});
  CHECK_THROWS_AS(Params::validate(specs, {{"half_length_x", scalar(1.5)}}, {}, "plate"),
                  InputError);
  CHECK_THROWS_AS(Params::validate(specs,
                                   {{"half_length_x", scalar(0.0)}, {"half_length_y", scalar(1)}},
                                   {}, "plate"),
                  InputError);
  CHECK_THROWS_AS(
      Params::validate(
          specs,
          {{"half_length_x", scalar(1)}, {"half_length_y", scalar(1)}, {"thickness", scalar(-0.1)}},
          {}, "plate"),
      InputError);
  CHECK(plate.rowNames().size() == Plate::RowSize);
}

TEST_CASE("cylinder parameters: side is outer or inner", "[walls]") {
  Cylinder cylinder{Params()};
  const ParamSpecs specs = Cylinder::specs();
  const RawParams base{{"radius", scalar(0.4)}, {"half_length", scalar(2)}};
  CHECK(cylinder.shapeRow(Params::validate(specs, base, {}, "cylinder")) ==
        std::vector<Scalar>{0.4, 2.0, 0.0});
  RawParams inner = base;
  inner["side"] = text("inner");
  CHECK(cylinder.shapeRow(Params::validate(specs, inner, {}, "cylinder")) ==
        std::vector<Scalar>{0.4, 2.0, 1.0});
  RawParams wrong = base;
  wrong["side"] = text("sideways");
  CHECK_THROWS_AS(Params::validate(specs, wrong, {}, "cylinder"), InputError);
  CHECK_THROWS_AS(Params::validate(specs, {{"radius", scalar(0.4)}}, {}, "cylinder"), InputError);
  CHECK(cylinder.rowNames().size() == Cylinder::RowSize);
}

TEST_CASE("plate mass properties match numerical integration", "[walls]") {
  Plate plate{Params()};
  const Scalar row[] = {0.7, 0.3, 0.1};
  const MassProperties m = plate.massProperties(row);
  const int cells = 60;
  const Vec3 h(row[0], row[1], row[2] / 2);
  const Vec3 step = 2 * h / cells;
  Vec3 second = Vec3::Zero(); // integrals of x^2, y^2, z^2 over the volume
  Scalar volume = 0;
  for (int a = 0; a < cells; ++a)
    for (int b = 0; b < cells; ++b)
      for (int c = 0; c < cells; ++c) {
        const Vec3 p = -h + Vec3(a + 0.5, b + 0.5, c + 0.5).cwiseProduct(step);
        const Scalar dv = step.prod();
        volume += dv;
        second += p.cwiseProduct(p) * dv;
      }
  const Vec3 expected(second.y() + second.z(), second.x() + second.z(), second.x() + second.y());
  CHECK(m.volume == Approx(volume).epsilon(1e-9));
  for (int k = 0; k < 3; ++k)
    CHECK(m.inertiaPerMass[k] == Approx(expected[k] / volume).epsilon(1e-3));
  CHECK(m.boundingRadius == Approx(h.norm()));
  CHECK(m.finite);

  // Without thickness: no volume, the inertia of a lamina.
  const Scalar thin[] = {0.7, 0.3, 0.0};
  const MassProperties t = plate.massProperties(thin);
  CHECK(t.volume == 0);
  CHECK(t.inertiaPerMass.x() == Approx(0.6 * 0.6 / 12));
  CHECK(t.inertiaPerMass.y() == Approx(1.4 * 1.4 / 12));
  CHECK(t.inertiaPerMass.z() == Approx((0.6 * 0.6 + 1.4 * 1.4) / 12));
}

TEST_CASE("cylinder mass properties match numerical integration", "[walls]") {
  Cylinder cylinder{Params()};
  const Scalar R = 0.4, L = 1.1;
  const Scalar row[] = {R, L, 0.0};
  const MassProperties m = cylinder.massProperties(row);
  // Midpoint rule in cylindrical coordinates.
  const int nr = 60, nphi = 90, nz = 60;
  Scalar volume = 0, ixx = 0, izz = 0;
  for (int a = 0; a < nr; ++a)
    for (int b = 0; b < nphi; ++b)
      for (int c = 0; c < nz; ++c) {
        const Scalar rho = (a + 0.5) * R / nr, phi = (b + 0.5) * 2 * M_PI / nphi;
        const Scalar z = -L + (c + 0.5) * 2 * L / nz;
        const Scalar dv = rho * (R / nr) * (2 * M_PI / nphi) * (2 * L / nz);
        const Scalar y = rho * std::sin(phi);
        volume += dv;
        ixx += (y * y + z * z) * dv;
        izz += rho * rho * dv;
      }
  CHECK(m.volume == Approx(volume).epsilon(1e-6));
  CHECK(m.inertiaPerMass.x() == Approx(ixx / volume).epsilon(1e-3));
  CHECK(m.inertiaPerMass.y() == Approx(ixx / volume).epsilon(1e-3));
  CHECK(m.inertiaPerMass.z() == Approx(izz / volume).epsilon(1e-3));
  CHECK(m.boundingRadius == Approx(std::hypot(R, L)));
}

TEST_CASE("plate and cylinder bounds are tight boxes of their surfaces", "[walls][property]") {
  Plate plate{Params()};
  Cylinder cylinder{Params()};
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<Scalar> u(-1, 1), size(0.2, 2.0);
  BodyStore b;
  b.resize(1);
  for (int pose = 0; pose < 1000; ++pose) {
    b.x[0] = Vec3(u(rng), u(rng), u(rng)) * 10;
    b.q[0] = randomRotation(rng);
    const bool isPlate = pose % 2 == 0;
    const Scalar row[] = {size(rng), size(rng), isPlate ? 0.3 * std::abs(u(rng)) : 0.0};
    Vec3 lo, hi;
    std::vector<Vec3> surface; // world points, extremes included
    if (isPlate) {
      plate.bounds(b, 0, row, lo, hi);
      const Vec3 h = Plate::halfExtents(row);
      for (int c = 0; c < 8; ++c)
        surface.push_back(
            Vec3(c & 1 ? h.x() : -h.x(), c & 2 ? h.y() : -h.y(), c & 4 ? h.z() : -h.z()));
    } else {
      cylinder.bounds(b, 0, row, lo, hi);
      for (int a = 0; a < 720; ++a)
        for (Scalar z : {-row[1], row[1]})
          surface.emplace_back(row[0] * std::cos(a * M_PI / 360), row[0] * std::sin(a * M_PI / 360),
                               z);
    }
    Vec3 minSeen = Vec3::Constant(INFINITY), maxSeen = -minSeen;
    for (const Vec3& s : surface) {
      const Vec3 w = b.x[0] + b.q[0] * s;
      minSeen = minSeen.cwiseMin(w);
      maxSeen = maxSeen.cwiseMax(w);
    }
    INFO("pose " << pose);
    const Scalar tol = isPlate ? 1e-9 : 1e-4 * (row[0] + row[1]);
    CHECK((lo - minSeen).maxCoeff() <= 1e-9);
    CHECK((maxSeen - hi).maxCoeff() <= 1e-9);
    CHECK((minSeen - lo).maxCoeff() <= tol);
    CHECK((hi - maxSeen).maxCoeff() <= tol);
  }
}

TEST_CASE("cylinder surface distance bounds the detector's distance from below",
          "[walls][property]") {
  // The broad phase pairs by surfaceDistance: it must never exceed the true
  // distance, or contacts would be missed. Checked against the tube/bar
  // surface sampled densely.
  Cylinder cylinder{Params()};
  Plate plate{Params()};
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<Scalar> u(-1, 1), size(0.3, 1.5);
  BodyStore b;
  b.resize(1);
  for (int pose = 0; pose < 1000; ++pose) {
    b.x[0] = Vec3(u(rng), u(rng), u(rng)) * 5;
    b.q[0] = randomRotation(rng);
    const Scalar R = size(rng), L = size(rng);
    const Scalar row[] = {R, L, Scalar(pose % 2)};
    const Vec3 local = Vec3(1.5 * R, 1.5 * R, 1.5 * L).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    const Vec3 p = b.x[0] + b.q[0] * local;
    // The tube's wall (lateral surface) is part of both sides.
    Scalar nearest = INFINITY;
    for (int a = 0; a < 360; ++a)
      for (int s = 0; s <= 100; ++s) {
        const Vec3 w(R * std::cos(a * M_PI / 180), R * std::sin(a * M_PI / 180), -L + s * L / 50);
        nearest = std::min(nearest, (w - local).norm());
      }
    const Scalar d = cylinder.surfaceDistance(b, 0, row, p);
    INFO("pose " << pose << " side " << (pose % 2 ? "inner" : "outer"));
    CHECK(std::abs(d) <= nearest + 1e-9);
    const Scalar rho = std::hypot(local.x(), local.y());
    if (pose % 2 && std::abs(local.z()) <= L) {
      CHECK(d == Approx(R - rho));
    }
    // A plate's surface distance, sampled the same way over its two faces.
    const Scalar prow[] = {R, L, 0.0};
    Scalar nearestPlate = INFINITY;
    for (int s = 0; s <= 100; ++s)
      for (int q = 0; q <= 100; ++q)
        nearestPlate =
            std::min(nearestPlate, (Vec3(-R + s * R / 50, -L + q * L / 50, 0) - local).norm());
    const Scalar dp = plate.surfaceDistance(b, 0, prow, p);
    CHECK(dp <= nearestPlate + 1e-9);
    CHECK(dp >= nearestPlate - 0.5 * std::hypot(R, L) / 50 - 1e-9);
  }
}
