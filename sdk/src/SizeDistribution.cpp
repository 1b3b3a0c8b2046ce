#include "vedo/SizeDistribution.hpp"

#include "vedo/Error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace vedo {

namespace {

constexpr std::size_t kNodes = 8192;

std::string num(Scalar x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

using Kind = SizeDistribution::Kind;
using Basis = SizeDistribution::Basis;

// Number density per unit ln d, unnormalised.
Scalar densityPerLog(const SizeDistribution& d, Scalar x) {
  const bool mass = d.basis == Basis::Mass;
  switch (d.kind) {
  case Kind::Uniform:
    return mass ? std::pow(x, -2.0) : x; // g(d) d: 1 or d^-3, times d
  case Kind::LogNormal: {
    const Scalar median = mass ? d.a * std::exp(-3 * d.b * d.b) : d.a;
    const Scalar z = std::log(x / median) / d.b;
    return std::exp(-0.5 * z * z);
  }
  case Kind::RosinRammler: {
    const Scalar r = x / d.a;
    return std::pow(r, mass ? d.b - 3 : d.b) * std::exp(-std::pow(r, d.b));
  }
  case Kind::Discrete:
    break;
  }
  return 0;
}

// The range outside of which the number fraction is below ~1e-19.
void naturalRange(const SizeDistribution& d, Scalar& lo, Scalar& hi) {
  const bool mass = d.basis == Basis::Mass;
  switch (d.kind) {
  case Kind::Uniform:
    lo = d.a, hi = d.b;
    return;
  case Kind::LogNormal: {
    const Scalar median = mass ? d.a * std::exp(-3 * d.b * d.b) : d.a;
    lo = median * std::exp(-9 * d.b);
    hi = median * std::exp(9 * d.b);
    return;
  }
  case Kind::RosinRammler:
    hi = d.a * std::pow(45.0, 1 / d.b);
    // Number CDF near 0 grows as d^n (by number) or d^(n-3) (by mass).
    lo = d.a * std::pow(1e-19, 1 / (mass ? d.b - 3 : d.b));
    return;
  case Kind::Discrete:
    break;
  }
}

} // namespace

void checkDistribution(const SizeDistribution& d) {
  if (!(d.min >= 0)) throw Error("the truncation min must be >= 0 m (got " + num(d.min) + ")");
  if (!(d.max > d.min))
    throw Error("the truncation max (" + num(d.max) + " m) must exceed min (" + num(d.min) + " m)");
  const bool mass = d.basis == Basis::Mass;
  switch (d.kind) {
  case Kind::Discrete: {
    if (d.sizes.empty()) throw Error("a discrete distribution needs at least one size");
    if (d.sizes.size() != d.fractions.size())
      throw Error(std::to_string(d.sizes.size()) + " sizes but " +
                  std::to_string(d.fractions.size()) + " fractions; give one fraction per size");
    Scalar sum = 0;
    bool any = false;
    for (std::size_t k = 0; k < d.sizes.size(); ++k) {
      if (!(d.sizes[k] > 0) || !std::isfinite(d.sizes[k]))
        throw Error("size " + num(d.sizes[k]) + " m: sizes must be > 0");
      if (!(d.fractions[k] >= 0) || !std::isfinite(d.fractions[k]))
        throw Error("fraction " + num(d.fractions[k]) + ": fractions must be >= 0");
      sum += d.fractions[k];
      any = any || (d.fractions[k] > 0 && d.sizes[k] >= d.min && d.sizes[k] <= d.max);
    }
    if (!(std::abs(sum - 1) <= 1e-6)) throw Error("the fractions sum to " + num(sum) + ", not 1");
    if (!any) throw Error("no size with a fraction > 0 lies within the truncation [min, max]");
    return;
  }
  case Kind::Uniform:
    if (!(d.a > 0)) throw Error("uniform: min_size must be > 0 m (got " + num(d.a) + ")");
    if (!(d.b >= d.a) || !std::isfinite(d.b))
      throw Error("uniform: max_size (" + num(d.b) + " m) must be >= min_size (" + num(d.a) +
                  " m)");
    break;
  case Kind::LogNormal:
    if (!(d.a > 0) || !std::isfinite(d.a))
      throw Error("log-normal: the median must be > 0 m (got " + num(d.a) + ")");
    if (!(d.b > 0) || !std::isfinite(d.b))
      throw Error("log-normal: sigma must be > 0 (got " + num(d.b) + ")");
    break;
  case Kind::RosinRammler:
    if (!(d.a > 0) || !std::isfinite(d.a))
      throw Error("rosin-rammler: d63 must be > 0 m (got " + num(d.a) + ")");
    if (!(d.b > 0) || !std::isfinite(d.b))
      throw Error("rosin-rammler: the spread n must be > 0 (got " + num(d.b) + ")");
    if (mass && !(d.b > 3) && !(d.min > 0))
      throw Error("rosin-rammler by mass with n <= 3 has infinitely many fine bodies per unit "
                  "mass: give a truncation min > 0");
    break;
  }
  Scalar lo = 0, hi = 0;
  naturalRange(d, lo, hi);
  if (!(std::max(lo, d.min) <= std::min(hi, d.max)))
    throw Error("the truncation [" + num(d.min) + ", " + num(d.max) +
                "] m leaves none of the distribution (it lies in [" + num(lo) + ", " + num(hi) +
                "] m)");
}

SizeSampler::SizeSampler(const SizeDistribution& d) : d_(d) {
  checkDistribution(d);
  if (d.kind == Kind::Discrete) {
    Scalar total = 0;
    Scalar cube = 0;
    for (std::size_t k = 0; k < d.sizes.size(); ++k) {
      const Scalar s = d.sizes[k];
      if (!(d.fractions[k] > 0) || s < d.min || s > d.max) continue;
      // Number fraction of a class given by mass: its mass over one body's.
      const Scalar n = d.basis == Basis::Mass ? d.fractions[k] / (s * s * s) : d.fractions[k];
      sizes_.push_back(s);
      total += n;
      cum_.push_back(total);
      cube += n * s * s * s;
    }
    for (Scalar& c : cum_) c /= total;
    cum_.back() = 1;
    meanCube_ = cube / total;
    lo_ = *std::min_element(sizes_.begin(), sizes_.end());
    hi_ = *std::max_element(sizes_.begin(), sizes_.end());
    return;
  }
  naturalRange(d, lo_, hi_);
  lo_ = std::max(lo_, d.min);
  hi_ = std::min(hi_, d.max);
  if (!(hi_ > lo_ * (1 + 1e-12))) { // one size
    x_ = {lo_};
    cdf_ = {1};
    meanCube_ = lo_ * lo_ * lo_;
    return;
  }
  // Trapezoids in ln d, where every one of these densities is smooth.
  x_.resize(kNodes);
  cdf_.resize(kNodes);
  const Scalar u0 = std::log(lo_), h = (std::log(hi_) - u0) / Scalar(kNodes - 1);
  Scalar prev = densityPerLog(d, lo_), total = 0, cube = 0;
  Scalar prevCube = prev * lo_ * lo_ * lo_;
  x_[0] = lo_;
  cdf_[0] = 0;
  for (std::size_t k = 1; k < kNodes; ++k) {
    const Scalar x = k + 1 == kNodes ? hi_ : std::exp(u0 + h * Scalar(k));
    const Scalar g = densityPerLog(d, x), gc = g * x * x * x;
    total += 0.5 * h * (prev + g);
    cube += 0.5 * h * (prevCube + gc);
    prev = g;
    prevCube = gc;
    x_[k] = x;
    cdf_[k] = total;
  }
  if (!(total > 0) || !std::isfinite(total))
    throw Error("the distribution has no bodies within its truncation");
  for (Scalar& c : cdf_) c /= total;
  meanCube_ = cube / total;
}

Scalar SizeSampler::quantile(Scalar u) const {
  if (!sizes_.empty()) {
    const auto it = std::upper_bound(cum_.begin(), cum_.end(), u);
    return sizes_[std::min<std::size_t>(std::size_t(it - cum_.begin()), sizes_.size() - 1)];
  }
  if (x_.size() == 1) return x_[0];
  const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
  const std::size_t k = std::clamp<std::size_t>(std::size_t(it - cdf_.begin()), 1, x_.size() - 1);
  const Scalar c0 = cdf_[k - 1], c1 = cdf_[k];
  const Scalar f = c1 > c0 ? std::clamp((u - c0) / (c1 - c0), 0.0, 1.0) : 0.0;
  return std::exp(std::log(x_[k - 1]) + f * (std::log(x_[k]) - std::log(x_[k - 1])));
}

Scalar SizeSampler::numberCdf(Scalar d) const {
  if (!sizes_.empty()) {
    Scalar c = 0;
    for (std::size_t k = 0; k < sizes_.size(); ++k)
      if (sizes_[k] <= d) c = cum_[k];
    return c;
  }
  if (d < x_.front()) return 0;
  if (d >= x_.back()) return 1;
  const auto it = std::upper_bound(x_.begin(), x_.end(), d);
  const std::size_t k = std::size_t(it - x_.begin());
  const Scalar f = std::log(d / x_[k - 1]) / std::log(x_[k] / x_[k - 1]);
  return cdf_[k - 1] + f * (cdf_[k] - cdf_[k - 1]);
}

SizeStatistics sizeStatistics(std::vector<Scalar> diameters, const std::vector<Scalar>& masses) {
  SizeStatistics s;
  const std::size_t n = diameters.size();
  s.count = n;
  if (n == 0) return s;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return diameters[a] < diameters[b]; });
  Scalar sum = 0;
  for (std::size_t k = 0; k < n; ++k) {
    s.mass += masses[k];
    sum += diameters[k];
  }
  s.meanDiameter = sum / Scalar(n);
  s.minDiameter = diameters[order.front()];
  s.maxDiameter = diameters[order.back()];
  // The smallest diameter with at least the fraction q of the count (mass) at or below it.
  const auto byNumber = [&](Scalar q) {
    const std::size_t k = std::size_t(std::ceil(q * Scalar(n)));
    return diameters[order[std::min(n - 1, k > 0 ? k - 1 : 0)]];
  };
  s.d10Number = byNumber(0.1);
  s.d50Number = byNumber(0.5);
  s.d90Number = byNumber(0.9);
  Scalar at = 0;
  Scalar* marks[3] = {&s.d10Mass, &s.d50Mass, &s.d90Mass};
  const Scalar qs[3] = {0.1, 0.5, 0.9};
  int next = 0;
  for (std::size_t k = 0; k < n && next < 3; ++k) {
    at += masses[order[k]];
    while (next < 3 && at >= qs[next] * s.mass) *marks[next++] = diameters[order[k]];
  }
  while (next < 3) *marks[next++] = s.maxDiameter;
  return s;
}

} // namespace vedo
