#pragma once
/**
 * @file
 * TD3 (Fujimoto et al. 2018) and DDPG (Lillicrap et al. 2016) mathematics, templated on the
 * scalar type. DDPG is the special case with one critic, policy delay 1 and no target noise.
 *
 * On actor steps each critic runs once over [(s, a_replay) | (s, π(s))] (2B columns): the first
 * half gives the critic loss, the second the actor loss -mean Q_1(s, π(s)); as in SacLearner the
 * actor therefore sees the critics before this step's critic update.
 */

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

#include "uavnav/policy/adam.h"
#include "uavnav/policy/agent.h"
#include "uavnav/policy/mlp.h"
#include "uavnav/policy/random.h"
#include "uavnav/policy/replay_buffer.h"

namespace uavnav::policy {

/** Loss values of one TD3/DDPG gradient computation. */
struct Td3Losses {
  double critic = 0.0;  ///< mean squared TD error, summed over the critics
  double actor = 0.0;   ///< -mean Q_1(s, π(s)) (0 when the actor is not updated)
};

/** Networks, optimisers and buffers of TD3 (num_critics 2) or DDPG (num_critics 1). */
template <typename Scalar>
class Td3Learner {
 public:
  /**
   * Sizes from `config`; `num_critics` 2 for TD3, 1 for DDPG. `smoothing` enables TD3's target
   * policy smoothing noise.
   */
  Td3Learner(const AgentConfig& config, int observation_dim, int action_dim, int num_critics,
             bool smoothing)
      : config_(config),
        obs_dim_(observation_dim),
        act_dim_(action_dim),
        batch_(config.batch_size),
        smoothing_(smoothing),
        actor(observation_dim, config.actor_hidden, action_dim),
        actor_target(actor),
        actor_grad(VectorX<Scalar>::Zero(actor.num_parameters())),
        actor_opt(actor.num_parameters()),
        actor_ws_(actor, batch_),
        actor_target_ws_(actor, batch_),
        act_ws_(actor, 1),
        noise_(MatrixX<Scalar>::Zero(action_dim, batch_)),
        next_action_(MatrixX<Scalar>::Zero(action_dim, batch_)),
        target_value_(RowVectorX<Scalar>::Zero(batch_)) {
    for (int j = 0; j < num_critics; ++j) {
      critic.emplace_back(observation_dim + action_dim, config.critic_hidden, 1);
      critic_grad.push_back(VectorX<Scalar>::Zero(critic.back().num_parameters()));
      critic_opt.emplace_back(critic.back().num_parameters());
      critic_ws_.emplace_back(critic.back(), 2 * batch_);
      target_ws_.emplace_back(critic.back(), batch_);
    }
    target = critic;
  }

  /** Initialises actor and critics from `rng` and copies them into the targets. */
  void Initialize(Rng& rng) {
    actor.Initialize(rng);
    for (auto& c : critic) c.Initialize(rng);
    actor_target = actor;
    target = critic;
  }

  /** Draws the target smoothing noise ε ~ N(0, I) [A x B] for the next ComputeGradients. */
  void DrawNoise(Rng& rng) {
    if (!smoothing_) return;
    rng.FillNormal(noise_.data(), static_cast<size_t>(noise_.size()));
  }
  /** The smoothing noise (standard normal, scaled by config.target_noise inside). */
  MatrixX<Scalar>& noise() { return noise_; }

  /**
   * Losses on `batch` and their gradients into critic_grad (always) and actor_grad (when
   * `with_actor`). Changes no parameter.
   */
  Td3Losses ComputeGradients(const TransitionBatch<Scalar>& batch, bool with_actor) {
    UAVNAV_DEMAND(batch.size() == batch_, "batch of the wrong size");
    const int B = batch_, O = obs_dim_, A = act_dim_;
    const Scalar inv_b = Scalar(1) / static_cast<Scalar>(B);
    const int nc = static_cast<int>(critic.size());

    // Target action a' = clip(π̂(s') + clip(σ ε, ±c), ±1) (TD3), π̂(s') (DDPG).
    actor_target_ws_.input() = batch.next_observation;
    actor_target.Forward(actor_target_ws_);
    next_action_ = actor_target_ws_.output().array().tanh().matrix();
    if (smoothing_) {
      const Scalar sigma = static_cast<Scalar>(config_.target_noise);
      const Scalar clip = static_cast<Scalar>(config_.target_noise_clip);
      next_action_ = (next_action_.array() + (sigma * noise_.array()).max(-clip).min(clip))
                         .max(Scalar(-1))
                         .min(Scalar(1))
                         .matrix();
    }
    // y = r + γ (1 - terminated) min_j Q̂_j(s', a').
    for (int j = 0; j < nc; ++j) {
      target_ws_[j].input().topRows(O) = batch.next_observation;
      target_ws_[j].input().bottomRows(A) = next_action_;
      target[j].Forward(target_ws_[j]);
    }
    target_value_ = target_ws_[0].output();
    for (int j = 1; j < nc; ++j) target_value_ = target_value_.cwiseMin(target_ws_[j].output());
    const Scalar gamma = static_cast<Scalar>(config_.gamma);
    target_value_ = batch.reward.array() +
                    gamma * (Scalar(1) - batch.terminated.array()) * target_value_.array();

    if (with_actor) {
      actor_ws_.input() = batch.observation;
      actor.Forward(actor_ws_);
    }
    for (int j = 0; j < nc; ++j) {
      auto& in = critic_ws_[j].input();
      in.topLeftCorner(O, B) = batch.observation;
      in.bottomLeftCorner(A, B) = batch.action;
      // Only Q_1 is needed at (s, π(s)).
      const int n = (with_actor && j == 0) ? 2 * B : B;
      if (n == 2 * B) {
        in.topRightCorner(O, B) = batch.observation;
        in.bottomRightCorner(A, B) = actor_ws_.output().array().tanh().matrix();
      }
      critic[j].Forward(critic_ws_[j], n);
    }

    Td3Losses losses;
    for (int j = 0; j < nc; ++j) {
      const auto q = critic_ws_[j].output().row(0).leftCols(B);
      losses.critic += static_cast<double>((q - target_value_).squaredNorm() * inv_b);
      critic_ws_[j].output_grad().row(0).leftCols(B) = Scalar(2) * inv_b * (q - target_value_);
    }
    if (with_actor) {
      losses.actor = -static_cast<double>(critic_ws_[0].output().row(0).rightCols(B).sum() * inv_b);
      critic_ws_[0].output_grad().row(0).rightCols(B).setConstant(-inv_b);
    }
    for (int j = 0; j < nc; ++j) {
      const ColumnRange input_cols = (with_actor && j == 0) ? ColumnRange{B, B} : ColumnRange{};
      critic[j].Backward(critic_ws_[j], &critic_grad[j], {0, B}, input_cols);
    }
    if (with_actor) {
      // a = tanh(z): dL/dz = dL/da (1 - a²).
      const auto act = critic_ws_[0].input().bottomRightCorner(A, B).array();
      actor_ws_.output_grad().array() =
          critic_ws_[0].input_grad().bottomRightCorner(A, B).array() * (Scalar(1) - act.square());
      actor.Backward(actor_ws_, &actor_grad, {0, B});
    }
    return losses;
  }

  /** Critic Adam steps; with `with_actor` also the actor step and the soft target updates. */
  void ApplyGradients(double lr_scale, bool with_actor) {
    for (size_t j = 0; j < critic.size(); ++j) {
      critic_opt[j].StepAndTrack(critic_grad[j], config_.critic_lr * lr_scale, &critic[j].parameters(),
                                 config_.tau, with_actor ? &target[j].parameters() : nullptr);
    }
    if (!with_actor) return;
    actor_opt.StepAndTrack(actor_grad, config_.actor_lr * lr_scale, &actor.parameters(), config_.tau,
                           &actor_target.parameters());
  }

  /** Deterministic action tanh(π(s)) for one observation. */
  void Act(const Eigen::Ref<const VectorX<Scalar>>& observation, Eigen::Ref<VectorX<Scalar>> out) {
    act_ws_.input().col(0) = observation;
    actor.Forward(act_ws_);
    out = act_ws_.output().col(0).array().tanh().matrix();
  }

  /** Targets y of the last ComputeGradients [1 x B]. */
  const RowVectorX<Scalar>& target_value() const { return target_value_; }

 private:
  AgentConfig config_;
  int obs_dim_;
  int act_dim_;
  int batch_;
  bool smoothing_;

 public:
  Mlp<Scalar> actor;                         ///< μ: s -> pre-tanh action
  Mlp<Scalar> actor_target;                  ///< μ̂
  std::vector<Mlp<Scalar>> critic;           ///< Q_j: [s; a] -> Q
  std::vector<Mlp<Scalar>> target;           ///< Q̂_j
  VectorX<Scalar> actor_grad;                ///< dL_μ/dφ
  std::vector<VectorX<Scalar>> critic_grad;  ///< dL_Q/dθ_j
  Adam<Scalar> actor_opt;                    ///< actor optimiser
  std::vector<Adam<Scalar>> critic_opt;      ///< critic optimisers

 private:
  MlpWorkspace<Scalar> actor_ws_;
  MlpWorkspace<Scalar> actor_target_ws_;
  MlpWorkspace<Scalar> act_ws_;
  std::vector<MlpWorkspace<Scalar>> critic_ws_;
  std::vector<MlpWorkspace<Scalar>> target_ws_;
  MatrixX<Scalar> noise_;
  MatrixX<Scalar> next_action_;
  RowVectorX<Scalar> target_value_;
};

}  // namespace uavnav::policy
