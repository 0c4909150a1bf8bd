// SAC's two-thread update (SacLearner::SetThreads(2)): the same losses and gradients as the
// one-thread update up to the rounding of the regrouped sums over the batch, Adam split by
// range bit for bit, and training that repeats bit for bit with the same seed and threads.
#include <catch2/catch.hpp>
#include <limits>

// SacLearner<float> meets GCC bug 105593 like policy/src/sac.cpp (see there).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#include "test_helpers.h"
#include "uavnav/policy/agent.h"
#include "uavnav/policy/sac_learner.h"
#include "uavnav/policy/trainer.h"
#pragma GCC diagnostic pop

namespace uavnav::policy {
namespace {

using testing::RandomMatrix;

template <typename Scalar>
TransitionBatch<Scalar> RandomBatch(int obs, int act, int size, Rng& rng) {
  TransitionBatch<Scalar> b(obs, act, size);
  b.observation = RandomMatrix(obs, size, rng).cast<Scalar>();
  b.action = RandomMatrix(act, size, rng, 0.9).cast<Scalar>();
  b.reward = RandomMatrix(1, size, rng).cast<Scalar>();
  b.next_observation = RandomMatrix(obs, size, rng).cast<Scalar>();
  for (int j = 0; j < size; ++j) b.terminated(j) = j % 3 == 1 ? 1 : 0;
  return b;
}

double Relative(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / std::max(a.norm(), std::numeric_limits<double>::min());
}

// One ComputeGradients with 1 and with 2 threads from the same parameters, batch and noise
// draws; returns the largest norm-wise relative difference over the gradients and losses.
template <typename Scalar>
double OneVersusTwoThreads(int obs, int act, int batch_size, const std::vector<int>& hidden) {
  AgentConfig c;
  c.actor_hidden = c.critic_hidden = hidden;
  c.batch_size = batch_size;
  c.initial_alpha = 0.7;
  Rng init(31);
  SacLearner<Scalar> one(c, obs, act);
  one.Initialize(init);
  for (auto& t : one.target)
    t.parameters() += RandomMatrix(static_cast<int>(t.num_parameters()), 1, init, 0.1).cast<Scalar>();
  SacLearner<Scalar> two(c, obs, act);
  two.actor = one.actor;
  two.critic = one.critic;
  two.target = one.target;
  two.SetThreads(2);
  CHECK(two.threads() == 2);
  const TransitionBatch<Scalar> batch = RandomBatch<Scalar>(obs, act, batch_size, init);
  Rng noise_one(77), noise_two(77);
  one.DrawNoise(noise_one);
  two.DrawNoise(noise_two);
  // The same draws from the generator with either thread count.
  CHECK(noise_one.NextU64() == noise_two.NextU64());
  const SacLosses a = one.ComputeGradients(batch), b = two.ComputeGradients(batch);
  auto d = [](const VectorX<Scalar>& v) { return v.template cast<double>().eval(); };
  double worst = 0.0;
  worst = std::max(worst, Relative(d(one.actor_grad), d(two.actor_grad)));
  for (int j = 0; j < 2; ++j)
    worst = std::max(worst, Relative(d(one.critic_grad[j]), d(two.critic_grad[j])));
  for (auto [x, y] : {std::pair{a.critic, b.critic}, std::pair{a.actor, b.actor},
                      std::pair{a.alpha, b.alpha}, std::pair{a.mean_log_prob, b.mean_log_prob}})
    worst = std::max(worst, std::abs(x - y) / std::max(std::abs(x), 1e-300));
  CHECK(one.actor_grad.norm() > 0);
  return worst;
}

TEST_CASE("Two-thread SAC gradients equal the one-thread gradients up to rounding",
          "[sac][threads]") {
  // Double precision: only the grouping of sums over at most 128 columns differs, each
  // reordering costs at most about 128 ulp (1e-14 relative) of the largest partial sum; 1e-12
  // leaves room for cancellation, and a wrong term (a column counted twice or missed, wrong
  // noise) would show as an error of order 1/B.
  SECTION("odd sizes: halves of 3 and 4 columns, noise pairs split between the halves") {
    CHECK(OneVersusTwoThreads<double>(4, 1, 7, {8, 8}) <= 1e-12);
    CHECK(OneVersusTwoThreads<double>(5, 3, 6, {6}) <= 1e-12);
  }
  SECTION("the paper's sizes (2 x 256, batch 128) in double") {
    CHECK(OneVersusTwoThreads<double>(15, 3, 128, {256, 256}) <= 1e-12);
  }
  SECTION("float, through the configured GEMM kernel") {
    // float: each entry sums 128 products in another grouping; 128 x 2^-24 ≈ 8e-6 bounds the
    // relative change of one sum, and the norm-wise figure is well below it.
    CHECK(OneVersusTwoThreads<float>(15, 3, 128, {256, 256}) <= 1e-5);
  }
}

TEST_CASE("SacLearner::SetThreads rejects bad counts", "[sac][threads]") {
  AgentConfig c;
  c.actor_hidden = c.critic_hidden = {4};
  c.batch_size = 1;
  SacLearner<float> sac(c, 2, 1);
  CHECK_THROWS_WITH(sac.SetThreads(3), "SacLearner::SetThreads: must be 1 or 2, got 3");
  CHECK_THROWS_WITH(sac.SetThreads(2), "SacLearner::SetThreads: 2 threads need a batch of >= 2");
  CHECK(sac.threads() == 1);
}

TEST_CASE("Adam split into ranges is bit-identical to the whole-vector step", "[adam][threads]") {
  const int n = 3 * 1024 + 37;
  Rng rng(4);
  const Eigen::VectorXf g1 = RandomMatrix(n, 1, rng).cast<float>();
  const Eigen::VectorXf g2 = RandomMatrix(n, 1, rng).cast<float>();
  const Eigen::VectorXf start = RandomMatrix(n, 1, rng).cast<float>();
  Adam<float> whole(n), split(n);
  Eigen::VectorXf p_whole = start, p_split = start, t_whole = start, t_split = start;
  for (int step = 0; step < 3; ++step) {
    const Eigen::VectorXf sum = g1 + g2;
    whole.StepAndTrack(sum, 1e-3, &p_whole, 0.005, &t_whole);
    // Ranges starting on multiples of 64 entries, the second gradient added in the pass.
    const auto c = split.BeginStep(1e-3, 0.005);
    split.StepRange(c, g1, &g2, &p_split, &t_split, 1600, n - 1600);
    split.StepRange(c, g1, &g2, &p_split, &t_split, 0, 1600);
  }
  CHECK(split.steps() == 3);
  CHECK(p_split == p_whole);
  CHECK(t_split == t_whole);
  CHECK(split.m() == whole.m());
  CHECK(split.v() == whole.v());
}

TEST_CASE("A two-thread update gathering its halves equals one on a sampled batch",
          "[sac][threads]") {
  Rng fill(6);
  ReplayBuffer replay(500, 3, 1);
  for (int i = 0; i < 500; ++i) {
    const Eigen::VectorXf s = RandomMatrix(3, 1, fill).cast<float>();
    const Eigen::VectorXf a = RandomMatrix(1, 1, fill).cast<float>();
    replay.Add(s, a, fill.Normal(), s * 0.9f, i % 7 == 0);
  }
  AgentConfig c;
  c.actor_hidden = c.critic_hidden = {32, 32};
  c.batch_size = 48;
  Rng init_a(2), init_b(2);
  auto gathering = MakeAgent(c, 3, 1, init_a), sampled = MakeAgent(c, 3, 1, init_b);
  gathering->SetUpdateThreads(2);
  sampled->SetUpdateThreads(2);
  Rng rng_a(9), rng_b(9);
  TransitionBatch<float> batch(3, 1, 48);
  for (int step = 0; step < 5; ++step) {
    gathering->Update(replay, rng_a);  // SampleSlots, then each thread gathers its half
    replay.Sample(rng_b, &batch);
    sampled->UpdateOnBatch(batch, rng_b);
  }
  CHECK(gathering->StateChecksum() == sampled->StateChecksum());
  CHECK(rng_a.NextU64() == rng_b.NextU64());
}

// SAC on Pendulum for 1000 steps with `threads`, returning the agent's state checksum.
uint32_t TrainPendulum(int threads, uint64_t seed, std::vector<double>* returns) {
  testing::Pendulum env;
  Rng init(seed);
  AgentConfig c;
  c.actor_hidden = c.critic_hidden = {32, 32};
  c.batch_size = 32;
  auto agent = MakeAgent(c, 3, 1, init);
  TrainerConfig config;
  config.seed = seed;
  config.replay_capacity = 5000;
  config.learning_starts = 300;
  config.update_threads = threads;
  Trainer trainer(config, 3, 1);
  trainer.Train(env, *agent, TrainLimits{1000}, [returns](const EpisodeStats& s) {
    returns->push_back(s.episode_return);
    return true;
  });
  return agent->StateChecksum();
}

TEST_CASE("Two-thread SAC training repeats bit for bit with the same seed",
          "[trainer][threads][determinism]") {
  std::vector<double> a, b, c;
  const uint32_t first = TrainPendulum(2, 8, &a), second = TrainPendulum(2, 8, &b);
  CHECK(first == second);
  CHECK(a == b);
  CHECK(TrainPendulum(2, 9, &c) != first);
}

}  // namespace
}  // namespace uavnav::policy
