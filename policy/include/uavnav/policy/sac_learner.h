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
 *
 * With two threads (SetThreads(2)) each critic, with its target and its Adam step, runs on one
 * thread (its parameters and buffers stay in that core's caches), and the actor's work is cut
 * into the batch's two halves, one a thread, whose parameter gradients are summed in the
 * actor's Adam pass (split by parameter range). The losses and gradients are the same functions
 * of the same batch and noise as with one thread, but the actor's sums over the batch are
 * grouped differently, so the floats differ in the last bits from the one-thread update (which
 * is unchanged). The critics' own arithmetic is the one-thread one.
 */

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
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
 * All buffers are allocated by the constructor (and SetThreads); an update allocates nothing.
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
        act_ws_(actor, 1),
        noise_(MatrixX<Scalar>::Zero(action_dim, 2 * batch_)),
        critics_(*this),
        runner_(std::make_unique<PairRunner>()) {
    shards_.emplace_back(*this, 0, batch_);
  }

  /**
   * 1 (the default): the update runs on the calling thread. 2: a helper thread is started; each
   * critic's work runs on one of the two threads and the actor's on both (half the batch each),
   * see the file comment. Deterministic, but not bit-identical to one thread. Needs a batch of
   * at least 2. Allocates the buffers of the halves.
   * @throws std::invalid_argument for other thread counts or a batch of 1 with 2 threads.
   */
  void SetThreads(int threads) {
    if (threads != 1 && threads != 2)
      throw std::invalid_argument("SacLearner::SetThreads: must be 1 or 2, got " +
                                  std::to_string(threads));
    if (threads == 2 && batch_ < 2)
      throw std::invalid_argument("SacLearner::SetThreads: 2 threads need a batch of >= 2");
    if (threads == threads_) return;
    threads_ = threads;
    shards_.clear();
    if (threads == 1) {
      shards_.emplace_back(*this, 0, batch_);
    } else {
      // Halves that start on a multiple of 16 columns (aligned SIMD loads) where possible.
      const int half = batch_ >= 32 ? (batch_ / 2) & ~15 : batch_ / 2;
      shards_.emplace_back(*this, 0, half);
      shards_.emplace_back(*this, half, batch_ - half);
      partial_actor_grad_ = VectorX<Scalar>::Zero(actor.num_parameters());
      uniforms_.assign(static_cast<size_t>(noise_.size() + 1), 0.0);
    }
    runner_->SetParallel(threads == 2);
  }
  /** Threads an update uses (SetThreads). */
  int threads() const { return threads_; }

  /** Initialises actor and critics from `rng`, copies critics into targets, sets α. */
  void Initialize(Rng& rng) {
    actor.Initialize(rng);
    for (auto& c : critic) c.Initialize(rng);
    target = critic;
    log_alpha(0) = static_cast<Scalar>(std::log(config_.initial_alpha));
  }

  /**
   * Draws the reparameterisation noise ε ~ N(0, I) for the next update: the same draws from
   * `rng` with any thread count. With two threads the uniforms are drawn here and turned into
   * normals (the same values) by the threads that use them.
   */
  void DrawNoise(Rng& rng) {
    if (threads_ == 1) {
      rng.FillNormal(noise_.data(), static_cast<size_t>(noise_.size()));
      return;
    }
    // Rng::FillNormal's draws: two uniforms per pair of normals, radius first.
    const size_t pairs = (static_cast<size_t>(noise_.size()) + 1) / 2;
    for (size_t i = 0; i < 2 * pairs; ++i) uniforms_[i] = rng.Uniform();
  }
  /** The noise [A x 2B] of a one-thread update: columns [0, B) for π(s), [B, 2B) for π(s'). */
  MatrixX<Scalar>& noise() { return noise_; }

  /** Current temperature α = exp(log α). */
  Scalar alpha() const { return std::exp(log_alpha(0)); }

  /**
   * Losses (Eqs. 4, 6, 7) on `batch` with the noise of the last DrawNoise(), and their
   * gradients into actor_grad, critic_grad[0..1] and log_alpha_grad. Changes no parameter.
   */
  SacLosses ComputeGradients(const TransitionBatch<Scalar>& batch) {
    return ComputeGradients(batch, [](int, int) {});
  }
  /**
   * ComputeGradients(batch), calling `gather(begin, count)` first for the batch columns each
   * thread's share of the actor reads (all of them with one thread, a half each with two, on
   * that thread): e.g. to copy them into `batch`, which the caller owns. The critics read all
   * columns after that.
   */
  template <typename Gather>
  SacLosses ComputeGradients(const TransitionBatch<Scalar>& batch, Gather&& gather);

  /** Adam steps with lr0 · lr_scale, then the soft target update (τ). */
  void ApplyGradients(double lr_scale);

  /**
   * One whole update: ComputeGradients(batch, gather), then `accept(losses)`, which may throw to
   * stop the update before any parameter changes (a divergence check), then ApplyGradients.
   * The same numbers as those calls; with two threads it runs the critics' Adam steps with
   * their backward passes and adds the actor's two partial gradients inside its Adam pass.
   */
  template <typename Gather, typename Accept>
  SacLosses Update(const TransitionBatch<Scalar>& batch, Gather&& gather, double lr_scale,
                   Accept&& accept);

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
   * noise ε; results in action(), log_prob() (the buffers of a one-thread update).
   */
  void SamplePolicy(const MatrixX<Scalar>& head, const MatrixX<Scalar>& noise) {
    SampleInto(head, noise, shards_.front());
  }
  /** Squashed actions of the last SamplePolicy [A x 2B] (one-thread update). */
  const MatrixX<Scalar>& action() const { return shards_.front().action; }
  /** log π of the last SamplePolicy [1 x 2B] (one-thread update). */
  const RowVectorX<Scalar>& log_prob() const { return shards_.front().log_prob; }
  /** Targets y of the last ComputeGradients [1 x B]. */
  const RowVectorX<Scalar>& target_value() const { return critics_.target_value; }
  /** Configuration. */
  const AgentConfig& config() const { return config_; }

 private:
  using Step = typename Adam<Scalar>::StepCoefficients;

  // The actor's buffers for columns [begin, begin + size) of the batch: all of it with one
  // thread, a half with two. Columns [0, size) of actor_ws hold the shard's s, [size, 2 size)
  // its s'.
  struct ActorShard {
    ActorShard(const SacLearner& l, int first, int columns)
        : begin(first),
          size(columns),
          actor_ws(l.actor, 2 * columns),
          noise(MatrixX<Scalar>::Zero(l.act_dim_, 2 * columns)),
          log_std(noise),
          std(noise),
          pre_tanh(noise),
          action(noise),
          log_prob(RowVectorX<Scalar>::Zero(2 * columns)),
          action_grad(MatrixX<Scalar>::Zero(l.act_dim_, columns)) {}
    int begin, size;
    MlpWorkspace<Scalar> actor_ws;
    MatrixX<Scalar> noise, log_std, std, pre_tanh, action;
    RowVectorX<Scalar> log_prob;
    MatrixX<Scalar> action_grad;  // dL/da for the shard's π(s) columns
    Scalar log_prob_sum = 0;      // Σ log π(a|s) over the shard's columns
  };
  // The critics' and targets' buffers, over the whole batch: critic j's columns [0, B) hold
  // (s, a_replay), [B, 2B) (s, a ~ π(s)).
  struct CriticBuffers {
    explicit CriticBuffers(const SacLearner& l)
        : critic_ws{MlpWorkspace<Scalar>(l.critic[0], 2 * l.batch_),
                    MlpWorkspace<Scalar>(l.critic[1], 2 * l.batch_)},
          target_ws{MlpWorkspace<Scalar>(l.target[0], l.batch_),
                    MlpWorkspace<Scalar>(l.target[1], l.batch_)},
          target_value(RowVectorX<Scalar>::Zero(l.batch_)),
          scratch{MatrixX<Scalar>::Zero(critic_ws[0].max_layer_size(), l.batch_),
                  MatrixX<Scalar>::Zero(critic_ws[1].max_layer_size(), l.batch_)} {
      for (auto& order : min_order) order.reserve(l.batch_);
      for (auto& p : permutation) p.reserve(l.batch_);
    }
    std::array<MlpWorkspace<Scalar>, 2> critic_ws, target_ws;
    RowVectorX<Scalar> target_value;
    std::array<MatrixX<Scalar>, 2> scratch;
    std::array<std::vector<int>, 2> min_order, permutation;
  };

  Scalar inv_batch() const { return Scalar(1) / static_cast<Scalar>(batch_); }
  // Part t of [0, size) for two threads, split on a multiple of 64 entries.
  static std::pair<Eigen::Index, Eigen::Index> Half(Eigen::Index size, int t) {
    const Eigen::Index split = (size / 2) & ~Eigen::Index{63};
    return t == 0 ? std::pair{Eigen::Index{0}, split} : std::pair{split, size - split};
  }

  void FillShardNoise(ActorShard* shard) const;
  void SampleInto(const MatrixX<Scalar>& head, const MatrixX<Scalar>& noise, ActorShard& s);
  // The phases of an update (sac_learner-inl.h). Actor parts take a shard, critic parts j.
  template <typename Gather>
  void ActorForward(int t, const TransitionBatch<Scalar>& batch, Gather& gather);
  void CriticForward(int j) {
    target[j].Forward(critics_.target_ws[j]);
    critic[j].Forward(critics_.critic_ws[j]);
  }
  SacLosses Targets(const TransitionBatch<Scalar>& batch);
  void CriticBackward(int j, const Step* step);
  void ActorBackward(int t, VectorX<Scalar>* gradient);
  template <typename Gather>
  SacLosses Forward(const TransitionBatch<Scalar>& batch, Gather& gather);

  AgentConfig config_;
  int obs_dim_;
  int act_dim_;
  int batch_;
  int threads_ = 1;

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
  MlpWorkspace<Scalar> act_ws_;
  MatrixX<Scalar> noise_;
  std::vector<ActorShard> shards_;
  CriticBuffers critics_;
  // Two threads: the second half's actor gradient, and DrawNoise's uniforms.
  VectorX<Scalar> partial_actor_grad_;
  std::vector<double> uniforms_;
  std::unique_ptr<PairRunner> runner_;
};

}  // namespace uavnav::policy

#include "uavnav/policy/sac_learner-inl.h"  // IWYU pragma: export
