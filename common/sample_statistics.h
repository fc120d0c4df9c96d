// Summary statistics of samples (Monte Carlo studies), without any library's distribution code.
#pragma once

#include <vector>

namespace hexbench {

/// Arithmetic mean; NaN for no values.
double mean(const std::vector<double>& values);
/// Sample standard deviation (divisor n − 1); NaN for fewer than two values.
double standardDeviation(const std::vector<double>& values);
/// The p-quantile (0 ≤ p ≤ 1) by linear interpolation between order statistics at (n − 1)·p
/// (Hyndman and Fan's definition 7, the default of R and NumPy); NaN for no values.
double quantile(std::vector<double> values, double p);
/// Ranks 1..n, ties given the mean of the ranks they span.
std::vector<double> ranks(const std::vector<double>& values);
/// Spearman's rank correlation: Pearson's correlation of the ranks. NaN for fewer than three
/// pairs or when either side is constant (no ranking to correlate).
double spearman(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace hexbench
