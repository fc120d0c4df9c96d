// The paper's statistics for resolution and repeatability tests (section 6.3, eqs. 17–27).
//
// A test records several segments of readings; each segment is cleaned of gross errors by the
// 3σ rule once (eqs. 17–23), the cleaned readings are compared with the segment's theoretical
// value (eq. 25), and the deviations of all segments give a pooled standard deviation (eq. 26)
// and the estimated step with its ±3σ band (eq. 27).
#pragma once

#include <vector>

namespace hexbench::sim {

struct SegmentStatistics {
  int count = 0;            // N_j
  double mean = 0.0;        // eq. 17
  double sigma = 0.0;       // eq. 19 (Bessel)
  std::vector<double> cleaned;  // x'_j: readings with |v| ≤ 3σ_j (eq. 20 removes the rest)
  int rejected = 0;         // M_j
  double cleaned_mean = 0.0;   // eq. 21
  double cleaned_sigma = 0.0;  // eq. 23
};

/// Arithmetic mean (eq. 17); the vector must not be empty.
double mean(const std::vector<double>& readings);

/// Mean, Bessel standard deviation and one pass of the 3σ rule over one segment (eqs. 17–23).
/// Needs at least two readings (and two left after cleaning for σ'); throws
/// std::invalid_argument otherwise.
SegmentStatistics analyzeSegment(const std::vector<double>& readings);

/// σ by the shortcut of eq. 24, √((Σx² − (Σx)²/n)/(n − 1)): the same value as eq. 23 up to
/// rounding (which it is more exposed to for readings far from zero).
double shortcutSigma(const std::vector<double>& readings);

struct StepEstimate {
  double step = 0.0;   // st' of eq. 27: the theoretical step plus the mean deviation
  double sigma = 0.0;  // σ of eq. 26, pooled over every cleaned reading
  double lower() const { return step - 3.0 * sigma; }
  double upper() const { return step + 3.0 * sigma; }
  int readings = 0;    // Σ (N_j − M_j)
  int rejected = 0;    // Σ M_j
};

/// Eqs. 25–27 for segments whose theoretical values are `theoretical` (x_tj, one per segment)
/// and whose commanded step is `step` (st). Eq. 27 adds the mean of the cleaned readings to st;
/// taken literally that is an absolute position, so the deviations s = x' − x_t of eq. 25 are
/// averaged, which is what makes st' a step estimate.
StepEstimate estimateStep(const std::vector<std::vector<double>>& segments, const std::vector<double>& theoretical,
                          double step);

}  // namespace hexbench::sim
