#pragma once
// Shared helpers of the policy tests: finite differences and the Pendulum task.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "uavnav/policy/agent.h"
#include "uavnav/policy/environment.h"
#include "uavnav/policy/random.h"

namespace uavnav::policy::testing {

/** Central differences of f w.r.t. every entry of `params` (restored afterwards). */
inline Eigen::VectorXd CentralDifference(Eigen::VectorXd* params, const std::function<double()>& f,
                                         double h = 1e-6) {
  Eigen::VectorXd g(params->size());
  for (Eigen::Index i = 0; i < params->size(); ++i) {
    const double saved = (*params)(i);
    (*params)(i) = saved + h;
    const double plus = f();
    (*params)(i) = saved - h;
    const double minus = f();
    (*params)(i) = saved;
    g(i) = (plus - minus) / (2 * h);
  }
  return g;
}

/** ||a - b|| / (||a|| + ||b||): the usual gradient-check relative error. */
inline double RelativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const double denom = a.norm() + b.norm();
  return denom == 0.0 ? 0.0 : (a - b).norm() / denom;
}

/**
 * Largest per-entry |a - b| / (|a| + |b|) over entries with |a| + |b| > floor · max|a|: the
 * entries that matter (much smaller ones are dominated by the differences' rounding noise,
 * about 1e-16 · |loss| / h).
 */
inline double MaxEntryRelativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                    double floor) {
  double worst = 0.0;
  floor *= a.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double denom = std::abs(a(i)) + std::abs(b(i));
    if (denom > floor) worst = std::max(worst, std::abs(a(i) - b(i)) / denom);
  }
  return worst;
}

/** A small agent config for fast tests: the algorithm, both networks' hidden sizes, the batch. */
inline AgentConfig SmallAgentConfig(const std::string& algorithm, std::vector<int> actor_hidden,
                                    std::vector<int> critic_hidden, int batch_size) {
  AgentConfig config;
  config.algorithm = algorithm;
  config.actor_hidden = std::move(actor_hidden);
  config.critic_hidden = std::move(critic_hidden);
  config.batch_size = batch_size;
  return config;
}

/** Random matrix with entries uniform in [-scale, scale] from an explicit generator. */
inline Eigen::MatrixXd RandomMatrix(int rows, int cols, Rng& rng, double scale = 1.0) {
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = rng.Uniform(-scale, scale);
  return m;
}

/**
 * Gymnasium's Pendulum-v1: g = 10, m = 1, l = 1, max torque 2, max speed 8, dt 0.05, 200 steps,
 * reward -(θ² + 0.1 θ̇² + 0.001 u²) with θ normalised to [-π, π), observation [cos θ, sin θ, θ̇].
 * The agent's action a ∈ [-1, 1] is the torque u = 2a.
 */
class Pendulum : public Environment {
 public:
  int observation_dim() const override { return 3; }
  int action_dim() const override { return 1; }
  Observation Reset(uint64_t seed) override {
    Rng rng(seed);
    theta_ = rng.Uniform(-M_PI, M_PI);
    theta_dot_ = rng.Uniform(-1.0, 1.0);
    steps_ = 0;
    return Obs();
  }
  StepResult Step(const Eigen::Ref<const Action>& action) override {
    const double u = std::clamp(2.0 * static_cast<double>(action(0)), -2.0, 2.0);
    const double th = std::remainder(theta_, 2 * M_PI);  // in [-π, π]
    const double cost = th * th + 0.1 * theta_dot_ * theta_dot_ + 0.001 * u * u;
    theta_dot_ =
        std::clamp(theta_dot_ + (3 * 10.0 / 2 * std::sin(theta_) + 3.0 * u) * 0.05, -8.0, 8.0);
    theta_ += theta_dot_ * 0.05;
    ++steps_;
    StepResult r;
    r.observation = Obs();
    r.reward = -cost;
    r.truncated = steps_ >= 200;
    return r;
  }

 private:
  Observation Obs() const {
    Observation o(3);
    o << static_cast<float>(std::cos(theta_)), static_cast<float>(std::sin(theta_)),
        static_cast<float>(theta_dot_);
    return o;
  }
  double theta_ = 0, theta_dot_ = 0;
  int steps_ = 0;
};

}  // namespace uavnav::policy::testing
