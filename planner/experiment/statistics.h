#pragma once

#include <cstdint>
#include <span>

namespace microdex {

/// The standard normal quantile of a two-sided 95 % interval.
inline constexpr double kZ95 = 1.959964;

/// A confidence interval [lo, hi] for a proportion.
struct Interval {
  double lo = 0;
  double hi = 0;
};

/// The Wilson score interval for `successes` of `trials` at quantile `z`:
/// (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n), clamped to [0, 1] (exactly 0
/// at 0 successes and 1 at n); [0, 1] when `trials` is 0.
/// @throws std::invalid_argument when successes > trials, naming both.
Interval WilsonInterval(std::uint64_t successes, std::uint64_t trials, double z = kZ95);

/// The summary of a sample: count, mean, sample standard deviation (n - 1; 0 for fewer
/// than two values), minimum, quartiles (linear interpolation between order
/// statistics, Hyndman and Fan's type 7, as R and NumPy default to) and maximum. All 0
/// for an empty sample. Sums run in the order given, so equal inputs give equal bits.
struct SampleStats {
  std::uint64_t count = 0;
  double mean = 0;
  double sd = 0;
  double min = 0;
  double q1 = 0;
  double median = 0;
  double q3 = 0;
  double max = 0;
};

/// Summarizes `values`.
SampleStats Describe(std::span<const double> values);

}  // namespace microdex
