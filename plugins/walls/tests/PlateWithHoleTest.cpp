// The plate with a hole: parameters, mass properties against Monte Carlo
// integration, and the sphere-plate-with-hole detector against a brute-force
// search over the sampled boundary (faces, hole wall, rim, sides) over random
// poses of thin and thick plates, including the far rim point.
#include "PlateWithHole.hpp"
#include "SpherePlateWithHoleDetector.hpp"
#include "WallTestSupport.hpp"
#include "vedo/Error.hpp"
#include <catch2/catch.hpp>
#include <cmath>

using namespace vedo;
using namespace walltest;
using vedo::walls::PlateWithHole;
using vedo::walls::SpherePlateWithHoleDetector;

namespace {
RawParam scalar(double v, int line = 0) {
  return rawScalar(v, SourceLoc{"s.yaml", line, 5});
}

// The boundary of the plate (half extents h, hole radius R) in its frame:
// grid points of the faces outside the hole, the rim circles, the hole's
// wall and the four sides. `spacing` bounds how far any boundary point is
// from a sample (a cell that the hole cuts counts whole).
std::vector<Vec3> sampleHoledPlate(const Vec3& h, Scalar R, Scalar& spacing) {
  const int cells = 80, angles = 720, layers = 8;
  std::vector<Vec3> pts;
  const Scalar dx = 2 * h.x() / cells, dy = 2 * h.y() / cells, dz = 2 * h.z() / layers;
  for (Scalar z : {-h.z(), h.z()}) {
    for (int s = 0; s <= cells; ++s)
      for (int t = 0; t <= cells; ++t) {
        const Vec3 p(-h.x() + s * dx, -h.y() + t * dy, z);
        if (std::hypot(p.x(), p.y()) >= R) pts.push_back(p);
      }
    for (int l = 0; l <= layers; ++l) // sides
      for (int s = 0; s <= cells; ++s) {
        const Scalar zz = -h.z() + l * dz;
        for (Scalar side : {-1.0, 1.0}) {
          pts.emplace_back(side * h.x(), -h.y() + s * dy, zz);
          pts.emplace_back(-h.x() + s * dx, side * h.y(), zz);
        }
      }
  }
  for (int a = 0; a < angles; ++a)
    for (int l = 0; l <= layers; ++l) {
      const Scalar phi = 2 * M_PI * a / angles;
      pts.emplace_back(R * std::cos(phi), R * std::sin(phi), -h.z() + l * dz);
    }
  spacing = std::hypot(dx, dy) + M_PI * R / angles + dz;
  return pts;
}

// On the boundary, to 1e-9: a face outside the hole, the hole's wall or a
// side.
bool onBoundary(const Vec3& w, const Vec3& h, Scalar R) {
  const Scalar e = 1e-9, rho = std::hypot(w.x(), w.y());
  const bool within = (w.cwiseAbs() - h).maxCoeff() <= e;
  const bool face = std::abs(std::abs(w.z()) - h.z()) < e && rho >= R - e;
  const bool wall = std::abs(rho - R) < e;
  const bool side = std::abs(std::abs(w.x()) - h.x()) < e || std::abs(std::abs(w.y()) - h.y()) < e;
  return within && (face || wall || side);
}
} // namespace

TEST_CASE("plate-with-hole parameters: the hole must lie inside the plate", "[walls]") {
  PlateWithHole plate{Params()};
  const ParamSpecs specs = PlateWithHole::specs();
  RawParams raw{{"half_length_x", scalar(1.0)},
                {"half_length_y", scalar(0.5)},
                {"hole_radius", scalar(0.3, 7)}};
  CHECK(plate.shapeRow(Params::validate(specs, raw, {}, "plate-with-hole")) ==
        std::vector<Scalar>{1.0, 0.5, 0.0, 0.3});
  raw["thickness"] = scalar(0.1);
  CHECK(plate.shapeRow(Params::validate(specs, raw, {}, "plate-with-hole")) ==
        std::vector<Scalar>{1.0, 0.5, 0.1, 0.3});
  raw["hole_radius"] = scalar(0.5, 7);
  try {
    plate.shapeRow(Params::validate(specs, raw, {}, "plate-with-hole"));
    FAIL("a hole as wide as the plate was accepted");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK(what.find("s.yaml:7:5") != std::string::npos);
    CHECK(what.find("hole_radius") != std::string::npos);
    CHECK(what.find("below both half lengths") != std::string::npos);
  }
  raw.erase("hole_radius");
  CHECK_THROWS_AS(Params::validate(specs, raw, {}, "plate-with-hole"), InputError);
  CHECK(plate.rowNames().size() == PlateWithHole::RowSize);
}

TEST_CASE("plate-with-hole mass properties match Monte Carlo integration", "[walls]") {
  PlateWithHole plate{Params()};
  const Scalar cases[][4] = {{0.7, 0.3, 0.1, 0.2}, {0.5, 0.5, 0.6, 0.45}, {1.0, 0.8, 0.0, 0.5}};
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<Scalar> u(-1, 1);
  for (const auto& row : cases) {
    INFO("row " << row[0] << " " << row[1] << " " << row[2] << " " << row[3]);
    const MassProperties m = plate.massProperties(row);
    // Uniform points of the box (of the rectangle when thin) outside the hole.
    const Vec3 box(row[0], row[1], row[2] / 2);
    const int samples = 2000000;
    Scalar hits = 0;
    Vec3 second = Vec3::Zero();
    for (int k = 0; k < samples; ++k) {
      const Vec3 p = box.cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
      if (std::hypot(p.x(), p.y()) < row[3]) continue;
      hits += 1;
      second += p.cwiseProduct(p);
    }
    second /= hits;
    CHECK(m.volume == Approx(8 * box.prod() * hits / samples).epsilon(4e-3).margin(1e-15));
    CHECK(m.volume == Approx((4 * row[0] * row[1] - M_PI * row[3] * row[3]) * row[2]));
    CHECK(m.inertiaPerMass.x() == Approx(second.y() + second.z()).epsilon(4e-3));
    CHECK(m.inertiaPerMass.y() == Approx(second.x() + second.z()).epsilon(4e-3));
    CHECK(m.inertiaPerMass.z() == Approx(second.x() + second.y()).epsilon(4e-3));
    CHECK(m.boundingRadius == Approx(box.norm()));
  }
}

TEST_CASE("plate-with-hole surface distance and detector match the sampled boundary",
          "[walls][property]") {
  const std::size_t n = 800;
  std::mt19937_64 rng(606);
  std::uniform_real_distribution<Scalar> u(-1, 1), half(0.5, 2.0), unit(0, 1), radius(0.05, 0.6);
  Batch t;
  t.resize(n);
  t.storage.resize(2 * n); // two points per pair at most
  t.ctx.maxGap = INFINITY; // every point commits
  PlateWithHole plate{Params()};
  std::vector<Vec3> localCentre(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Scalar hx = half(rng), hy = half(rng);
    const Scalar R = (0.1 + 0.85 * unit(rng)) * std::min(hx, hy);
    const Scalar thickness = k % 2 ? 0.0 : 0.05 + 0.4 * unit(rng);
    const std::vector<Scalar> row{hx, hy, thickness, R};
    const Scalar r = radius(rng);
    // Half the centres over the hole, where the rim and the wall matter.
    const Vec3 reach = k % 4 < 2 ? Vec3(R, R, 0.5 * thickness + 1.5 * r)
                                 : Vec3(hx + 1.5 * r, hy + 1.5 * r, 0.5 * thickness + 1.5 * r);
    localCentre[k] = reach.cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    const Quat q = randomRotation(rng);
    const Vec3 xj = Vec3(u(rng), u(rng), u(rng)) * 10;
    t.setWall(k, xj, q, row, plate.massProperties(row.data()).boundingRadius);
    t.setSphere(k, xj + q * localCentre[k], r);
  }
  const std::size_t count = t.run(SpherePlateWithHoleDetector(), 10);
  std::size_t next = 0;
  int inside = 0, wall = 0, seated = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Index i = t.sphere(k), j = t.wall(k);
    const Vec3 &xi = t.bodies.x[i], &xj = t.bodies.x[j];
    const Quat& q = t.bodies.q[j];
    const Scalar r = t.bodies.radius[i];
    const Scalar* row = t.walls.row(t.bodies.shapeRow[j]);
    const Vec3 h(row[0], row[1], 0.5 * row[2]);
    const Scalar R = row[3];
    const Vec3 lc = localCentre[k];
    const Scalar rho = std::hypot(lc.x(), lc.y());
    INFO("pose " << k << " local centre " << lc.transpose() << " h " << h.transpose() << " R "
                 << R);
    REQUIRE(next < count);
    const Contact& c = t.storage[next++];
    REQUIRE(c.pair == 10 + k);
    CHECK(c.slot == 2 * c.pair);
    CHECK(c.i == i);
    CHECK(c.j == j);
    CHECK(c.n.norm() == Approx(1).margin(1e-12));
    const Scalar dist = r - c.overlap;
    const Vec3 w = q.conjugate() * (xi - dist * c.n - xj);
    CHECK(onBoundary(w, h, R));
    Scalar spacing, nearest = INFINITY;
    for (const Vec3& s : sampleHoledPlate(h, R, spacing))
      nearest = std::min(nearest, (s - lc).norm());
    CHECK(std::abs(dist) <= nearest + 1e-9);
    CHECK(std::abs(dist) >= nearest - spacing - 1e-9);
    const bool in = (lc.cwiseAbs() - h).maxCoeff() < 0 && rho > R;
    CHECK((dist < 0) == in);
    inside += in;
    // The kernel's broad phase sees the same distance.
    CHECK(plate.surfaceDistance(t.bodies, j, row, xi) == Approx(dist).margin(1e-12));
    CHECK((xi + c.ri - (xj + c.rj)).norm() < 1e-12);
    CHECK((c.ri + (r - 0.5 * c.overlap) * c.n).norm() < 1e-12);
    if (std::abs(std::abs(w.z()) - h.z()) > 1e-6 && std::abs(std::hypot(w.x(), w.y()) - R) < 1e-9) {
      CHECK(c.radius == Approx(R > r ? r * R / (R - r) : r));
      ++wall;
    }
    if (!(rho < R)) continue;
    // Over or in the hole: the far rim point, diametrically opposite.
    REQUIRE(next < count);
    const Contact& f = t.storage[next++];
    REQUIRE(f.pair == c.pair);
    CHECK(f.slot == 2 * c.pair + 1);
    const Scalar farDist = r - f.overlap;
    const Vec3 wf = q.conjugate() * (xi - farDist * f.n - xj);
    const Vec3 expected(-R * lc.x() / rho, -R * lc.y() / rho,
                        std::max(-h.z(), std::min(h.z(), lc.z())));
    CHECK((wf - expected).norm() < 1e-9);
    CHECK(farDist == Approx((lc - expected).norm()).epsilon(1e-12));
    CHECK((xi + f.ri - (xj + f.rj)).norm() < 1e-12);
    seated += f.overlap > 0;
  }
  CHECK(next == count);
  CHECK(inside > 20);
  CHECK(wall > 20);
  CHECK(seated > 20);
}

TEST_CASE("sphere-plate-with-hole analytic cases: face, rim, seated, wall, maxGap", "[walls]") {
  Batch t;
  t.resize(1);
  t.storage.resize(2);
  t.ctx.maxGap = 0;
  // Thin plate, hole radius 0.3, at (1, 2, 3).
  t.setWall(0, Vec3(1, 2, 3), Quat::Identity(), {1.0, 1.0, 0.0, 0.3}, std::sqrt(2.0));
  auto at = [&](const Vec3& local, Scalar r) {
    t.spheres = ShapeTable();
    t.setSphere(0, Vec3(1, 2, 3) + local, r);
    return t.run(SpherePlateWithHoleDetector());
  };
  // On the face beside the hole.
  REQUIRE(at(Vec3(0.6, 0, 0.4), 0.5) == 1);
  CHECK((t.storage[0].n - Vec3(0, 0, 1)).norm() < 1e-12);
  CHECK(t.storage[0].overlap == Approx(0.1));
  // A small sphere in the middle of the hole touches nothing.
  CHECK(at(Vec3(0, 0, 0), 0.2) == 0);
  // Seated on the rim: 0.4 above the rim's plane, both points at 0.5.
  REQUIRE(at(Vec3(0, 0, 0.4), 0.6) == 2);
  for (int p = 0; p < 2; ++p) {
    CHECK(t.storage[p].overlap == Approx(0.1));
    CHECK(t.storage[p].n.z() == Approx(0.8));
  }
  CHECK((t.storage[0].n + t.storage[1].n - Vec3(0, 0, 1.6)).norm() < 1e-12);
  // Off-centre: the near point overlaps more than the far one.
  REQUIRE(at(Vec3(0.05, 0, 0.4), 0.6) == 2);
  CHECK(t.storage[0].overlap > t.storage[1].overlap);
  CHECK(t.storage[0].n.x() < 0);
  CHECK(t.storage[1].n.x() > 0);
  // Thick plate: a sphere in the hole touching its wall, concave R*.
  t.walls = ShapeTable();
  t.setWall(0, Vec3(1, 2, 3), Quat::Identity(), {1.0, 1.0, 0.2, 0.3}, std::sqrt(2.01));
  REQUIRE(at(Vec3(0, 0.15, 0.05), 0.2) == 1);
  CHECK((t.storage[0].n - Vec3(0, -1, 0)).norm() < 1e-12);
  CHECK(t.storage[0].overlap == Approx(0.05));
  CHECK(t.storage[0].radius == Approx(0.2 * 0.3 / 0.1));
  t.ctx.maxGap = 0.6; // the far wall point, 0.45 from the centre, now commits
  REQUIRE(at(Vec3(0, 0.15, 0.05), 0.2) == 2);
  CHECK(t.storage[1].overlap == Approx(-0.25));
  CHECK((t.storage[1].n - Vec3(0, 1, 0)).norm() < 1e-12);
}
