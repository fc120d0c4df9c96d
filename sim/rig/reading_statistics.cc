#include "sim/rig/reading_statistics.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hexbench::sim {
double mean(const std::vector<double>& x) {
  double sum = 0.0;
  for (const double v : x) sum += v;
  return sum / double(x.size());
}

namespace {

// Bessel standard deviation from the residuals about `m` (eqs. 19 and 23).
double besselSigma(const std::vector<double>& x, double m) {
  double sum = 0.0;
  for (const double v : x) sum += (v - m) * (v - m);
  return std::sqrt(sum / double(x.size() - 1));
}

}  // namespace

SegmentStatistics analyzeSegment(const std::vector<double>& readings) {
  if (readings.size() < 2)
    throw std::invalid_argument("a segment needs at least two readings (got " + std::to_string(readings.size()) + ")");
  SegmentStatistics s;
  s.count = int(readings.size());
  s.mean = mean(readings);                 // eq. 17
  s.sigma = besselSigma(readings, s.mean);  // eqs. 18–19
  for (const double x : readings) {
    if (std::abs(x - s.mean) > 3.0 * s.sigma) {  // eq. 20
      ++s.rejected;
    } else {
      s.cleaned.push_back(x);
    }
  }
  if (s.cleaned.size() < 2)
    throw std::invalid_argument("fewer than two readings are left after the 3-sigma rule");
  s.cleaned_mean = mean(s.cleaned);                        // eq. 21
  s.cleaned_sigma = besselSigma(s.cleaned, s.cleaned_mean);  // eqs. 22–23
  return s;
}

double shortcutSigma(const std::vector<double>& x) {
  if (x.size() < 2) throw std::invalid_argument("the shortcut sigma needs at least two readings");
  double sum = 0.0, squares = 0.0;
  for (const double v : x) {
    sum += v;
    squares += v * v;
  }
  const double n = double(x.size());
  return std::sqrt((squares - sum * sum / n) / (n - 1.0));  // eq. 24
}

StepEstimate estimateStep(const std::vector<std::vector<double>>& segments, const std::vector<double>& theoretical,
                          double step) {
  if (segments.size() != theoretical.size())
    throw std::invalid_argument(std::to_string(segments.size()) + " segments but " + std::to_string(theoretical.size()) +
                                " theoretical values");
  StepEstimate e;
  double sum = 0.0, squares = 0.0;
  for (std::size_t j = 0; j < segments.size(); ++j) {
    const SegmentStatistics s = analyzeSegment(segments[j]);
    e.rejected += s.rejected;
    for (const double x : s.cleaned) {
      const double deviation = x - theoretical[j];  // eq. 25
      sum += deviation;
      squares += deviation * deviation;
      ++e.readings;
    }
  }
  const double n = double(e.readings);
  e.sigma = std::sqrt((squares - sum * sum / n) / (n - 1.0));  // eq. 26
  e.step = step + sum / n;                                      // eq. 27
  return e;
}

}  // namespace hexbench::sim
