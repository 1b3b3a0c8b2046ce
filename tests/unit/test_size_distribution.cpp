// Size distributions: 1e4 diameters drawn by number against the analytic
// number CDF, by a Kolmogorov-Smirnov test at the 1 % level (critical
// distance 1.628 / sqrt(n) = 0.01628), for each kind and basis; mass-based
// distributions against their number form (Hatch-Choate for the log-normal,
// f_N ~ d^-3 for the uniform).
#include "vedo/Error.hpp"
#include "vedo/Random.hpp"
#include "vedo/SizeDistribution.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

using namespace vedo;
using Kind = SizeDistribution::Kind;
using Basis = SizeDistribution::Basis;

namespace {

constexpr std::size_t kN = 10000;
const double kCritical = 1.628 / std::sqrt(double(kN));

std::vector<double> draw(const SizeDistribution& d, std::uint64_t seed = 7) {
  const SizeSampler s(d);
  std::uint64_t state = seed;
  std::vector<double> out(kN);
  for (double& x : out) x = s.quantile(uniform01(state));
  return out;
}

// Largest distance between the sample's empirical CDF and `cdf`.
double ksDistance(std::vector<double> x, const std::function<double(double)>& cdf) {
  std::sort(x.begin(), x.end());
  double dmax = 0;
  const double n = double(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double f = cdf(x[k]);
    dmax = std::max({dmax, std::abs(double(k + 1) / n - f), std::abs(double(k) / n - f)});
  }
  return dmax;
}

double phi(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

SizeDistribution make(Kind k, Basis b, double a, double bb) {
  SizeDistribution d;
  d.kind = k;
  d.basis = b;
  d.a = a;
  d.b = bb;
  return d;
}

} // namespace

TEST_CASE("size distribution: log-normal by number and by mass (Hatch-Choate) pass KS at 1 %") {
  const double median = 1e-3, sigma = 0.4;
  const auto byNumber = draw(make(Kind::LogNormal, Basis::Number, median, sigma));
  const double dn =
      ksDistance(byNumber, [&](double x) { return phi(std::log(x / median) / sigma); });
  INFO("KS distance " << dn << ", critical " << kCritical);
  CHECK(dn < kCritical);
  // By mass: the number median is exp(-3 sigma^2) times the mass median.
  const auto byMass = draw(make(Kind::LogNormal, Basis::Mass, median, sigma));
  const double nm = median * std::exp(-3 * sigma * sigma);
  const double dm = ksDistance(byMass, [&](double x) { return phi(std::log(x / nm) / sigma); });
  INFO("by mass: KS distance " << dm);
  CHECK(dm < kCritical);
  // The test can fail: the same sample against a sigma 10 % off is rejected.
  const double wrong =
      ksDistance(byNumber, [&](double x) { return phi(std::log(x / median) / (1.1 * sigma)); });
  CHECK(wrong > kCritical);
}

TEST_CASE("size distribution: truncated Rosin-Rammler and uniform pass KS at 1 %") {
  SizeDistribution rr = make(Kind::RosinRammler, Basis::Number, 2e-3, 2.5);
  rr.min = 1e-3;
  rr.max = 3e-3;
  const auto F = [&](double x) { return 1 - std::exp(-std::pow(x / 2e-3, 2.5)); };
  const auto x = draw(rr);
  CHECK(*std::min_element(x.begin(), x.end()) >= 1e-3);
  CHECK(*std::max_element(x.begin(), x.end()) <= 3e-3);
  CHECK(ksDistance(x, [&](double d) { return (F(d) - F(1e-3)) / (F(3e-3) - F(1e-3)); }) <
        kCritical);

  const double a = 1e-3, b = 4e-3;
  CHECK(ksDistance(draw(make(Kind::Uniform, Basis::Number, a, b)),
                   [&](double d) { return (d - a) / (b - a); }) < kCritical);
  // Uniform by mass: the number density goes as d^-3.
  CHECK(ksDistance(draw(make(Kind::Uniform, Basis::Mass, a, b)), [&](double d) {
          return (1 / (a * a) - 1 / (d * d)) / (1 / (a * a) - 1 / (b * b));
        }) < kCritical);
}

TEST_CASE("size distribution: discrete mass fractions give the requested mass shares") {
  SizeDistribution d;
  d.kind = Kind::Discrete;
  d.basis = Basis::Mass;
  d.sizes = {1e-3, 2e-3, 4e-3};
  d.fractions = {0.2, 0.2, 0.6};
  const auto x = draw(d);
  std::vector<double> mass(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) mass[k] = x[k] * x[k] * x[k];
  // Number fractions n_i ~ f_i / d_i^3: (200, 25, 9.375) / 234.375.
  const double n1 = 200 / 234.375;
  const double got1 = double(std::count(x.begin(), x.end(), 1e-3)) / double(kN);
  CHECK(std::abs(got1 - n1) < 4 * std::sqrt(n1 * (1 - n1) / double(kN)));
  const SizeStatistics s = sizeStatistics(x, mass);
  CHECK(s.count == kN);
  CHECK(s.d10Number == 1e-3);
  CHECK(s.d90Number == 2e-3);
  CHECK(s.d50Mass == 4e-3); // 60 % of the mass is in the 4 mm class (about 400 bodies)
  CHECK(s.minDiameter == 1e-3);
  CHECK(s.maxDiameter == 4e-3);
}

TEST_CASE("size distribution: bad parameters are refused with a reason") {
  SizeDistribution d;
  d.kind = Kind::Discrete;
  d.sizes = {1e-3, 2e-3};
  d.fractions = {0.5, 0.4};
  CHECK_THROWS_WITH(checkDistribution(d), Catch::Contains("sum to 0.9, not 1"));
  d.fractions = {0.5, 0.5};
  d.sizes = {1e-3, 0};
  CHECK_THROWS_WITH(checkDistribution(d), Catch::Contains("sizes must be > 0"));
  CHECK_THROWS_WITH(checkDistribution(make(Kind::LogNormal, Basis::Number, 1e-3, 0)),
                    Catch::Contains("sigma must be > 0"));
  CHECK_THROWS_WITH(checkDistribution(make(Kind::Uniform, Basis::Number, 2e-3, 1e-3)),
                    Catch::Contains("must be >= min_size"));
  CHECK_THROWS_WITH(checkDistribution(make(Kind::RosinRammler, Basis::Mass, 1e-3, 2)),
                    Catch::Contains("give a truncation min > 0"));
  SizeDistribution t = make(Kind::Uniform, Basis::Number, 1e-3, 2e-3);
  t.min = 3e-3;
  t.max = 4e-3;
  CHECK_THROWS_WITH(checkDistribution(t), Catch::Contains("leaves none"));
}
