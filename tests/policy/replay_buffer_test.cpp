#include "uavnav/policy/replay_buffer.h"

#include <catch2/catch.hpp>
#include <vector>

namespace uavnav::policy {
namespace {

void AddNumbered(ReplayBuffer* buffer, int value) {
  Eigen::VectorXf s = Eigen::VectorXf::Constant(2, static_cast<float>(value));
  Eigen::VectorXf a = Eigen::VectorXf::Constant(1, 0.5f);
  buffer->Add(s, a, value, s * 2, value % 2 == 0);
}

TEST_CASE("Replay buffer wraps around and overwrites the oldest", "[replay]") {
  ReplayBuffer buffer(5, 2, 1);
  for (int i = 0; i < 7; ++i) AddNumbered(&buffer, i);
  CHECK(buffer.size() == 5);
  CHECK(buffer.next_index() == 2);
  CHECK(buffer.total_added() == 7);
  CHECK(buffer.reward(0) == 5.0f);  // slots 0, 1 overwritten by transitions 5, 6
  CHECK(buffer.reward(1) == 6.0f);
  CHECK(buffer.reward(2) == 2.0f);
  CHECK(buffer.observation(4)(0) == 4.0f);
}

TEST_CASE("Replay buffer keeps its first transitions when asked", "[replay]") {
  ReplayBuffer buffer(5, 2, 1);
  buffer.KeepFirst(2);
  for (int i = 0; i < 9; ++i) AddNumbered(&buffer, i);
  // Slots 0, 1 keep transitions 0, 1; slots 2..4 cycle: 2 3 4 | 5 6 7 | 8 -> 8 6 7.
  CHECK(buffer.reward(0) == 0.0f);
  CHECK(buffer.reward(1) == 1.0f);
  CHECK(buffer.reward(2) == 8.0f);
  CHECK(buffer.reward(3) == 6.0f);
  CHECK(buffer.reward(4) == 7.0f);
  CHECK(buffer.next_index() == 3);
  CHECK(buffer.size() == 5);
  CHECK_THROWS_WITH(buffer.KeepFirst(1), Catch::Contains("not empty"));
  ReplayBuffer other(5, 2, 1);
  CHECK_THROWS_WITH(other.KeepFirst(5), Catch::Contains("0 <= n < capacity (5), got 5"));
}

TEST_CASE("Replay sampling copies whole transitions", "[replay]") {
  ReplayBuffer buffer(10, 2, 1);
  for (int i = 0; i < 10; ++i) AddNumbered(&buffer, i);
  Rng rng(1);
  TransitionBatch<float> batch(2, 1, 64);
  buffer.Sample(rng, &batch);
  for (int j = 0; j < 64; ++j) {
    const float v = batch.reward(j);
    CHECK(batch.observation(0, j) == v);
    CHECK(batch.next_observation(1, j) == 2 * v);
    CHECK(batch.terminated(j) == (static_cast<int>(v) % 2 == 0 ? 1.0f : 0.0f));
  }
}

TEST_CASE("SampleSlots then Gather in pieces equals Sample", "[replay]") {
  ReplayBuffer buffer(10, 2, 1);
  for (int i = 0; i < 13; ++i) AddNumbered(&buffer, i % 10);
  Rng a(3), b(3);
  TransitionBatch<float> whole(2, 1, 33), pieces(2, 1, 33);
  buffer.Sample(a, &whole);
  std::vector<int> slots;
  buffer.SampleSlots(b, 33, &slots);
  buffer.Gather(slots, 20, 13, &pieces);
  buffer.Gather(slots, 0, 20, &pieces);
  CHECK(a.NextU64() == b.NextU64());  // the same draws
  CHECK(pieces.observation == whole.observation);
  CHECK(pieces.action == whole.action);
  CHECK(pieces.reward == whole.reward);
  CHECK(pieces.next_observation == whole.next_observation);
  CHECK(pieces.terminated == whole.terminated);
  ReplayBuffer empty(4, 2, 1);
  CHECK_THROWS_WITH(empty.SampleSlots(b, 3, &slots), "ReplayBuffer::SampleSlots: the buffer is empty");
}

TEST_CASE("Replay sampling is uniform (chi-square, fixed seed)", "[replay]") {
  const int slots = 20, draws = 200000;
  ReplayBuffer buffer(slots, 2, 1);
  for (int i = 0; i < slots + 7; ++i) AddNumbered(&buffer, i % slots);  // wrapped, full
  Rng rng(12345);
  TransitionBatch<float> batch(2, 1, 1000);
  std::vector<int> counts(slots, 0);
  for (int k = 0; k < draws / 1000; ++k) {
    buffer.Sample(rng, &batch);
    for (int j = 0; j < 1000; ++j) ++counts[static_cast<int>(batch.reward(j))];
  }
  const double expected = static_cast<double>(draws) / slots;
  double chi2 = 0.0;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  INFO("chi-square " << chi2 << " with 19 degrees of freedom");
  CHECK(chi2 < 43.82);  // the 0.999 quantile of chi-square(19)
  CHECK(chi2 > 5.41);   // the 0.001 quantile: not suspiciously perfect either
}

TEST_CASE("Replay buffer rejects bad input", "[replay]") {
  CHECK_THROWS_WITH(ReplayBuffer(0, 2, 1), Catch::Contains("must be >= 1"));
  ReplayBuffer buffer(4, 2, 1);
  Rng rng(1);
  TransitionBatch<float> batch(2, 1, 3);
  CHECK_THROWS_WITH(buffer.Sample(rng, &batch), Catch::Contains("empty"));
  CHECK_THROWS_WITH(buffer.Add(Eigen::VectorXf::Zero(3), Eigen::VectorXf::Zero(1), 0,
                               Eigen::VectorXf::Zero(2), false),
                    Catch::Contains("expected observation size 2"));
}

}  // namespace
}  // namespace uavnav::policy
