// The squashed Gaussian's log-density against an independent numerical density and entropy.
#include <catch2/catch.hpp>
#include <cmath>

#include "test_helpers.h"
#include "uavnav/policy/sac_learner.h"

namespace uavnav::policy {
namespace {

double NormalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Learner for 1 action dimension whose SamplePolicy we call directly on chosen heads.
SacLearner<double> OneDimensional(int columns) {
  AgentConfig c;
  c.actor_hidden = {2};
  c.critic_hidden = {2};
  c.batch_size = columns;
  return SacLearner<double>(c, 1, 1);
}

TEST_CASE("tanh-Gaussian log-prob equals the numerically differentiated CDF", "[tanh_gaussian]") {
  const double mu = 0.3, log_std = -0.4, sigma = std::exp(log_std);
  const int n = 41;
  auto sac = OneDimensional(n);
  Eigen::MatrixXd head(2, 2 * n), noise(1, 2 * n);
  for (int j = 0; j < 2 * n; ++j) {
    head(0, j) = mu;
    head(1, j) = log_std;
    noise(0, j) = -3.0 + 6.0 * (j % n) / (n - 1);  // actions across most of (-1, 1)
  }
  sac.SamplePolicy(head, noise);
  for (int j = 0; j < n; ++j) {
    const double a = sac.action()(0, j);
    // P(A ≤ a) = Φ((atanh(a) − μ)/σ); its derivative is the density of A.
    const double h = 1e-6 * (1 - a * a);
    const double density = (NormalCdf((std::atanh(a + h) - mu) / sigma) -
                            NormalCdf((std::atanh(a - h) - mu) / sigma)) /
                           (2 * h);
    INFO("a = " << a);
    CHECK(std::exp(sac.log_prob()(j)) == Approx(density).epsilon(1e-6));
  }
}

TEST_CASE("tanh-Gaussian log-prob is stable where tanh saturates", "[tanh_gaussian]") {
  auto sac = OneDimensional(1);
  Eigen::MatrixXd head(2, 2), noise(2 == 2 ? 1 : 1, 2);
  head << 30.0, -30.0, 0.0, 0.0;
  noise << 0.0, 0.0;
  sac.SamplePolicy(head, noise);
  // log(1 - tanh²(30)) = 2 (log 2 - 30 - softplus(-60)): finite, about -58.6.
  CHECK(std::isfinite(sac.log_prob()(0)));
  CHECK(sac.log_prob()(0) ==
        Approx(-0.5 * std::log(2 * M_PI) - 2 * (std::log(2.0) - 30.0)).epsilon(1e-9));
  CHECK(sac.log_prob()(0) == Approx(sac.log_prob()(1)));
}

TEST_CASE("log σ is clamped to [-20, 2]", "[tanh_gaussian]") {
  auto sac = OneDimensional(1);
  Eigen::MatrixXd head(2, 2), noise(1, 2);
  head << 0.0, 0.0, 10.0, 2.0;  // raw log σ 10 behaves as 2
  noise << 0.5, 0.5;
  sac.SamplePolicy(head, noise);
  CHECK(sac.action()(0, 0) == sac.action()(0, 1));
  CHECK(sac.log_prob()(0) == sac.log_prob()(1));
}

TEST_CASE("Monte Carlo entropy -E[log π] matches the numerically integrated entropy",
          "[tanh_gaussian]") {
  const double mu = -0.5, log_std = 0.2, sigma = std::exp(log_std);
  // H = ∫ N(u; μ, σ) [-log N(u; μ, σ) + log(1 - tanh² u)] du, trapezoid rule on μ ± 12σ.
  const int grid = 200000;
  const double lo = mu - 12 * sigma, hi = mu + 12 * sigma, du = (hi - lo) / grid;
  double entropy = 0.0;
  for (int i = 0; i <= grid; ++i) {
    const double u = lo + i * du, z = (u - mu) / sigma;
    const double log_n = -0.5 * z * z - std::log(sigma) - 0.5 * std::log(2 * M_PI);
    const double t = std::tanh(u);
    const double w = (i == 0 || i == grid) ? 0.5 : 1.0;
    entropy += w * du * std::exp(log_n) * (-log_n + std::log1p(-t * t));
  }
  const int n = 100000;
  auto sac = OneDimensional(n);
  Eigen::MatrixXd head(2, 2 * n), noise(1, 2 * n);
  Rng rng(31);
  for (int j = 0; j < 2 * n; ++j) {
    head(0, j) = mu;
    head(1, j) = log_std;
    noise(0, j) = rng.Normal();
  }
  sac.SamplePolicy(head, noise);
  const Eigen::ArrayXd lp = sac.log_prob().transpose().array();
  const double estimate = -lp.mean();
  const double standard_error =
      std::sqrt((lp - lp.mean()).square().sum() / (lp.size() - 1) / lp.size());
  INFO("entropy " << entropy << " estimate " << estimate << " ± " << standard_error);
  CHECK(std::abs(estimate - entropy) < 4 * standard_error);
}

}  // namespace
}  // namespace uavnav::policy
