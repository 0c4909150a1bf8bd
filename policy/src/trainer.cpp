#include "uavnav/policy/trainer.h"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace uavnav::policy {
namespace {

void CheckDims(const Environment& env, const Agent& agent, int observation_dim, int action_dim) {
  if (env.observation_dim() != observation_dim || env.action_dim() != action_dim ||
      agent.observation_dim() != observation_dim || agent.action_dim() != action_dim) {
    throw std::invalid_argument("Trainer: dimension mismatch: trainer " +
                                std::to_string(observation_dim) + "/" + std::to_string(action_dim) +
                                ", environment " + std::to_string(env.observation_dim()) + "/" +
                                std::to_string(env.action_dim()) + ", agent " +
                                std::to_string(agent.observation_dim()) + "/" +
                                std::to_string(agent.action_dim()) + " (observation/action)");
  }
}

void CheckObservation(const Observation& obs, int observation_dim) {
  if (obs.size() != observation_dim) {
    throw std::invalid_argument("Trainer: the environment returned an observation of size " +
                                std::to_string(obs.size()) + ", expected " +
                                std::to_string(observation_dim));
  }
}

}  // namespace

void TrainerConfig::Validate() const {
  if (replay_capacity < 1) {
    throw std::invalid_argument("TrainerConfig.replay_capacity: must be >= 1, got " +
                                std::to_string(replay_capacity));
  }
  if (learning_starts < 0) {
    throw std::invalid_argument("TrainerConfig.learning_starts: must be >= 0, got " +
                                std::to_string(learning_starts));
  }
  if (keep_warmup && learning_starts >= replay_capacity) {
    throw std::invalid_argument("TrainerConfig.keep_warmup: learning_starts (" +
                                std::to_string(learning_starts) +
                                ") must be below replay_capacity (" +
                                std::to_string(replay_capacity) + ")");
  }
  if (update_threads != 1 && update_threads != 2) {
    throw std::invalid_argument("TrainerConfig.update_threads: must be 1 or 2, got " +
                                std::to_string(update_threads));
  }
  if (updates_per_step < 0) {
    throw std::invalid_argument("TrainerConfig.updates_per_step: must be >= 0, got " +
                                std::to_string(updates_per_step));
  }
  exploration.Validate();
  lr_schedule.Validate();
}

Trainer::Trainer(const TrainerConfig& config, int observation_dim, int action_dim)
    : config_((config.Validate(), config)),
      exploration_(config.exploration),
      lr_schedule_(config.lr_schedule),
      replay_(config.replay_capacity, observation_dim, action_dim),
      rng_(config.seed) {
  if (config_.keep_warmup) replay_.KeepFirst(static_cast<int>(config_.learning_starts));
}

void Trainer::Train(Environment& env, Agent& agent, const TrainLimits& limits,
                    const EpisodeCallback& on_episode, const WarmupPolicy& warmup) {
  const int obs_dim = replay_.observation_dim(), act_dim = replay_.action_dim();
  CheckDims(env, agent, obs_dim, act_dim);
  agent.SetUpdateThreads(config_.update_threads);
  const auto start = std::chrono::steady_clock::now();
  const double wall_before = wall_seconds_;
  Action action(act_dim);
  while (episode_ < limits.max_episodes && env_steps_ < limits.max_env_steps) {
    const int64_t k = episode_;
    agent.SetLearningRateScale(lr_schedule_.Lambda(k));
    Observation obs = env.Reset(MixSeed(config_.seed, static_cast<uint64_t>(k)));
    CheckObservation(obs, obs_dim);
    EpisodeStats stats;
    stats.episode = k;
    stats.epsilon = exploration_.epsilon(k);
    stats.noise_sigma = exploration_.noise_sigma(k);
    stats.learning_rate = agent.config().actor_lr * agent.learning_rate_scale();
    while (true) {
      if (env_steps_ < config_.learning_starts && warmup) {
        warmup(obs, action);
        action = action.cwiseMax(-1.0f).cwiseMin(1.0f);
      } else if (env_steps_ < config_.learning_starts) {
        for (int i = 0; i < act_dim; ++i) action(i) = static_cast<float>(rng_.Uniform(-1.0, 1.0));
      } else {
        agent.ActInto(obs, /*deterministic=*/false, rng_, action);
        exploration_.Perturb(k, rng_, action);
      }
      StepResult step = env.Step(action);
      CheckObservation(step.observation, obs_dim);
      // Only `terminated` stops bootstrapping; a truncated episode's s' keeps its value.
      replay_.Add(obs, action, step.reward, step.observation, step.terminated);
      ++env_steps_;
      stats.episode_return += step.reward;
      ++stats.length;
      if (env_steps_ >= config_.learning_starts) {
        for (int u = 0; u < config_.updates_per_step; ++u) {
          try {
            stats.last_update = agent.Update(replay_, rng_);
          } catch (const DivergenceError& e) {
            throw DivergenceError("episode " + std::to_string(k) + ", env step " +
                                  std::to_string(env_steps_) + ": " + e.what());
          }
        }
      }
      obs.swap(step.observation);
      if (step.terminated || step.truncated) {
        stats.terminated = step.terminated;
        stats.truncated = step.truncated && !step.terminated;
        break;
      }
    }
    ++episode_;
    wall_seconds_ = wall_before +
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats.env_steps = env_steps_;
    stats.alpha = agent.alpha();
    stats.wall_seconds = wall_seconds_;
    stats.update_steps = agent.update_steps();
    if (on_episode && !on_episode(stats)) break;
  }
}

void Trainer::SaveCheckpoint(const std::string& path, const Agent& agent,
                             const Metadata& metadata) const {
  BinaryWriter out;
  out.PutU8(1);  // a trainer section follows the agent
  agent.WriteSection(&out, metadata);
  out.PutString("trainer");
  out.PutI64(static_cast<int64_t>(config_.seed));
  out.PutI64(episode_);
  out.PutI64(env_steps_);
  out.PutF64(wall_seconds_);
  out.PutString(rng_.SaveState());
  replay_.Write(&out);
  WriteCheckpointFile(path, out.bytes());
}

Metadata Trainer::LoadCheckpoint(const std::string& path, Agent* agent) {
  const std::string payload = ReadCheckpointFile(path);
  BinaryReader in(&payload, path);
  if (in.GetU8() != 1) in.Fail("holds an agent only, no trainer state to resume from");
  // The CRC has passed; only shape mismatches can fail below, and they are checked before data.
  Metadata metadata = agent->ReadSection(&in);
  if (in.GetString() != "trainer") in.Fail("corrupt checkpoint: trainer section expected");
  const auto seed = static_cast<uint64_t>(in.GetI64());
  const int64_t episode = in.GetI64();
  const int64_t env_steps = in.GetI64();
  const double wall = in.GetF64();
  if (episode < 0 || env_steps < 0 || !(wall >= 0.0))
    in.Fail("corrupt checkpoint: trainer counters out of range");
  Rng rng;
  try {
    rng.LoadState(in.GetString());
  } catch (const std::invalid_argument&) {
    in.Fail("corrupt checkpoint: bad generator state");
  }
  replay_.Read(&in);
  config_.seed = seed;
  episode_ = episode;
  env_steps_ = env_steps;
  wall_seconds_ = wall;
  rng_ = rng;
  return metadata;
}

EvaluationResult Evaluate(Environment& env, Agent& agent, int episodes, uint64_t seed) {
  if (episodes < 1)
    throw std::invalid_argument("Evaluate: episodes must be >= 1, got " + std::to_string(episodes));
  if (env.observation_dim() != agent.observation_dim() || env.action_dim() != agent.action_dim()) {
    throw std::invalid_argument("Evaluate: environment and agent dimensions differ");
  }
  EvaluationResult result;
  Rng unused(seed);  // deterministic actions draw nothing
  Action action(agent.action_dim());
  for (int i = 0; i < episodes; ++i) {
    Observation obs = env.Reset(MixSeed(seed, static_cast<uint64_t>(i)));
    double ret = 0.0;
    int length = 0;
    while (true) {
      agent.ActInto(obs, /*deterministic=*/true, unused, action);
      StepResult step = env.Step(action);
      ret += step.reward;
      ++length;
      obs.swap(step.observation);
      if (step.terminated || step.truncated) break;
    }
    result.returns.push_back(ret);
    result.lengths.push_back(length);
    result.mean_return += ret / episodes;
  }
  return result;
}

}  // namespace uavnav::policy
