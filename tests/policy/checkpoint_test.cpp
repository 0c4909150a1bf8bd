// Checkpoint round trips and every failure mode, with the messages asserted.
#include "uavnav/policy/checkpoint.h"

#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "test_helpers.h"
#include "uavnav/policy/agent.h"
#include "uavnav/policy/trainer.h"

namespace uavnav::policy {
namespace {

std::string TempPath(const std::string& name) {
  return std::string(UAVNAV_BINARY_DIR) + "/policy_test_" + name;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteAll(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

AgentConfig Small(const std::string& algorithm) {
  return testing::SmallAgentConfig(algorithm, {16, 16}, {16, 8}, 8);
}

// An agent that has taken a few updates (non-trivial optimiser moments and counters).
std::unique_ptr<Agent> TrainedAgent(const std::string& algorithm, Rng& rng) {
  auto agent = MakeAgent(Small(algorithm), 4, 2, rng);
  ReplayBuffer buffer(50, 4, 2);
  for (int i = 0; i < 50; ++i) {
    buffer.Add(testing::RandomMatrix(4, 1, rng).cast<float>(),
               testing::RandomMatrix(2, 1, rng).cast<float>(), rng.Normal(),
               testing::RandomMatrix(4, 1, rng).cast<float>(), i % 7 == 0);
  }
  for (int i = 0; i < 5; ++i) agent->Update(buffer, rng);
  return agent;
}

TEST_CASE("CRC-32 matches the standard check value", "[checkpoint]") {
  CHECK(Crc32("123456789", 9) == 0xCBF43926u);
}

TEST_CASE("Agents round-trip through a checkpoint bit for bit", "[checkpoint]") {
  for (const std::string algorithm : {"sac", "td3", "ddpg"}) {
    Rng rng(3);
    auto agent = TrainedAgent(algorithm, rng);
    const std::string path = TempPath(algorithm + ".ckpt");
    agent->Save(path, {{"profile", "hybrid"}, {"observation", "paper15"}});
    CHECK_FALSE(std::ifstream(path + ".tmp").good());  // renamed, no temp left behind

    Metadata metadata;
    auto loaded = LoadAgent(path, &metadata);
    CHECK(loaded->algorithm() == algorithm);
    CHECK(loaded->StateChecksum() == agent->StateChecksum());
    CHECK(loaded->update_steps() == 5);
    CHECK(metadata.at("profile") == "hybrid");
    CHECK(metadata.at("observation") == "paper15");
    CHECK(loaded->alpha() == agent->alpha());
    const CheckpointInfo info = ReadCheckpointInfo(path);
    CHECK(info.observation_dim == 4);
    CHECK(info.action_dim == 2);
    CHECK(info.config.critic_hidden == std::vector<int>{16, 8});
    CHECK_FALSE(info.has_trainer_state);
    Observation obs = Observation::Constant(4, 0.3f);
    Rng r1(5), r2(5);
    CHECK(loaded->Act(obs, true, r1) == agent->Act(obs, true, r2));
    std::remove(path.c_str());
  }
}

TEST_CASE("A policy file holds the actor alone and acts exactly as the agent", "[checkpoint]") {
  for (const std::string algorithm : {"sac", "td3", "ddpg"}) {
    INFO(algorithm);
    Rng rng(3);
    auto agent = TrainedAgent(algorithm, rng);
    const std::string full = TempPath(algorithm + "_full.ckpt"), policy = TempPath(algorithm + ".policy");
    agent->Save(full, {{"env.profile", "hybrid"}});
    ExportPolicy(full, policy);
    const CheckpointInfo info = ReadCheckpointInfo(policy);
    CHECK(info.policy_only);
    CHECK_FALSE(info.has_trainer_state);
    CHECK_FALSE(ReadCheckpointInfo(full).policy_only);
    CHECK(ReadAll(policy).size() < ReadAll(full).size() / 2);

    Metadata metadata;
    auto loaded = LoadAgent(policy, &metadata);
    CHECK(loaded->policy_only());
    CHECK(metadata.at("env.profile") == "hybrid");
    CHECK(loaded->update_steps() == 5);
    for (int i = 0; i < 5; ++i) {
      const Observation obs = testing::RandomMatrix(4, 1, rng).cast<float>();
      Rng r1(9 + i), r2(9 + i);
      CHECK(loaded->Act(obs, true, r1) == agent->Act(obs, true, r2));
      CHECK(loaded->Act(obs, false, r1) == agent->Act(obs, false, r2));  // SAC samples alike
    }
    // It acts; it neither trains nor saves as a whole agent.
    ReplayBuffer buffer(10, 4, 2);
    buffer.Add(Observation::Zero(4), Action::Zero(2), 0.0, Observation::Zero(4), false);
    REQUIRE_THROWS_WITH(loaded->Update(buffer, rng), algorithm + " agent from a policy file (actor only) cannot be trained");
    REQUIRE_THROWS_WITH(loaded->Save(full), Catch::Contains("loaded from a policy file"));
    std::remove(full.c_str());
    std::remove(policy.c_str());
  }
}

TEST_CASE("Corrupt, truncated or mismatched checkpoints are refused with a clear message",
          "[checkpoint]") {
  Rng rng(4);
  auto agent = TrainedAgent("sac", rng);
  const std::string good = TempPath("good.ckpt"), bad = TempPath("bad.ckpt");
  agent->Save(good);
  const std::string bytes = ReadAll(good);
  Rng rng2(9);
  auto other = MakeAgent(Small("sac"), 4, 2, rng2);

  SECTION("missing file") {
    const std::string missing = TempPath("does_not_exist.ckpt");
    CHECK_THROWS_WITH(LoadAgent(missing),
                      Catch::Contains(missing) && Catch::Contains("cannot open"));
    CHECK_THROWS_AS(other->Load(missing), CheckpointError);
  }
  SECTION("truncated file") {
    WriteAll(bad, bytes.substr(0, bytes.size() - 100));
    CHECK_THROWS_WITH(other->Load(bad), Catch::Contains(bad) && Catch::Contains("truncated"));
    WriteAll(bad, bytes.substr(0, 10));
    CHECK_THROWS_WITH(LoadAgent(bad), Catch::Contains(bad) && Catch::Contains("truncated"));
    WriteAll(bad, "");
    CHECK_THROWS_WITH(LoadAgent(bad), Catch::Contains("truncated"));
  }
  SECTION("flipped payload byte") {
    std::string flipped = bytes;
    flipped[bytes.size() / 2] ^= 0x10;
    WriteAll(bad, flipped);
    CHECK_THROWS_WITH(other->Load(bad),
                      Catch::Contains(bad) && Catch::Contains("checksum mismatch"));
    const uint32_t before = other->StateChecksum();
    CHECK_THROWS(other->Load(bad));
    CHECK(other->StateChecksum() == before);  // nothing was half-loaded
  }
  SECTION("flipped length byte") {
    std::string flipped = bytes;
    flipped[19] ^= 0x40;  // most significant byte of the payload length: absurd size
    WriteAll(bad, flipped);
    CHECK_THROWS_WITH(LoadAgent(bad),
                      Catch::Contains(bad) && Catch::Contains("truncated or corrupt"));
  }
  SECTION("wrong magic") {
    std::string wrong = bytes;
    wrong[0] = 'X';
    WriteAll(bad, wrong);
    CHECK_THROWS_WITH(LoadAgent(bad), Catch::Contains(bad) && Catch::Contains("bad magic"));
  }
  SECTION("wrong version") {
    std::string wrong = bytes;
    wrong[8] = 7;
    WriteAll(bad, wrong);
    CHECK_THROWS_WITH(
        other->Load(bad),
        Catch::Contains(bad) && Catch::Contains("unsupported checkpoint format version 7"));
  }
  SECTION("mismatched dimensions") {
    Rng r(1);
    auto wider = MakeAgent(Small("sac"), 5, 2, r);
    CHECK_THROWS_WITH(wider->Load(good), Catch::Contains(good) &&
                                             Catch::Contains("dimension mismatch") &&
                                             Catch::Contains("observation_dim 4"));
  }
  SECTION("mismatched hidden sizes") {
    Rng r(1);
    AgentConfig c = Small("sac");
    c.actor_hidden = {32, 16};
    auto bigger = MakeAgent(c, 4, 2, r);
    CHECK_THROWS_WITH(bigger->Load(good), Catch::Contains("hidden size mismatch"));
  }
  SECTION("another algorithm") {
    Rng r(1);
    auto td3 = MakeAgent(Small("td3"), 4, 2, r);
    CHECK_THROWS_WITH(td3->Load(good),
                      Catch::Contains("algorithm mismatch") && Catch::Contains("sac"));
  }
  SECTION("valid CRC around absurd lengths: checked before allocating") {
    BinaryWriter w;
    w.PutU8(0);
    w.PutI64(int64_t{1} << 50);  // a string "length" of a petabyte
    WriteCheckpointFile(bad, w.bytes());
    CHECK_THROWS_WITH(LoadAgent(bad), Catch::Contains(bad) && Catch::Contains("bad string length"));
    // A well-formed header that claims enormous networks.
    BinaryWriter w2;
    w2.PutU8(0);
    w2.PutString("agent");
    w2.PutString("sac");
    w2.PutInts({65536, 65536});
    WriteCheckpointFile(bad, w2.bytes());
    CHECK_THROWS_WITH(LoadAgent(bad),
                      Catch::Contains(bad) && Catch::Contains("corrupt checkpoint"));
  }
  SECTION("an agent-only file cannot resume a trainer") {
    Trainer trainer(TrainerConfig{}, 4, 2);
    CHECK_THROWS_WITH(trainer.LoadCheckpoint(good, other.get()),
                      Catch::Contains(good) && Catch::Contains("no trainer state"));
  }
  std::remove(good.c_str());
  std::remove(bad.c_str());
}

TEST_CASE("Saving to an unwritable place throws and leaves no file", "[checkpoint]") {
  Rng rng(4);
  auto agent = MakeAgent(Small("ddpg"), 4, 2, rng);
  const std::string path = "/nonexistent_dir_uavnav/agent.ckpt";
  CHECK_THROWS_WITH(agent->Save(path), Catch::Contains(path) && Catch::Contains("cannot open"));
}

}  // namespace
}  // namespace uavnav::policy
