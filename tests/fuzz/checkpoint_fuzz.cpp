// Fuzzes the checkpoint reader (policy::ReadCheckpointInfo, LoadAgent, Trainer::LoadCheckpoint)
// on agent files, policy files and resumable checkpoints. Each input is read twice: as it is,
// and with its header's payload length and CRC-32 recomputed, so that mutations reach the
// payload parser instead of stopping at the checksum. An agent that loads must act and must
// save a policy file that loads back.

#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "fuzz_support.h"
#include "uavnav/policy/agent.h"
#include "uavnav/policy/checkpoint.h"
#include "uavnav/policy/trainer.h"

namespace {

using uavnav::policy::CheckpointError;

// Header: magic (8), version (u32), payload length (u64); then payload, CRC-32 (u32).
constexpr size_t kHeader = 20;
constexpr size_t kTrailer = 4;
// The replay capacity of the resumable seed checkpoints (make_seeds.cpp).
constexpr int kSeedReplayCapacity = 16;

void Load(const std::string& path) {
  const uavnav::policy::CheckpointInfo info = uavnav::policy::ReadCheckpointInfo(path);
  const std::unique_ptr<uavnav::policy::Agent> agent = uavnav::policy::LoadAgent(path);
  uavnav::policy::Rng rng(1);
  agent->Act(uavnav::policy::Observation::Zero(agent->observation_dim()), true, rng);
  const std::string exported = path + ".policy";
  agent->SavePolicy(exported);
  try {
    uavnav::policy::LoadAgent(exported);
  } catch (const CheckpointError& e) {
    uavnav::fuzz::Fail(std::string("the policy file of a loaded agent does not load: ") + e.what());
  }
  if (info.has_trainer_state && !info.policy_only) {
    uavnav::policy::TrainerConfig config;
    config.replay_capacity = kSeedReplayCapacity;
    config.learning_starts = 4;
    uavnav::policy::Trainer trainer(config, info.observation_dim, info.action_dim);
    trainer.LoadCheckpoint(path, agent.get());
  }
}

void LoadOrReject(const std::string& path) {
  try {
    Load(path);
  } catch (const CheckpointError& e) {
    uavnav::fuzz::CheckMessage(e.what());
  } catch (const std::invalid_argument& e) {
    uavnav::fuzz::CheckMessage(e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  LoadOrReject(uavnav::fuzz::WriteInput(data, size, "raw.ckpt"));
  if (size < kHeader + kTrailer) return 0;
  std::string bytes(reinterpret_cast<const char*>(data), size);
  const uint64_t length = size - kHeader - kTrailer;
  std::memcpy(&bytes[12], &length, 8);
  const uint32_t crc = uavnav::policy::Crc32(bytes.data() + kHeader, length);
  std::memcpy(&bytes[size - kTrailer], &crc, 4);
  if (bytes.compare(0, std::string::npos, reinterpret_cast<const char*>(data), size) == 0) return 0;
  LoadOrReject(uavnav::fuzz::WriteInput(reinterpret_cast<const uint8_t*>(bytes.data()), size,
                                        "fixed.ckpt"));
  return 0;
}
