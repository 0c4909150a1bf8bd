#pragma once
/**
 * @file
 * Statistics across training seeds (Agarwal et al. 2021, "Deep RL at the edge of the
 * statistical precipice"): percentile-bootstrap confidence intervals and the interquartile mean.
 */

#include <cstdint>
#include <vector>

namespace uavnav::experiments {

/** Seed of the bootstrap's generator: the intervals of a summary are repeatable. */
inline constexpr uint64_t kBootstrapSeed = 0xb0075712a9ULL;
/** Bootstrap resamples per interval. */
inline constexpr int kBootstrapResamples = 10000;

/** A closed interval [low, high]. */
struct Interval {
  /** Lower end. */
  double low = 0.0;
  /** Upper end (>= low). */
  double high = 0.0;
};

/**
 * Percentile bootstrap interval of the mean of `values` (one per seed): `resamples` times, draw
 * values.size() values with replacement (policy::Rng seeded `seed`) and take their mean; the
 * interval runs from the (1 − confidence)/2 to the (1 + confidence)/2 quantile of those means,
 * each interpolated linearly between order statistics at q · (resamples − 1) (NumPy's default).
 * @throws std::invalid_argument for no values, resamples < 1 or confidence outside (0, 1).
 */
Interval BootstrapMeanInterval(const std::vector<double>& values, double confidence = 0.95,
                               int resamples = kBootstrapResamples, uint64_t seed = kBootstrapSeed);

/**
 * Interquartile mean: the mean of `values` without the floor(n / 4) smallest and the floor(n / 4)
 * largest (scipy.stats.trim_mean(values, 0.25), as rliable computes the IQM).
 * @throws std::invalid_argument for no values.
 */
double InterquartileMean(std::vector<double> values);

}  // namespace uavnav::experiments
