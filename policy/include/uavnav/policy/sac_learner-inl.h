#pragma once
/**
 * @file
 * SacLearner's update, phase by phase (included by sac_learner.h; see its file comment).
 *
 * With one thread the phases run one after the other in the order of the original single pass,
 * on the same buffers, so the one-thread update is the same arithmetic. With two threads:
 * ActorForward on both halves, CriticForward of critic 0 and 1, Targets (the calling thread),
 * CriticBackward of critic 0 and 1, ActorBackward on both halves, then the Adam steps.
 */

#include "uavnav/policy/sac_learner.h"

namespace uavnav::policy {

template <typename Scalar>
template <typename Gather>
SacLosses SacLearner<Scalar>::ComputeGradients(const TransitionBatch<Scalar>& batch,
                                               Gather&& gather) {
  SacLosses losses = Forward(batch, gather);
  if (threads_ == 1) {
    CriticBackward(0, nullptr);
    CriticBackward(1, nullptr);
    ActorBackward(0, &actor_grad);
    return losses;
  }
  auto critic_part = [&](int j) { CriticBackward(j, nullptr); };
  runner_->Run(critic_part);
  auto actor_part = [&](int t) { ActorBackward(t, t == 0 ? &actor_grad : &partial_actor_grad_); };
  runner_->Run(actor_part);
  auto sum = [&](int t) {
    const auto [begin, count] = Half(actor_grad.size(), t);
    actor_grad.segment(begin, count) += partial_actor_grad_.segment(begin, count);
  };
  runner_->Run(sum);
  return losses;
}

template <typename Scalar>
void SacLearner<Scalar>::ApplyGradients(double lr_scale) {
  if (threads_ == 1) {
    for (int j = 0; j < 2; ++j) {
      critic_opt[j].StepAndTrack(critic_grad[j], config_.critic_lr * lr_scale,
                                 &critic[j].parameters(), config_.tau, &target[j].parameters());
    }
    actor_opt.Step(actor_grad, config_.actor_lr * lr_scale, &actor.parameters());
  } else {
    const std::array<Step, 2> critic_step{
        critic_opt[0].BeginStep(config_.critic_lr * lr_scale, config_.tau),
        critic_opt[1].BeginStep(config_.critic_lr * lr_scale, config_.tau)};
    const Step actor_step = actor_opt.BeginStep(config_.actor_lr * lr_scale, 0.0);
    // Critic t's whole step on thread t, the actor's split between the two.
    auto step = [&](int t) {
      critic_opt[t].StepRange(critic_step[t], critic_grad[t], nullptr, &critic[t].parameters(),
                              &target[t].parameters(), 0, critic_grad[t].size());
      const auto [begin, count] = Half(actor_grad.size(), t);
      actor_opt.StepRange(actor_step, actor_grad, nullptr, &actor.parameters(), nullptr, begin,
                          count);
    };
    runner_->Run(step);
  }
  if (config_.auto_alpha) alpha_opt.Step(log_alpha_grad, config_.alpha_lr * lr_scale, &log_alpha);
}

template <typename Scalar>
template <typename Gather, typename Accept>
SacLosses SacLearner<Scalar>::Update(const TransitionBatch<Scalar>& batch, Gather&& gather,
                                     double lr_scale, Accept&& accept) {
  if (threads_ == 1) {
    const SacLosses losses = ComputeGradients(batch, gather);
    accept(losses);
    ApplyGradients(lr_scale);
    return losses;
  }
  const SacLosses losses = Forward(batch, gather);
  accept(losses);
  const std::array<Step, 2> critic_step{
      critic_opt[0].BeginStep(config_.critic_lr * lr_scale, config_.tau),
      critic_opt[1].BeginStep(config_.critic_lr * lr_scale, config_.tau)};
  const Step actor_step = actor_opt.BeginStep(config_.actor_lr * lr_scale, 0.0);
  // Each critic's backward pass and Adam step on one thread: its gradient never leaves it.
  auto critic_part = [&](int j) { CriticBackward(j, &critic_step[j]); };
  runner_->Run(critic_part);
  auto actor_part = [&](int t) { ActorBackward(t, t == 0 ? &actor_grad : &partial_actor_grad_); };
  runner_->Run(actor_part);
  // The actor's step over its two partial gradients, half the parameters a thread.
  auto actor_step_part = [&](int t) {
    const auto [begin, count] = Half(actor_grad.size(), t);
    actor_opt.StepRange(actor_step, actor_grad, &partial_actor_grad_, &actor.parameters(),
                        nullptr, begin, count);
  };
  runner_->Run(actor_step_part);
  if (config_.auto_alpha) alpha_opt.Step(log_alpha_grad, config_.alpha_lr * lr_scale, &log_alpha);
  return losses;
}

template <typename Scalar>
template <typename Gather>
SacLosses SacLearner<Scalar>::Forward(const TransitionBatch<Scalar>& batch, Gather& gather) {
  UAVNAV_DEMAND(batch.size() == batch_, "batch of the wrong size");
  auto actor_part = [&](int t) { ActorForward(t, batch, gather); };
  auto critic_part = [&](int j) { CriticForward(j); };
  if (threads_ == 1) {
    actor_part(0);
    critic_part(0);
    critic_part(1);
  } else {
    runner_->Run(actor_part);
    runner_->Run(critic_part);
  }
  return Targets(batch);
}

template <typename Scalar>
template <typename Gather>
void SacLearner<Scalar>::ActorForward(int t, const TransitionBatch<Scalar>& batch,
                                      Gather& gather) {
  ActorShard& s = shards_[static_cast<size_t>(t)];
  const int n = s.size, c0 = s.begin, O = obs_dim_, A = act_dim_, B = batch_;
  gather(c0, n);
  if (threads_ == 2) FillShardNoise(&s);
  const MatrixX<Scalar>& noise = threads_ == 1 ? noise_ : s.noise;
  const auto observation = batch.observation.middleCols(c0, n);
  const auto next_observation = batch.next_observation.middleCols(c0, n);
  // Policy over [s | s']: tanh-squashed Gaussian with the reparameterisation trick.
  s.actor_ws.input().leftCols(n) = observation;
  s.actor_ws.input().rightCols(n) = next_observation;
  actor.Forward(s.actor_ws);
  SampleInto(s.actor_ws.output(), noise, s);
  s.log_prob_sum = s.log_prob.leftCols(n).sum();
  // The shard's columns of the targets' [s'; a' ~ π(s')] and of the critics'
  // [(s, a_replay) | (s, a ~ π(s))].
  for (int j = 0; j < 2; ++j) {
    auto& target_in = critics_.target_ws[j].input();
    target_in.block(0, c0, O, n) = next_observation;
    target_in.block(O, c0, A, n) = s.action.rightCols(n);
    auto& critic_in = critics_.critic_ws[j].input();
    critic_in.block(0, c0, O, n) = observation;
    critic_in.block(O, c0, A, n) = batch.action.middleCols(c0, n);
    critic_in.block(0, B + c0, O, n) = observation;
    critic_in.block(O, B + c0, A, n) = s.action.leftCols(n);
  }
}

template <typename Scalar>
SacLosses SacLearner<Scalar>::Targets(const TransitionBatch<Scalar>& batch) {
  CriticBuffers& c = critics_;
  const int B = batch_;
  const Scalar a = alpha();
  const Scalar inv_b = inv_batch();
  // Eq. (5): y = r + γ (1 - terminated) (min_j Q̂_j(s', a') - α log π(a'|s')).
  const Scalar gamma = static_cast<Scalar>(config_.gamma);
  for (const ActorShard& s : shards_) {
    const int c0 = s.begin, n = s.size;
    c.target_value.middleCols(c0, n) =
        batch.reward.middleCols(c0, n).array() +
        gamma * (Scalar(1) - batch.terminated.middleCols(c0, n).array()) *
            (c.target_ws[0].output().middleCols(c0, n).array().min(
                 c.target_ws[1].output().middleCols(c0, n).array()) -
             a * s.log_prob.rightCols(n).array());
  }
  const auto q1 = c.critic_ws[0].output().row(0);
  const auto q2 = c.critic_ws[1].output().row(0);

  SacLosses losses;
  // Eq. (4) for each critic; dL/dQ_j = 2 (Q_j - y) / B.
  for (int j = 0; j < 2; ++j) {
    const auto q = c.critic_ws[j].output().row(0).leftCols(B);
    losses.critic += static_cast<double>((q - c.target_value).squaredNorm() * inv_b);
    c.critic_ws[j].output_grad().row(0).leftCols(B) = Scalar(2) * inv_b * (q - c.target_value);
  }
  // Eq. (6): mean(α log π(a|s) - min_j Q_j(s, a)); the gradient flows through the smaller Q.
  double min_q_sum = 0.0;
  for (auto& order : c.min_order) order.clear();
  for (int b = 0; b < B; ++b) {
    const bool first = q1(B + b) <= q2(B + b);
    min_q_sum += static_cast<double>(first ? q1(B + b) : q2(B + b));
    c.min_order[first ? 0 : 1].push_back(b);
  }
  for (const ActorShard& s : shards_) {
    losses.actor += static_cast<double>(a * s.log_prob_sum * inv_b);
    losses.mean_log_prob += static_cast<double>(s.log_prob_sum * inv_b);
  }
  losses.actor -= min_q_sum / B;
  // Eq. (7) in the log α parameterisation: L = -log α · mean(log π + Ĥ).
  const double target_entropy = config_.target_entropy_per_dim * act_dim_;
  const double mean_term = losses.mean_log_prob + target_entropy;
  losses.alpha = -static_cast<double>(log_alpha(0)) * mean_term;
  log_alpha_grad(0) = static_cast<Scalar>(-mean_term);
  return losses;
}

template <typename Scalar>
void SacLearner<Scalar>::CriticBackward(int j, const Step* step) {
  CriticBuffers& c = critics_;
  const int B = batch_, A = act_dim_;
  const Scalar inv_b = inv_batch();
  // Critic parameter gradients from the first half; action gradients from the second half,
  // where each critic back-propagates only the samples in which it is the minimum (its other
  // columns have zero gradient): they are moved to the front first, saving a quarter of the
  // critics' backward work. Each critic writes only the action_grad columns it is minimal in.
  const std::vector<int>& mine = c.min_order[j];
  const int m = static_cast<int>(mine.size());
  std::vector<int>& permutation = c.permutation[j];
  permutation.assign(mine.begin(), mine.end());
  permutation.insert(permutation.end(), c.min_order[1 - j].begin(), c.min_order[1 - j].end());
  c.critic_ws[j].PermuteColumns(B, permutation, &c.scratch[j]);
  c.critic_ws[j].output_grad().row(0).segment(B, m).setConstant(-inv_b);
  critic[j].Backward(c.critic_ws[j], &critic_grad[j], {0, B}, {B, m});
  const int second = shards_.size() > 1 ? shards_[1].begin : B;
  for (int k = 0; k < m; ++k) {
    const int b = mine[k];
    ActorShard& s = shards_[b < second ? 0 : 1];
    s.action_grad.col(b - s.begin) = c.critic_ws[j].input_grad().col(B + k).tail(A);
  }
  if (step != nullptr) {
    critic_opt[j].StepRange(*step, critic_grad[j], nullptr, &critic[j].parameters(),
                            &target[j].parameters(), 0, critic_grad[j].size());
  }
}

template <typename Scalar>
void SacLearner<Scalar>::ActorBackward(int t, VectorX<Scalar>* gradient) {
  ActorShard& s = shards_[static_cast<size_t>(t)];
  const int n = s.size, A = act_dim_;
  const MatrixX<Scalar>& noise = threads_ == 1 ? noise_ : s.noise;
  const Scalar a = alpha();
  const Scalar inv_b = inv_batch();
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
  actor.Backward(s.actor_ws, gradient, {0, n});
}

template <typename Scalar>
void SacLearner<Scalar>::FillShardNoise(ActorShard* shard) const {
  // Entry f of the [A x 2B] noise is FillNormal's f-th normal (pair f / 2: radius from the
  // first uniform, angle from the second); the shard needs its columns of both halves.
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

template <typename Scalar>
void SacLearner<Scalar>::SampleInto(const MatrixX<Scalar>& head, const MatrixX<Scalar>& noise,
                                    ActorShard& s) {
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

}  // namespace uavnav::policy
