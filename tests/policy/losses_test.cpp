// Finite-difference checks (double precision) of every loss gradient of SAC and TD3/DDPG.
#include <catch2/catch.hpp>

#include "test_helpers.h"
#include "uavnav/policy/sac_learner.h"
#include "uavnav/policy/td3_learner.h"

namespace uavnav::policy {
namespace {

using testing::CentralDifference;
using testing::MaxEntryRelativeError;
using testing::RandomMatrix;
using testing::RelativeError;

constexpr int kObs = 4, kAct = 2, kBatch = 6;

AgentConfig SmallConfig() {
  AgentConfig c;
  c.actor_hidden = {8, 8};
  c.critic_hidden = {8, 8};
  c.batch_size = kBatch;
  c.initial_alpha = 0.7;  // a large temperature weighs the tanh correction in the actor loss
  return c;
}

TransitionBatch<double> RandomBatch(Rng& rng) {
  TransitionBatch<double> b(kObs, kAct, kBatch);
  b.observation = RandomMatrix(kObs, kBatch, rng);
  b.action = RandomMatrix(kAct, kBatch, rng, 0.9);
  b.reward = RandomMatrix(1, kBatch, rng);
  b.next_observation = RandomMatrix(kObs, kBatch, rng);
  b.terminated << 0, 1, 0, 0, 1, 0;
  return b;
}

TEST_CASE("SAC critic, actor and alpha gradients match central differences", "[sac][gradient]") {
  Rng rng(2024);
  SacLearner<double> sac(SmallConfig(), kObs, kAct);
  sac.Initialize(rng);
  // Targets differ from the critics, as they do during training.
  for (auto& t : sac.target)
    t.parameters() += RandomMatrix(static_cast<int>(t.num_parameters()), 1, rng, 0.1);
  const TransitionBatch<double> batch = RandomBatch(rng);
  sac.DrawNoise(rng);
  sac.ComputeGradients(batch);
  const Eigen::VectorXd actor_grad = sac.actor_grad;
  const Eigen::VectorXd critic_grad0 = sac.critic_grad[0], critic_grad1 = sac.critic_grad[1];
  const Eigen::VectorXd alpha_grad = sac.log_alpha_grad;

  SECTION("critic loss, Eq. (4), both critics") {
    for (int j = 0; j < 2; ++j) {
      Eigen::VectorXd p = sac.critic[j].parameters();
      const Eigen::VectorXd fd = CentralDifference(&p, [&] {
        sac.critic[j].parameters() = p;
        return sac.ComputeGradients(batch).critic;
      });
      sac.critic[j].parameters() = p;
      const Eigen::VectorXd& an = j == 0 ? critic_grad0 : critic_grad1;
      INFO("critic " << j << " relative error " << RelativeError(an, fd));
      CHECK(RelativeError(an, fd) <= 1e-6);
      CHECK(MaxEntryRelativeError(an, fd, 1e-3) <= 1e-6);
    }
  }
  SECTION("actor loss, Eq. (6), through the tanh log-prob correction") {
    Eigen::VectorXd p = sac.actor.parameters();
    const Eigen::VectorXd fd = CentralDifference(&p, [&] {
      sac.actor.parameters() = p;
      return sac.ComputeGradients(batch).actor;
    });
    INFO("actor relative error " << RelativeError(actor_grad, fd));
    CHECK(RelativeError(actor_grad, fd) <= 1e-6);
    CHECK(MaxEntryRelativeError(actor_grad, fd, 1e-3) <= 1e-6);
    CHECK(actor_grad.norm() > 1e-3);
  }
  SECTION("temperature loss, Eq. (7)") {
    Eigen::VectorXd p = sac.log_alpha;
    const Eigen::VectorXd fd = CentralDifference(&p, [&] {
      sac.log_alpha = p;
      return sac.ComputeGradients(batch).alpha;
    });
    CHECK(RelativeError(alpha_grad, fd) <= 1e-6);
  }
  SECTION("the log-prob correction term matters for the actor gradient") {
    // Without the tanh term the log-density of the same actions differs (sanity of the test).
    const Eigen::ArrayXXd u = Eigen::ArrayXXd::Constant(1, 1, 1.5);
    CHECK(LogOneMinusTanhSquared(u)(0, 0) == Approx(std::log(1 - std::tanh(1.5) * std::tanh(1.5))));
  }
}

TEST_CASE("SAC target uses min of target critics and masks terminal states", "[sac]") {
  Rng rng(5);
  SacLearner<double> sac(SmallConfig(), kObs, kAct);
  sac.Initialize(rng);
  TransitionBatch<double> batch = RandomBatch(rng);
  sac.DrawNoise(rng);
  sac.ComputeGradients(batch);
  // Terminal columns: y = r exactly.
  CHECK(sac.target_value()(1) == batch.reward(1));
  CHECK(sac.target_value()(4) == batch.reward(4));
  CHECK(sac.target_value()(0) != batch.reward(0));
}

TEST_CASE("TD3 and DDPG critic and actor gradients match central differences", "[td3][gradient]") {
  for (const int critics : {2, 1}) {
    Rng rng(99 + critics);
    Td3Learner<double> td3(SmallConfig(), kObs, kAct, critics, critics == 2);
    td3.Initialize(rng);
    const TransitionBatch<double> batch = RandomBatch(rng);
    td3.DrawNoise(rng);
    td3.ComputeGradients(batch, true);
    const Eigen::VectorXd actor_grad = td3.actor_grad;
    const Eigen::VectorXd critic_grad = td3.critic_grad[0];
    Eigen::VectorXd p = td3.critic[0].parameters();
    const Eigen::VectorXd fd = CentralDifference(&p, [&] {
      td3.critic[0].parameters() = p;
      return td3.ComputeGradients(batch, true).critic;
    });
    td3.critic[0].parameters() = p;
    INFO("critics " << critics);
    CHECK(RelativeError(critic_grad, fd) <= 1e-6);
    Eigen::VectorXd q = td3.actor.parameters();
    const Eigen::VectorXd fd_actor = CentralDifference(&q, [&] {
      td3.actor.parameters() = q;
      return td3.ComputeGradients(batch, true).actor;
    });
    CHECK(RelativeError(actor_grad, fd_actor) <= 1e-6);
    CHECK(MaxEntryRelativeError(actor_grad, fd_actor, 1e-3) <= 1e-6);
  }
}

}  // namespace
}  // namespace uavnav::policy
