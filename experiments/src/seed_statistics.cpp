#include "uavnav/experiments/seed_statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "uavnav/policy/random.h"

namespace uavnav::experiments {
namespace {

// The q-quantile of sorted values, linear between order statistics at q · (n − 1).
double Quantile(const std::vector<double>& sorted, double q) {
  const double position = q * static_cast<double>(sorted.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(position));
  const size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

}  // namespace

Interval BootstrapMeanInterval(const std::vector<double>& values, double confidence, int resamples,
                               uint64_t seed) {
  if (values.empty()) throw std::invalid_argument("BootstrapMeanInterval: no values");
  if (resamples < 1) {
    throw std::invalid_argument("BootstrapMeanInterval: resamples must be >= 1, got " +
                                std::to_string(resamples));
  }
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw std::invalid_argument("BootstrapMeanInterval: confidence must be in (0, 1), got " +
                                std::to_string(confidence));
  }
  policy::Rng rng(seed);
  const size_t n = values.size();
  std::vector<double> means(resamples);
  for (double& mean : means) {
    double sum = 0.0;
    for (size_t i = 0; i < n; ++i) sum += values[rng.UniformInt(n)];
    mean = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  return {Quantile(means, (1.0 - confidence) / 2.0), Quantile(means, (1.0 + confidence) / 2.0)};
}

double InterquartileMean(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("InterquartileMean: no values");
  std::sort(values.begin(), values.end());
  const size_t cut = values.size() / 4;
  double sum = 0.0;
  for (size_t i = cut; i < values.size() - cut; ++i) sum += values[i];
  return sum / static_cast<double>(values.size() - 2 * cut);
}

}  // namespace uavnav::experiments
