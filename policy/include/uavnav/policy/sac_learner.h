#pragma once
/**
 * @file
 * The SAC mathematics (paper §2.2, Eqs. 1-7), templated on the scalar type.
 *
 * SacAgent runs it in float; tests run it in double against finite differences. One update
 * computes every gradient from one set of parameters, then applies them:
 *  - the actor runs once over [s | s'] (2B columns): a ~ π(s) for the actor loss, a' ~ π(s')
 *    for the target;
 *  - each critic runs once over [(s, a_replay) | (s, a ~ π(s))] (2B columns): the first half
 *    gives the critic loss (Eq. 4), the second half the actor loss (Eq. 6).
 * Fusing the passes doubles the GEMM width (faster kernels) and means the actor loss sees the
 * critics before this step's critic update rather than after it (a common SAC variant; the
 * PyTorch reference steps the critics first). Gradients are exact for the losses as defined here.
 */

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "uavnav/policy/adam.h"
#include "uavnav/policy/agent.h"
#include "uavnav/policy/mlp.h"
#include "uavnav/policy/pair_runner.h"
#include "uavnav/policy/random.h"
#include "uavnav/policy/replay_buffer.h"

namespace uavnav::policy {

/** Loss values of one SAC gradient computation. */
struct SacLosses {
  double critic = 0.0;         ///< Eq. (4) summed over both critics
  double actor = 0.0;          ///< Eq. (6)
  double alpha = 0.0;          ///< Eq. (7), in the log α parameterisation
  double mean_log_prob = 0.0;  ///< mean log π(a|s) over the batch (−entropy estimate)
};

/**
 * log(1 - tanh(u)^2), computed stably as 2 (log 2 - u - softplus(-2u)); its derivative is
 * -2 tanh(u).
 */
template <typename Derived>
auto LogOneMinusTanhSquared(const Eigen::ArrayBase<Derived>& u) {
  using Scalar = typename Derived::Scalar;
  const auto x = Scalar(-2) * u;
  return Scalar(2) * (Scalar(std::log(2.0)) - u - (x.max(Scalar(0)) + (-x.abs()).exp().log1p()));
}

/**
 * Networks, optimisers and buffers of SAC for fixed dimensions and batch size.
 * All buffers are allocated by the constructor; an update allocates nothing.
 */
template <typename Scalar>
class SacLearner {
 public:
  /** Sizes from `config` (batch_size, hidden sizes), for the given dimensions. */
  SacLearner(const AgentConfig& config, int observation_dim, int action_dim)
      : config_(config),
        obs_dim_(observation_dim),
        act_dim_(action_dim),
        batch_(config.batch_size),
        actor(observation_dim, config.actor_hidden, 2 * action_dim),
        critic{Mlp<Scalar>(observation_dim + action_dim, config.critic_hidden, 1),
               Mlp<Scalar>(observation_dim + action_dim, config.critic_hidden, 1)},
        target(critic),
        log_alpha(
            VectorX<Scalar>::Constant(1, static_cast<Scalar>(std::log(config.initial_alpha)))),
        actor_grad(VectorX<Scalar>::Zero(actor.num_parameters())),
        critic_grad{VectorX<Scalar>::Zero(critic[0].num_parameters()),
                    VectorX<Scalar>::Zero(critic[1].num_parameters())},
        log_alpha_grad(VectorX<Scalar>::Zero(1)),
        actor_opt(actor.num_parameters()),
        critic_opt{Adam<Scalar>(critic[0].num_parameters()),
                   Adam<Scalar>(critic[1].num_parameters())},
        alpha_opt(1),
        actor_ws_(actor, 2 * batch_),
        act_ws_(actor, 1),
        critic_ws_{MlpWorkspace<Scalar>(critic[0], 2 * batch_),
                   MlpWorkspace<Scalar>(critic[1], 2 * batch_)},
        target_ws_{MlpWorkspace<Scalar>(target[0], batch_),
                   MlpWorkspace<Scalar>(target[1], batch_)},
        noise_(MatrixX<Scalar>::Zero(action_dim, 2 * batch_)),
        log_std_(MatrixX<Scalar>::Zero(action_dim, 2 * batch_)),
        std_(MatrixX<Scalar>::Zero(action_dim, 2 * batch_)),
        pre_tanh_(MatrixX<Scalar>::Zero(action_dim, 2 * batch_)),
        action_(MatrixX<Scalar>::Zero(action_dim, 2 * batch_)),
        log_prob_(RowVectorX<Scalar>::Zero(2 * batch_)),
        target_value_(RowVectorX<Scalar>::Zero(batch_)),
        action_grad_(MatrixX<Scalar>::Zero(action_dim, batch_)),
        scratch_{MatrixX<Scalar>::Zero(critic_ws_[0].max_layer_size(), batch_),
                 MatrixX<Scalar>::Zero(critic_ws_[1].max_layer_size(), batch_)},
        critics_(std::make_unique<PairRunner>()) {
    for (auto& order : min_order_) order.reserve(batch_);
    for (auto& permutation : permutation_) permutation.reserve(batch_);
  }

  /**
   * Runs the two critics' forward, backward and Adam work on two threads (true) or on the
   * calling thread (false, the default). The results are bit-identical either way.
   */
  void SetParallelCritics(bool parallel) { critics_->SetParallel(parallel); }

  /** Initialises actor and critics from `rng`, copies critics into targets, sets α. */
  void Initialize(Rng& rng) {
    actor.Initialize(rng);
    for (auto& c : critic) c.Initialize(rng);
    target = critic;
    log_alpha(0) = static_cast<Scalar>(std::log(config_.initial_alpha));
  }

  /** Draws the reparameterisation noise ε ~ N(0, I) for the next ComputeGradients. */
  void DrawNoise(Rng& rng) { rng.FillNormal(noise_.data(), static_cast<size_t>(noise_.size())); }
  /** The noise [A x 2B]: columns [0, B) for π(s), [B, 2B) for π(s'). */
  MatrixX<Scalar>& noise() { return noise_; }

  /** Current temperature α = exp(log α). */
  Scalar alpha() const { return std::exp(log_alpha(0)); }

  /**
   * Losses (Eqs. 4, 6, 7) on `batch` with the current noise(), and their gradients into
   * actor_grad, critic_grad[0..1] and log_alpha_grad. Changes no parameter.
   */
  SacLosses ComputeGradients(const TransitionBatch<Scalar>& batch) {
    UAVNAV_DEMAND(batch.size() == batch_, "batch of the wrong size");
    const int B = batch_, O = obs_dim_, A = act_dim_;
    const Scalar a = alpha();
    const Scalar inv_b = Scalar(1) / static_cast<Scalar>(B);

    // Policy over [s | s']: tanh-squashed Gaussian with the reparameterisation trick.
    actor_ws_.input().leftCols(B) = batch.observation;
    actor_ws_.input().rightCols(B) = batch.next_observation;
    actor.Forward(actor_ws_);
    SamplePolicy(actor_ws_.output(), noise_);

    // Eq. (5): y = r + γ (1 - terminated) (min_j Q̂_j(s', a') - α log π(a'|s')).
    // Each critic j (with its target) is one task; the two may run on two threads.
    auto target_forward = [&](int j) {
      target_ws_[j].input().topRows(O) = batch.next_observation;
      target_ws_[j].input().bottomRows(A) = action_.rightCols(B);
      target[j].Forward(target_ws_[j]);
    };
    critics_->Run(target_forward);
    const Scalar gamma = static_cast<Scalar>(config_.gamma);
    target_value_ = batch.reward.array() +
                    gamma * (Scalar(1) - batch.terminated.array()) *
                        (target_ws_[0].output().array().min(target_ws_[1].output().array()) -
                         a * log_prob_.rightCols(B).array());

    // Critics over [(s, a_replay) | (s, a ~ π(s))].
    auto critic_forward = [&](int j) {
      auto& in = critic_ws_[j].input();
      in.topLeftCorner(O, B) = batch.observation;
      in.bottomLeftCorner(A, B) = batch.action;
      in.topRightCorner(O, B) = batch.observation;
      in.bottomRightCorner(A, B) = action_.leftCols(B);
      critic[j].Forward(critic_ws_[j]);
    };
    critics_->Run(critic_forward);
    const auto q1 = critic_ws_[0].output().row(0);
    const auto q2 = critic_ws_[1].output().row(0);

    SacLosses losses;
    // Eq. (4) for each critic; dL/dQ_j = 2 (Q_j - y) / B.
    for (int j = 0; j < 2; ++j) {
      const auto q = critic_ws_[j].output().row(0).leftCols(B);
      losses.critic += static_cast<double>((q - target_value_).squaredNorm() * inv_b);
      critic_ws_[j].output_grad().row(0).leftCols(B) = Scalar(2) * inv_b * (q - target_value_);
    }
    // Eq. (6): mean(α log π(a|s) - min_j Q_j(s, a)); the gradient flows through the smaller Q.
    const auto log_prob = log_prob_.leftCols(B);
    double min_q_sum = 0.0;
    for (auto& order : min_order_) order.clear();
    for (int b = 0; b < B; ++b) {
      const bool first = q1(B + b) <= q2(B + b);
      min_q_sum += static_cast<double>(first ? q1(B + b) : q2(B + b));
      min_order_[first ? 0 : 1].push_back(b);
    }
    losses.actor = static_cast<double>(a * log_prob.sum() * inv_b) - min_q_sum / B;
    losses.mean_log_prob = static_cast<double>(log_prob.sum() * inv_b);

    // Critic parameter gradients from the first half; action gradients from the second half,
    // where each critic back-propagates only the samples in which it is the minimum (its other
    // columns have zero gradient): they are moved to the front first, saving a quarter of the
    // critics' backward work.
    // (Each critic writes only the action_grad_ columns where it is the minimum.)
    auto critic_backward = [&](int j) {
      const std::vector<int>& mine = min_order_[j];
      const int n = static_cast<int>(mine.size());
      std::vector<int>& permutation = permutation_[j];
      permutation.assign(mine.begin(), mine.end());
      permutation.insert(permutation.end(), min_order_[1 - j].begin(), min_order_[1 - j].end());
      critic_ws_[j].PermuteColumns(B, permutation, &scratch_[j]);
      critic_ws_[j].output_grad().row(0).segment(B, n).setConstant(-inv_b);
      critic[j].Backward(critic_ws_[j], &critic_grad[j], {0, B}, {B, n});
      for (int k = 0; k < n; ++k) {
        action_grad_.col(mine[k]) = critic_ws_[j].input_grad().col(B + k).tail(A);
      }
    };
    critics_->Run(critic_backward);
    // Through the tanh-Gaussian: u = μ + σ ε, a = tanh(u), log π = Σ[-ε²/2 - log σ - log√(2π)
    // - log(1 - tanh²u)]; d log π/du = 2 tanh(u), d log π/d log σ (explicit) = -1.
    auto head_grad = actor_ws_.output_grad().leftCols(B);
    const auto act = action_.leftCols(B).array();
    const auto loss_grad_action = action_grad_.array();
    const Scalar g_logp = a * inv_b;
    head_grad.topRows(A).array() =
        loss_grad_action * (Scalar(1) - act.square()) + g_logp * Scalar(2) * act;
    // dL/dlogσ = dL/du · σ ε - g_logp, zero where log σ was clamped.
    const auto raw_log_std = actor_ws_.output().bottomLeftCorner(A, B).array();
    const Scalar lo = static_cast<Scalar>(config_.log_std_min);
    const Scalar hi = static_cast<Scalar>(config_.log_std_max);
    head_grad.bottomRows(A).array() =
        (raw_log_std >= lo && raw_log_std <= hi)
            .select(head_grad.topRows(A).array() * std_.leftCols(B).array() *
                            noise_.leftCols(B).array() -
                        g_logp,
                    Scalar(0));
    actor.Backward(actor_ws_, &actor_grad, {0, B});

    // Eq. (7) in the log α parameterisation: L = -log α · mean(log π + Ĥ).
    const double target_entropy = config_.target_entropy_per_dim * act_dim_;
    const double mean_term = losses.mean_log_prob + target_entropy;
    losses.alpha = -static_cast<double>(log_alpha(0)) * mean_term;
    log_alpha_grad(0) = static_cast<Scalar>(-mean_term);
    return losses;
  }

  /** Adam steps with lr0 · lr_scale, then the soft target update (τ). */
  void ApplyGradients(double lr_scale) {
    auto critic_step = [&](int j) {
      critic_opt[j].StepAndTrack(critic_grad[j], config_.critic_lr * lr_scale, &critic[j].parameters(),
                                 config_.tau, &target[j].parameters());
    };
    critics_->Run(critic_step);
    actor_opt.Step(actor_grad, config_.actor_lr * lr_scale, &actor.parameters());
    if (config_.auto_alpha) alpha_opt.Step(log_alpha_grad, config_.alpha_lr * lr_scale, &log_alpha);
  }

  /** Action for one observation: tanh(μ) when deterministic, else a tanh-Gaussian sample. */
  void Act(const Eigen::Ref<const VectorX<Scalar>>& observation, bool deterministic, Rng& rng,
           Eigen::Ref<VectorX<Scalar>> out) {
    act_ws_.input().col(0) = observation;
    actor.Forward(act_ws_);
    const auto head = act_ws_.output().col(0);
    for (int i = 0; i < act_dim_; ++i) {
      Scalar u = head(i);
      if (!deterministic) {
        const Scalar log_std =
            std::clamp(head(act_dim_ + i), static_cast<Scalar>(config_.log_std_min),
                       static_cast<Scalar>(config_.log_std_max));
        u += std::exp(log_std) * static_cast<Scalar>(rng.Normal());
      }
      out(i) = std::tanh(u);
    }
  }

  /**
   * Squashed-Gaussian sample and log-density of every column of `head` ([μ; raw log σ]) with
   * noise ε; results in action(), log_prob(), pre_tanh().
   */
  void SamplePolicy(const MatrixX<Scalar>& head, const MatrixX<Scalar>& noise) {
    const int A = act_dim_;
    const Scalar half_log_2pi = static_cast<Scalar>(0.91893853320467274178);
    log_std_ = head.bottomRows(A)
                   .cwiseMax(static_cast<Scalar>(config_.log_std_min))
                   .cwiseMin(static_cast<Scalar>(config_.log_std_max));
    std_ = log_std_.array().exp().matrix();
    pre_tanh_ = head.topRows(A) + std_.cwiseProduct(noise);
    action_ = pre_tanh_.array().tanh().matrix();
    log_prob_ = (Scalar(-0.5) * noise.array().square() - log_std_.array() - half_log_2pi -
                 LogOneMinusTanhSquared(pre_tanh_.array()))
                    .colwise()
                    .sum();
  }
  /** Squashed actions of the last SamplePolicy [A x 2B]. */
  const MatrixX<Scalar>& action() const { return action_; }
  /** log π of the last SamplePolicy [1 x 2B]. */
  const RowVectorX<Scalar>& log_prob() const { return log_prob_; }
  /** Targets y of the last ComputeGradients [1 x B]. */
  const RowVectorX<Scalar>& target_value() const { return target_value_; }
  /** Configuration. */
  const AgentConfig& config() const { return config_; }

 private:
  AgentConfig config_;
  int obs_dim_;
  int act_dim_;
  int batch_;

 public:
  Mlp<Scalar> actor;                           ///< π: s -> [μ; log σ]
  std::array<Mlp<Scalar>, 2> critic;           ///< Q_1, Q_2: [s; a] -> Q
  std::array<Mlp<Scalar>, 2> target;           ///< Q̂_1, Q̂_2
  VectorX<Scalar> log_alpha;                   ///< log α (size 1)
  VectorX<Scalar> actor_grad;                  ///< dL_π/dφ
  std::array<VectorX<Scalar>, 2> critic_grad;  ///< dL_Q/dθ_j
  VectorX<Scalar> log_alpha_grad;              ///< dL_α/dlog α (size 1)
  Adam<Scalar> actor_opt;                      ///< actor optimiser
  std::array<Adam<Scalar>, 2> critic_opt;      ///< critic optimisers
  Adam<Scalar> alpha_opt;                      ///< temperature optimiser

 private:
  MlpWorkspace<Scalar> actor_ws_;
  MlpWorkspace<Scalar> act_ws_;
  std::array<MlpWorkspace<Scalar>, 2> critic_ws_;
  std::array<MlpWorkspace<Scalar>, 2> target_ws_;
  MatrixX<Scalar> noise_;
  MatrixX<Scalar> log_std_;
  MatrixX<Scalar> std_;
  MatrixX<Scalar> pre_tanh_;
  MatrixX<Scalar> action_;
  RowVectorX<Scalar> log_prob_;
  RowVectorX<Scalar> target_value_;
  MatrixX<Scalar> action_grad_;
  std::array<MatrixX<Scalar>, 2> scratch_;
  std::array<std::vector<int>, 2> min_order_;
  std::array<std::vector<int>, 2> permutation_;
  std::unique_ptr<PairRunner> critics_;
};

}  // namespace uavnav::policy
