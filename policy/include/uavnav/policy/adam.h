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
    const StepCoefficients c = BeginStep(learning_rate, tau);
    StepRange(c, grad, nullptr, params, target, 0, m_.size());
  }

  /** The scalars of one step, shared by the StepRange() calls that make it up. */
  struct StepCoefficients {
    Scalar b1;            ///< β1
    Scalar b2;            ///< β2
    Scalar step;          ///< the learning rate over the first moment's bias correction
    Scalar inv_sqrt_bc2;  ///< 1 / √(the second moment's bias correction)
    Scalar eps;           ///< ε
    Scalar tau;           ///< the target's Polyak factor
  };

  /**
   * Counts one step and returns its coefficients; the step itself is then one StepRange() per
   * part of the vector (the parts may run on different threads). StepAndTrack() is
   * BeginStep() plus StepRange() over everything.
   */
  StepCoefficients BeginStep(double learning_rate, double tau) {
    ++steps_;
    const double bc1 = 1.0 - std::pow(config_.beta1, static_cast<double>(steps_));
    const double bc2 = 1.0 - std::pow(config_.beta2, static_cast<double>(steps_));
    return {static_cast<Scalar>(config_.beta1), static_cast<Scalar>(config_.beta2),
            static_cast<Scalar>(learning_rate / bc1), static_cast<Scalar>(1.0 / std::sqrt(bc2)),
            static_cast<Scalar>(config_.epsilon), static_cast<Scalar>(tau)};
  }

  /**
   * The step of BeginStep() on entries [begin, begin + count), with the gradient `grad` (plus
   * `grad2` when not null: the sum of two partial gradients, formed in the same pass). Chunks
   * of kChunk entries from `begin`: with `begin` a multiple of the SIMD width, every entry gets
   * the arithmetic it gets in a whole-vector step. No allocation.
   */
  void StepRange(const StepCoefficients& c, const VectorX<Scalar>& grad,
                 const VectorX<Scalar>* grad2, VectorX<Scalar>* params, VectorX<Scalar>* target,
                 Eigen::Index begin, Eigen::Index count) {
    UAVNAV_DEMAND(grad.size() == m_.size() && params->size() == m_.size() &&
                      (grad2 == nullptr || grad2->size() == m_.size()) &&
                      (target == nullptr || target->size() == m_.size()),
                  "Adam step with a vector of the wrong size");
    UAVNAV_DEMAND(begin >= 0 && count >= 0 && begin + count <= m_.size(), "Adam step range");
    const Eigen::Index end = begin + count;
    for (Eigen::Index first = begin; first < end; first += kChunk) {
      const Eigen::Index n = std::min(kChunk, end - first);
      if (grad2 == nullptr) {
        Chunk(c, grad.segment(first, n).array(), first, n, params, target);
      } else {
        Chunk(c, grad.segment(first, n).array() + grad2->segment(first, n).array(), first, n,
              params, target);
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
  // Chunks small enough to stay in L1 between the vectorised passes.
  static constexpr Eigen::Index kChunk = 1024;

  template <typename Gradient>
  void Chunk(const StepCoefficients& c, const Gradient& g, Eigen::Index first, Eigen::Index n,
             VectorX<Scalar>* params, VectorX<Scalar>* target) {
    auto m = m_.segment(first, n).array();
    auto v = v_.segment(first, n).array();
    auto p = params->segment(first, n).array();
    m = c.b1 * m + (Scalar(1) - c.b1) * g;
    v = c.b2 * v + (Scalar(1) - c.b2) * g.square();
    p -= c.step * m / (v.sqrt() * c.inv_sqrt_bc2 + c.eps);
    if (target != nullptr) {
      auto q = target->segment(first, n).array();
      q = c.tau * p + (Scalar(1) - c.tau) * q;
    }
  }

  AdamConfig config_;
  VectorX<Scalar> m_;
  VectorX<Scalar> v_;
  int64_t steps_ = 0;
};

}  // namespace uavnav::policy
