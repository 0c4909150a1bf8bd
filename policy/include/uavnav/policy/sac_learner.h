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
 * With two threads (SetThreads(2)) the batch is cut into two halves, each run through all of the
 * above on its own thread with its own buffers (a shard); the two partial gradients are then
 * summed and the Adam steps split by parameter range. The losses and gradients are the same
 * functions of the same batch and noise, but the sums over the batch are grouped differently, so
 * the floats differ in the last bits from the one-thread update (which is unchanged).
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
        runner_(std::make_unique<PairRunner>()) {
    shards_.emplace_back(*this, 0, batch_);
  }

  /**
   * 1 (the default): the update runs on the calling thread. 2: the batch's two halves run on
   * two threads (a helper thread is started), then the Adam steps are split between them;
   * deterministic, but not bit-identical to one thread (sums grouped differently). Needs a
   * batch of at least 2. Allocates the buffers of the halves.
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
      for (auto& g : partial_critic_grad_) g = VectorX<Scalar>::Zero(critic[0].num_parameters());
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
   * Draws the reparameterisation noise ε ~ N(0, I) for the next ComputeGradients: the same
   * draws from `rng` with any thread count. With two threads the uniforms are drawn here and
   * turned into normals (the same values) by the threads that use them.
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
   * ComputeGradients(batch), calling `gather(begin, count)` first for the columns each thread
   * then reads (all of them with one thread, a half each with two, on that thread): e.g. to copy
   * them into `batch`, which the caller owns.
   */
  template <typename Gather>
  SacLosses ComputeGradients(const TransitionBatch<Scalar>& batch, Gather&& gather) {
    UAVNAV_DEMAND(batch.size() == batch_, "batch of the wrong size");
    const Scalar a = alpha();
    if (threads_ == 1) {
      gather(0, batch_);
      ShardGradients(shards_[0], batch, noise_, &actor_grad, {&critic_grad[0], &critic_grad[1]});
    } else {
      auto half = [&](int t) {
        Shard& shard = shards_[t];
        gather(shard.begin, shard.size);
        FillShardNoise(&shard);
        if (t == 0) {
          ShardGradients(shard, batch, shard.noise, &actor_grad, {&critic_grad[0], &critic_grad[1]});
        } else {
          ShardGradients(shard, batch, shard.noise, &partial_actor_grad_,
                         {&partial_critic_grad_[0], &partial_critic_grad_[1]});
        }
      };
      runner_->Run(half);
      // The gradient is the sum of the halves', each half of the vectors on its own thread.
      auto sum = [&](int t) {
        for (auto [total, part] : {std::pair{&actor_grad, &partial_actor_grad_},
                                   std::pair{&critic_grad[0], &partial_critic_grad_[0]},
                                   std::pair{&critic_grad[1], &partial_critic_grad_[1]}}) {
          const auto [begin, count] = Half(total->size(), t);
          total->segment(begin, count) += part->segment(begin, count);
        }
      };
      runner_->Run(sum);
    }
    SacLosses losses;
    double min_q_sum = 0.0;
    for (const Shard& shard : shards_) {
      losses.critic += shard.critic_loss;
      losses.actor += static_cast<double>(a * shard.log_prob_sum * inv_batch());
      losses.mean_log_prob += static_cast<double>(shard.log_prob_sum * inv_batch());
      min_q_sum += shard.min_q_sum;
    }
    losses.actor -= min_q_sum / batch_;
    // Eq. (7) in the log α parameterisation: L = -log α · mean(log π + Ĥ).
    const double target_entropy = config_.target_entropy_per_dim * act_dim_;
    const double mean_term = losses.mean_log_prob + target_entropy;
    losses.alpha = -static_cast<double>(log_alpha(0)) * mean_term;
    log_alpha_grad(0) = static_cast<Scalar>(-mean_term);
    return losses;
  }

  /** Adam steps with lr0 · lr_scale, then the soft target update (τ). */
  void ApplyGradients(double lr_scale) {
    if (threads_ == 1) {
      for (int j = 0; j < 2; ++j) {
        critic_opt[j].StepAndTrack(critic_grad[j], config_.critic_lr * lr_scale,
                                   &critic[j].parameters(), config_.tau, &target[j].parameters());
      }
      actor_opt.Step(actor_grad, config_.actor_lr * lr_scale, &actor.parameters());
    } else {
      using Step = typename Adam<Scalar>::StepCoefficients;
      const std::array<Step, 2> critic_step{
          critic_opt[0].BeginStep(config_.critic_lr * lr_scale, config_.tau),
          critic_opt[1].BeginStep(config_.critic_lr * lr_scale, config_.tau)};
      const Step actor_step = actor_opt.BeginStep(config_.actor_lr * lr_scale, 0.0);
      auto step = [&](int t) {
        for (int j = 0; j < 2; ++j) {
          const auto [begin, count] = Half(critic_grad[j].size(), t);
          critic_opt[j].StepRange(critic_step[j], critic_grad[j], nullptr,
                                  &critic[j].parameters(), &target[j].parameters(), begin, count);
        }
        const auto [begin, count] = Half(actor_grad.size(), t);
        actor_opt.StepRange(actor_step, actor_grad, nullptr, &actor.parameters(), nullptr, begin,
                            count);
      };
      runner_->Run(step);
    }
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
   * noise ε; results in action(), log_prob() (the buffers of a one-thread update).
   */
  void SamplePolicy(const MatrixX<Scalar>& head, const MatrixX<Scalar>& noise) {
    SampleInto(head, noise, shards_.front());
  }
  /** Squashed actions of the last SamplePolicy [A x 2B] (one-thread update). */
  const MatrixX<Scalar>& action() const { return shards_.front().action; }
  /** log π of the last SamplePolicy [1 x 2B] (one-thread update). */
  const RowVectorX<Scalar>& log_prob() const { return shards_.front().log_prob; }
  /** Targets y of the last ComputeGradients [1 x B] (one-thread update). */
  const RowVectorX<Scalar>& target_value() const { return shards_.front().target_value; }
  /** Configuration. */
  const AgentConfig& config() const { return config_; }

 private:
  // The buffers for columns [begin, begin + size) of the batch: all of it with one thread, a
  // half with two. Columns [0, size) of the actor's and critics' workspaces hold the shard's
  // s (with replay or policy actions), [size, 2 size) its s' or s with policy actions.
  struct Shard {
    Shard(const SacLearner& l, int first, int columns)
        : begin(first),
          size(columns),
          actor_ws(l.actor, 2 * columns),
          critic_ws{MlpWorkspace<Scalar>(l.critic[0], 2 * columns),
                    MlpWorkspace<Scalar>(l.critic[1], 2 * columns)},
          target_ws{MlpWorkspace<Scalar>(l.target[0], columns),
                    MlpWorkspace<Scalar>(l.target[1], columns)},
          noise(MatrixX<Scalar>::Zero(l.act_dim_, 2 * columns)),
          log_std(noise),
          std(noise),
          pre_tanh(noise),
          action(noise),
          log_prob(RowVectorX<Scalar>::Zero(2 * columns)),
          target_value(RowVectorX<Scalar>::Zero(columns)),
          action_grad(MatrixX<Scalar>::Zero(l.act_dim_, columns)),
          scratch{MatrixX<Scalar>::Zero(critic_ws[0].max_layer_size(), columns),
                  MatrixX<Scalar>::Zero(critic_ws[1].max_layer_size(), columns)} {
      for (auto& order : min_order) order.reserve(columns);
      for (auto& p : permutation) p.reserve(columns);
    }
    int begin, size;
    MlpWorkspace<Scalar> actor_ws;
    std::array<MlpWorkspace<Scalar>, 2> critic_ws, target_ws;
    MatrixX<Scalar> noise, log_std, std, pre_tanh, action;
    RowVectorX<Scalar> log_prob, target_value;
    MatrixX<Scalar> action_grad;
    std::array<MatrixX<Scalar>, 2> scratch;
    std::array<std::vector<int>, 2> min_order, permutation;
    // The shard's parts of the losses: Σ (Q_j - y)² / B over both critics, Σ log π(a|s) and
    // Σ min_j Q_j(s, a) over its columns.
    double critic_loss = 0.0, min_q_sum = 0.0;
    Scalar log_prob_sum = 0;
  };

  Scalar inv_batch() const { return Scalar(1) / static_cast<Scalar>(batch_); }

  // Part t of [0, size) for two threads, split on a multiple of 64 entries.
  static std::pair<Eigen::Index, Eigen::Index> Half(Eigen::Index size, int t) {
    const Eigen::Index split = (size / 2) & ~Eigen::Index{63};
    return t == 0 ? std::pair{Eigen::Index{0}, split} : std::pair{split, size - split};
  }

  // The shard's noise columns from the uniforms of DrawNoise: entry f of the [A x 2B] noise is
  // FillNormal's f-th normal (pair f / 2: radius from the first uniform, angle the second).
  void FillShardNoise(Shard* shard) const {
    const Eigen::Index A = act_dim_, total = noise_.size();
    const Eigen::Index ranges[2] = {A * shard->begin, A * (batch_ + shard->begin)};
    const Eigen::Index n = A * shard->size;
    for (int half = 0; half < 2; ++half) {
      const Eigen::Index begin = ranges[half], end = begin + n;
      Scalar* out = shard->noise.data() + half * n;  // entry f goes to out[f - begin]
      for (Eigen::Index f = begin & ~Eigen::Index{1}; f < end; f += 2) {
        const double r = std::sqrt(-2.0 * std::log(1.0 - uniforms_[f]));
        const double angle = 6.283185307179586 * uniforms_[f + 1];
        if (f >= begin) out[f - begin] = static_cast<Scalar>(r * std::cos(angle));
        if (f + 1 < end && f + 1 < total)
          out[f + 1 - begin] = static_cast<Scalar>(r * std::sin(angle));
      }
    }
  }

  void SampleInto(const MatrixX<Scalar>& head, const MatrixX<Scalar>& noise, Shard& s) {
    const int A = act_dim_;
    const Scalar half_log_2pi = static_cast<Scalar>(0.91893853320467274178);
    s.log_std = head.bottomRows(A)
                    .cwiseMax(static_cast<Scalar>(config_.log_std_min))
                    .cwiseMin(static_cast<Scalar>(config_.log_std_max));
    s.std = s.log_std.array().exp().matrix();
    s.pre_tanh = head.topRows(A) + s.std.cwiseProduct(noise);
    s.action = s.pre_tanh.array().tanh().matrix();
    s.log_prob = (Scalar(-0.5) * noise.array().square() - s.log_std.array() - half_log_2pi -
                  LogOneMinusTanhSquared(s.pre_tanh.array()))
                     .colwise()
                     .sum();
  }

  // Losses and gradients of the shard's columns of `batch` (the sums over its columns, scaled
  // by 1/B of the whole batch) with noise `noise` [A x 2 size]; the gradients are overwritten.
  void ShardGradients(Shard& s, const TransitionBatch<Scalar>& batch, const MatrixX<Scalar>& noise,
                      VectorX<Scalar>* actor_gradient,
                      std::array<VectorX<Scalar>*, 2> critic_gradient) {
    const int n = s.size, c0 = s.begin, O = obs_dim_, A = act_dim_;
    const Scalar a = alpha();
    const Scalar inv_b = inv_batch();
    const auto observation = batch.observation.middleCols(c0, n);
    const auto next_observation = batch.next_observation.middleCols(c0, n);

    // Policy over [s | s']: tanh-squashed Gaussian with the reparameterisation trick.
    s.actor_ws.input().leftCols(n) = observation;
    s.actor_ws.input().rightCols(n) = next_observation;
    actor.Forward(s.actor_ws);
    SampleInto(s.actor_ws.output(), noise, s);

    // Eq. (5): y = r + γ (1 - terminated) (min_j Q̂_j(s', a') - α log π(a'|s')).
    for (int j = 0; j < 2; ++j) {
      s.target_ws[j].input().topRows(O) = next_observation;
      s.target_ws[j].input().bottomRows(A) = s.action.rightCols(n);
      target[j].Forward(s.target_ws[j]);
    }
    const Scalar gamma = static_cast<Scalar>(config_.gamma);
    s.target_value = batch.reward.middleCols(c0, n).array() +
                     gamma * (Scalar(1) - batch.terminated.middleCols(c0, n).array()) *
                         (s.target_ws[0].output().array().min(s.target_ws[1].output().array()) -
                          a * s.log_prob.rightCols(n).array());

    // Critics over [(s, a_replay) | (s, a ~ π(s))].
    for (int j = 0; j < 2; ++j) {
      auto& in = s.critic_ws[j].input();
      in.topLeftCorner(O, n) = observation;
      in.bottomLeftCorner(A, n) = batch.action.middleCols(c0, n);
      in.topRightCorner(O, n) = observation;
      in.bottomRightCorner(A, n) = s.action.leftCols(n);
      critic[j].Forward(s.critic_ws[j]);
    }
    const auto q1 = s.critic_ws[0].output().row(0);
    const auto q2 = s.critic_ws[1].output().row(0);

    // Eq. (4) for each critic; dL/dQ_j = 2 (Q_j - y) / B.
    s.critic_loss = 0.0;
    for (int j = 0; j < 2; ++j) {
      const auto q = s.critic_ws[j].output().row(0).leftCols(n);
      s.critic_loss += static_cast<double>((q - s.target_value).squaredNorm() * inv_b);
      s.critic_ws[j].output_grad().row(0).leftCols(n) = Scalar(2) * inv_b * (q - s.target_value);
    }
    // Eq. (6): mean(α log π(a|s) - min_j Q_j(s, a)); the gradient flows through the smaller Q.
    s.log_prob_sum = s.log_prob.leftCols(n).sum();
    s.min_q_sum = 0.0;
    for (auto& order : s.min_order) order.clear();
    for (int b = 0; b < n; ++b) {
      const bool first = q1(n + b) <= q2(n + b);
      s.min_q_sum += static_cast<double>(first ? q1(n + b) : q2(n + b));
      s.min_order[first ? 0 : 1].push_back(b);
    }

    // Critic parameter gradients from the first half; action gradients from the second half,
    // where each critic back-propagates only the samples in which it is the minimum (its other
    // columns have zero gradient): they are moved to the front first, saving a quarter of the
    // critics' backward work. Each critic writes only the action_grad columns it is minimal in.
    for (int j = 0; j < 2; ++j) {
      const std::vector<int>& mine = s.min_order[j];
      const int m = static_cast<int>(mine.size());
      std::vector<int>& permutation = s.permutation[j];
      permutation.assign(mine.begin(), mine.end());
      permutation.insert(permutation.end(), s.min_order[1 - j].begin(), s.min_order[1 - j].end());
      s.critic_ws[j].PermuteColumns(n, permutation, &s.scratch[j]);
      s.critic_ws[j].output_grad().row(0).segment(n, m).setConstant(-inv_b);
      critic[j].Backward(s.critic_ws[j], critic_gradient[j], {0, n}, {n, m});
      for (int k = 0; k < m; ++k) {
        s.action_grad.col(mine[k]) = s.critic_ws[j].input_grad().col(n + k).tail(A);
      }
    }
    // Through the tanh-Gaussian: u = μ + σ ε, a = tanh(u), log π = Σ[-ε²/2 - log σ - log√(2π)
    // - log(1 - tanh²u)]; d log π/du = 2 tanh(u), d log π/d log σ (explicit) = -1.
    auto head_grad = s.actor_ws.output_grad().leftCols(n);
    const auto act = s.action.leftCols(n).array();
    const auto loss_grad_action = s.action_grad.array();
    const Scalar g_logp = a * inv_b;
    head_grad.topRows(A).array() =
        loss_grad_action * (Scalar(1) - act.square()) + g_logp * Scalar(2) * act;
    // dL/dlogσ = dL/du · σ ε - g_logp, zero where log σ was clamped.
    const auto raw_log_std = s.actor_ws.output().bottomLeftCorner(A, n).array();
    const Scalar lo = static_cast<Scalar>(config_.log_std_min);
    const Scalar hi = static_cast<Scalar>(config_.log_std_max);
    head_grad.bottomRows(A).array() =
        (raw_log_std >= lo && raw_log_std <= hi)
            .select(head_grad.topRows(A).array() * s.std.leftCols(n).array() *
                            noise.leftCols(n).array() -
                        g_logp,
                    Scalar(0));
    actor.Backward(s.actor_ws, actor_gradient, {0, n});
  }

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
  std::vector<Shard> shards_;
  // Two threads: the second half's gradients, and DrawNoise's uniforms.
  VectorX<Scalar> partial_actor_grad_;
  std::array<VectorX<Scalar>, 2> partial_critic_grad_;
  std::vector<double> uniforms_;
  std::unique_ptr<PairRunner> runner_;
};

}  // namespace uavnav::policy
