#include "study/statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace autopath::study {

double Quantile(const std::vector<double>& sorted, double p) {
  const double pos = p * static_cast<double>(sorted.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  const std::size_t j = std::min(i + 1, sorted.size() - 1);
  const double a = sorted[i], b = sorted[j];
  const double f = pos - static_cast<double>(i);
  if (a == b || f == 0.0) return a;   // also keeps infinite samples from giving inf - inf
  return a + f * (b - a);
}

Summary Summarise(std::vector<double> samples) {
  Summary s;
  if (samples.empty()) return s;
  std::sort(samples.begin(), samples.end());
  const double n = static_cast<double>(samples.size());
  s.count = static_cast<int>(samples.size());
  s.mean = std::accumulate(samples.begin(), samples.end(), 0.0) / n;
  if (samples.size() >= 2) {
    double ss = 0.0;
    for (double v : samples) ss += (v - s.mean) * (v - s.mean);
    s.std = std::sqrt(ss / (n - 1.0));
  }
  s.median = Quantile(samples, 0.5);
  s.p95 = Quantile(samples, 0.95);
  s.min = samples.front();
  s.max = samples.back();
  return s;
}

std::vector<int> SafetyRanks(const std::vector<double>& min_distance_m) {
  std::vector<int> ranks(min_distance_m.size());
  for (std::size_t i = 0; i < min_distance_m.size(); ++i) {
    if (std::isnan(min_distance_m[i])) throw std::invalid_argument("SafetyRanks: distance " + std::to_string(i) + " is NaN");
    // 1 + the number of runs strictly safer.
    ranks[i] = 1 + static_cast<int>(std::count_if(min_distance_m.begin(), min_distance_m.end(),
                                                  [&](double d) { return d > min_distance_m[i]; }));
  }
  return ranks;
}

}  // namespace autopath::study
