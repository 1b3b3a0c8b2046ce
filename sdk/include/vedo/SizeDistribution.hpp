// Particle size distributions for insertion: what fraction of the bodies (by
// number or by mass) has a diameter below d. Discrete (sieve classes with
// number or mass fractions), uniform, log-normal and Rosin-Rammler, each
// optionally truncated to [min, max]. Sampling is always by number (one
// body at a time), so a distribution given by mass is turned into its number
// density f_N(d) ~ f_M(d) / d^3 first (for spheres of one density; the
// conversion of the log-normal is Hatch-Choate's: the number median is the
// mass median x exp(-3 sigma^2)).
#pragma once

#include "vedo/Types.hpp"
#include <limits>
#include <vector>

namespace vedo {

struct SizeDistribution {
  enum class Kind { Discrete, Uniform, LogNormal, RosinRammler };
  enum class Basis { Number, Mass }; // what the fractions or the CDF count
  Kind kind = Kind::Uniform;
  Basis basis = Basis::Number;
  // Discrete: diameters (m) and their fractions (sum 1).
  std::vector<Scalar> sizes, fractions;
  // Uniform: [a, b] (m). LogNormal: a = median diameter (m), b = sigma of
  // ln d. RosinRammler: a = d63 (m; 63.2 % below it), b = the spread n;
  // F(d) = 1 - exp(-(d / d63)^n).
  Scalar a = 0, b = 0;
  // Truncation, diameters in m (0 and infinity: none).
  Scalar min = 0, max = std::numeric_limits<Scalar>::infinity();
};

// Checks the parameters (fractions summing to 1 within 1e-6, sizes > 0,
// min < max, a truncation that leaves something, a mass-based distribution
// whose number of fine bodies is finite); throws Error saying what is wrong.
void checkDistribution(const SizeDistribution& d);

// Draws diameters by number. Continuous distributions are inverted through
// their number CDF tabulated on 8192 log-spaced diameters (interpolation
// error of the CDF below 1e-6, far under the 1.6e-2 a Kolmogorov-Smirnov
// test at 1 % detects on 1e4 samples).
class SizeSampler {
public:
  explicit SizeSampler(const SizeDistribution& d);
  // The diameter whose number CDF is u in [0, 1).
  Scalar quantile(Scalar u) const;
  // The number CDF (fraction of bodies with a diameter <= d).
  Scalar numberCdf(Scalar d) const;
  Scalar smallest() const { return lo_; } // diameters lie in [smallest, largest]
  Scalar largest() const { return hi_; }
  // Number-weighted mean of d^3 (for the mean body mass).
  Scalar meanCube() const { return meanCube_; }

private:
  SizeDistribution d_;
  std::vector<Scalar> x_, cdf_;     // diameters, number CDF
  std::vector<Scalar> sizes_, cum_; // discrete: sizes and cumulative number fractions
  Scalar lo_ = 0, hi_ = 0, meanCube_ = 0;
};

// What was actually drawn or inserted: count, mass, and the diameters
// below which 10, 50 and 90 % of the number and of the mass lie.
struct SizeStatistics {
  std::uint64_t count = 0;
  Scalar mass = 0;
  Scalar meanDiameter = 0; // by number
  Scalar d10Number = 0, d50Number = 0, d90Number = 0;
  Scalar d10Mass = 0, d50Mass = 0, d90Mass = 0;
  Scalar minDiameter = 0, maxDiameter = 0;
};
SizeStatistics sizeStatistics(std::vector<Scalar> diameters, const std::vector<Scalar>& masses);

} // namespace vedo
