#pragma once
/**
 * @file
 * Adam over one flat parameter vector (Kingma & Ba; PyTorch's bias-corrected form).
 */

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "uavnav/core/demand.h"
#include "uavnav/policy/mlp.h"

namespace uavnav::policy {

/** Adam hyperparameters (the learning rate is passed per step, for schedules). */
struct AdamConfig {
  double beta1 = 0.9;     ///< first-moment decay
  double beta2 = 0.999;   ///< second-moment decay
  double epsilon = 1e-8;  ///< added to sqrt(v_hat) in the denominator
};

/** Adam state (moments and step count) for a flat parameter vector of fixed size. */
template <typename Scalar>
class Adam {
 public:
  Adam() = default;
  /** Zero moments for `size` parameters. */
  explicit Adam(Eigen::Index size, AdamConfig config = {})
      : config_(config), m_(VectorX<Scalar>::Zero(size)), v_(VectorX<Scalar>::Zero(size)) {}

  /**
   * One Adam step: params -= lr * m_hat / (sqrt(v_hat) + eps). No allocation.
   * `grad` must have the optimiser's size.
   */
  void Step(const VectorX<Scalar>& grad, double learning_rate, VectorX<Scalar>* params) {
    StepAndTrack(grad, learning_rate, params, 0.0, nullptr);
  }

  /**
   * Step(), then (when `target` is not null) the soft update target <- tau * params +
   * (1 - tau) * target, in the same pass over memory. No allocation.
   */
  void StepAndTrack(const VectorX<Scalar>& grad, double learning_rate, VectorX<Scalar>* params,
                    double tau, VectorX<Scalar>* target) {
    UAVNAV_DEMAND(grad.size() == m_.size() && params->size() == m_.size() &&
                             (target == nullptr || target->size() == m_.size()),
                         "Adam step with a vector of the wrong size");
    ++steps_;
    const double bc1 = 1.0 - std::pow(config_.beta1, static_cast<double>(steps_));
    const double bc2 = 1.0 - std::pow(config_.beta2, static_cast<double>(steps_));
    const Scalar b1 = static_cast<Scalar>(config_.beta1);
    const Scalar b2 = static_cast<Scalar>(config_.beta2);
    const Scalar step = static_cast<Scalar>(learning_rate / bc1);
    const Scalar inv_sqrt_bc2 = static_cast<Scalar>(1.0 / std::sqrt(bc2));
    const Scalar eps = static_cast<Scalar>(config_.epsilon);
    const Scalar t = static_cast<Scalar>(tau);
    // Chunks small enough to stay in L1 between the vectorised passes.
    constexpr Eigen::Index kChunk = 1024;
    for (Eigen::Index begin = 0; begin < m_.size(); begin += kChunk) {
      const Eigen::Index n = std::min(kChunk, m_.size() - begin);
      auto g = grad.segment(begin, n).array();
      auto m = m_.segment(begin, n).array();
      auto v = v_.segment(begin, n).array();
      auto p = params->segment(begin, n).array();
      m = b1 * m + (Scalar(1) - b1) * g;
      v = b2 * v + (Scalar(1) - b2) * g.square();
      p -= step * m / (v.sqrt() * inv_sqrt_bc2 + eps);
      if (target != nullptr) {
        auto q = target->segment(begin, n).array();
        q = t * p + (Scalar(1) - t) * q;
      }
    }
  }

  /** Steps taken so far. */
  int64_t steps() const { return steps_; }
  /** First moments. */
  VectorX<Scalar>& m() { return m_; }
  /** Second moments. */
  VectorX<Scalar>& v() { return v_; }
  /** First moments (read-only). */
  const VectorX<Scalar>& m() const { return m_; }
  /** Second moments (read-only). */
  const VectorX<Scalar>& v() const { return v_; }
  /** Sets the step count (checkpoint restore). */
  void set_steps(int64_t steps) { steps_ = steps; }

 private:
  AdamConfig config_;
  VectorX<Scalar> m_;
  VectorX<Scalar> v_;
  int64_t steps_ = 0;
};

}  // namespace uavnav::policy
