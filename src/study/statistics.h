// Figures of the studies: summaries of samples (the paper's Fig. 7 shows mean and standard deviation;
// median and 95th percentile are printed beside them) and the safety ranks of section IV-A (Fig. 6).
#pragma once

#include <vector>

namespace autopath::study {

struct Summary {
  int count = 0;
  double mean = 0.0;
  double std = 0.0;      // sample standard deviation (n - 1); 0 for fewer than two samples
  double median = 0.0;
  double p95 = 0.0;
  double min = 0.0;
  double max = 0.0;
};

// Of `samples` in any order; all zero for none. Percentiles interpolate linearly between order
// statistics (the median of an even count is the mean of the middle two); infinite samples are
// allowed and sort last.
Summary Summarise(std::vector<double> samples);

// The p-quantile (0 <= p <= 1) of `sorted` (ascending, not empty), interpolated as Summarise does.
double Quantile(const std::vector<double>& sorted, double p);

// Section IV-A: the runs of one scenario ranked by their minimum distance to any obstacle, largest
// first, so rank 1 is the safest. Equal distances share the best of their ranks (1, 2, 2, 4).
// Throws std::invalid_argument for a NaN distance.
std::vector<int> SafetyRanks(const std::vector<double>& min_distance_m);

}  // namespace autopath::study
