#include "uavnav/policy/agent.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "uavnav/policy/sac.h"
#include "uavnav/policy/td3.h"

namespace uavnav::policy {
namespace {

// The first payload byte: what the file holds.
constexpr uint8_t kAgentOnly = 0;    // Agent::Save
constexpr uint8_t kWithTrainer = 1;  // Trainer::SaveCheckpoint (resumable)
constexpr uint8_t kPolicyOnly = 2;   // Agent::SavePolicy (actor only)

std::string Join(const std::vector<int>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}

[[noreturn]] void Bad(const std::string& field, const std::string& rule, const std::string& value) {
  throw std::invalid_argument("AgentConfig." + field + ": " + rule + ", got " + value);
}

std::string Str(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void WriteConfig(const AgentConfig& c, BinaryWriter* out) {
  out->PutString(c.algorithm);
  out->PutInts(c.actor_hidden);
  out->PutInts(c.critic_hidden);
  out->PutF64(c.actor_lr);
  out->PutF64(c.critic_lr);
  out->PutF64(c.alpha_lr);
  out->PutF64(c.gamma);
  out->PutF64(c.tau);
  out->PutI32(c.batch_size);
  out->PutF64(c.initial_alpha);
  out->PutU8(c.auto_alpha ? 1 : 0);
  out->PutF64(c.target_entropy_per_dim);
  out->PutF64(c.log_std_min);
  out->PutF64(c.log_std_max);
  out->PutI32(c.policy_delay);
  out->PutF64(c.target_noise);
  out->PutF64(c.target_noise_clip);
}

AgentConfig ReadConfig(BinaryReader* in) {
  AgentConfig c;
  c.algorithm = in->GetString();
  c.actor_hidden = in->GetInts();
  c.critic_hidden = in->GetInts();
  c.actor_lr = in->GetF64();
  c.critic_lr = in->GetF64();
  c.alpha_lr = in->GetF64();
  c.gamma = in->GetF64();
  c.tau = in->GetF64();
  c.batch_size = in->GetI32();
  c.initial_alpha = in->GetF64();
  c.auto_alpha = in->GetU8() != 0;
  c.target_entropy_per_dim = in->GetF64();
  c.log_std_min = in->GetF64();
  c.log_std_max = in->GetF64();
  c.policy_delay = in->GetI32();
  c.target_noise = in->GetF64();
  c.target_noise_clip = in->GetF64();
  try {
    c.Validate();
  } catch (const std::invalid_argument& e) {
    in->Fail(std::string("corrupt checkpoint: ") + e.what());
  }
  return c;
}

// The fields before the algorithm's state: kind marker, config, dims, counters, metadata.
struct SectionHeader {
  CheckpointInfo info;
  double learning_rate_scale = 1.0;
};

SectionHeader ReadHeader(BinaryReader* in) {
  if (in->GetString() != "agent") in->Fail("corrupt checkpoint: agent section expected");
  SectionHeader h;
  h.info.config = ReadConfig(in);
  h.info.observation_dim = in->GetI32();
  h.info.action_dim = in->GetI32();
  if (h.info.observation_dim < 1 || h.info.action_dim < 1 || h.info.observation_dim > 1 << 20 ||
      h.info.action_dim > 1 << 20) {
    in->Fail("corrupt checkpoint: dimensions out of range");
  }
  h.info.update_steps = in->GetI64();
  h.learning_rate_scale = in->GetF64();
  const int64_t n = in->GetI64();
  if (n < 0 || static_cast<uint64_t>(n) > in->remaining() / 16) {
    in->Fail("corrupt checkpoint: bad metadata count");
  }
  for (int64_t i = 0; i < n; ++i) {
    std::string key = in->GetString();
    h.info.metadata[key] = in->GetString();
  }
  return h;
}

}  // namespace

void AgentConfig::Validate() const {
  if (algorithm != "sac" && algorithm != "td3" && algorithm != "ddpg") {
    Bad("algorithm", "must be sac, td3 or ddpg", "'" + algorithm + "'");
  }
  for (const auto* hidden : {&actor_hidden, &critic_hidden}) {
    const std::string name = hidden == &actor_hidden ? "actor_hidden" : "critic_hidden";
    if (hidden->empty() || hidden->size() > 16)
      Bad(name, "must list 1 to 16 layer sizes", Join(*hidden));
    for (int h : *hidden) {
      if (h < 1 || h > 65536) Bad(name, "every size must be in [1, 65536]", Join(*hidden));
    }
  }
  const std::pair<const char*, double> rates[] = {
      {"actor_lr", actor_lr}, {"critic_lr", critic_lr}, {"alpha_lr", alpha_lr}};
  for (const auto& [name, value] : rates) {
    if (!(value > 0.0) || !std::isfinite(value)) Bad(name, "must be > 0", Str(value));
  }
  if (!(gamma >= 0.0 && gamma <= 1.0)) Bad("gamma", "must be in [0, 1]", Str(gamma));
  if (!(tau > 0.0 && tau <= 1.0)) Bad("tau", "must be in (0, 1]", Str(tau));
  if (batch_size < 1 || batch_size > 1 << 20)
    Bad("batch_size", "must be in [1, 2^20]", std::to_string(batch_size));
  if (!(initial_alpha > 0.0) || !std::isfinite(initial_alpha))
    Bad("initial_alpha", "must be > 0", Str(initial_alpha));
  if (!std::isfinite(target_entropy_per_dim))
    Bad("target_entropy_per_dim", "must be finite", Str(target_entropy_per_dim));
  if (!(log_std_min < log_std_max) || !std::isfinite(log_std_min) || !std::isfinite(log_std_max)) {
    Bad("log_std_min", "must be finite and < log_std_max",
        Str(log_std_min) + " vs " + Str(log_std_max));
  }
  if (policy_delay < 1) Bad("policy_delay", "must be >= 1", std::to_string(policy_delay));
  if (!(target_noise >= 0.0) || !std::isfinite(target_noise))
    Bad("target_noise", "must be >= 0", Str(target_noise));
  if (!(target_noise_clip >= 0.0) || !std::isfinite(target_noise_clip)) {
    Bad("target_noise_clip", "must be >= 0", Str(target_noise_clip));
  }
}

Agent::Agent(const AgentConfig& config, const char* algorithm, int observation_dim, int action_dim)
    : config_(config), observation_dim_(observation_dim), action_dim_(action_dim) {
  config_.algorithm = algorithm;
  config_.Validate();
  if (observation_dim < 1 || action_dim < 1) {
    throw std::invalid_argument("Agent: observation_dim and action_dim must be >= 1, got " +
                                std::to_string(observation_dim) + " and " +
                                std::to_string(action_dim));
  }
  batch_ = TransitionBatch<float>(observation_dim, action_dim, config.batch_size);
}

void Agent::SetLearningRateScale(double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    throw std::invalid_argument("Agent::SetLearningRateScale: must be > 0, got " + Str(scale));
  }
  learning_rate_scale_ = scale;
}

void Agent::SetUpdateThreads(int threads) {
  if (threads != 1 && threads != 2) {
    throw std::invalid_argument("Agent::SetUpdateThreads: must be 1 or 2, got " +
                                std::to_string(threads));
  }
}

Action Agent::Act(const Eigen::Ref<const Observation>& observation, bool deterministic, Rng& rng) {
  Action action(action_dim_);
  ActInto(observation, deterministic, rng, action);
  return action;
}

UpdateInfo Agent::Update(const ReplayBuffer& replay, Rng& rng) {
  if (policy_only_) {
    throw std::logic_error(config_.algorithm + " agent from a policy file (actor only) cannot be trained");
  }
  if (replay.observation_dim() != observation_dim_ || replay.action_dim() != action_dim_) {
    throw std::logic_error("Agent::Update: replay buffer dimensions differ from the agent's");
  }
  return UpdateFromReplay(replay, rng);
}

UpdateInfo Agent::UpdateFromReplay(const ReplayBuffer& replay, Rng& rng) {
  replay.Sample(rng, &batch_);
  return UpdateOnBatch(batch_, rng);
}

void Agent::ThrowDiverged(const char* what, double value) const {
  std::ostringstream msg;
  msg << config_.algorithm << " update step " << update_steps_ + 1 << ": " << what
      << " is not finite (" << value << "); training stopped, parameters left as before this step";
  throw DivergenceError(msg.str());
}

void Agent::WriteSection(BinaryWriter* out, const Metadata& metadata) const {
  WriteHeader(out, metadata);
  WriteState(out);
}

void Agent::WriteHeader(BinaryWriter* out, const Metadata& metadata) const {
  out->PutString("agent");
  WriteConfig(config_, out);
  out->PutI32(observation_dim_);
  out->PutI32(action_dim_);
  out->PutI64(update_steps_);
  out->PutF64(learning_rate_scale_);
  out->PutI64(static_cast<int64_t>(metadata.size()));
  for (const auto& [key, value] : metadata) {
    out->PutString(key);
    out->PutString(value);
  }
}

Metadata Agent::ReadSection(BinaryReader* in) { return ReadSectionAs(in, false); }

Metadata Agent::ReadSectionAs(BinaryReader* in, bool policy_only) {
  const SectionHeader h = ReadHeader(in);
  const AgentConfig& c = h.info.config;
  if (c.algorithm != config_.algorithm) {
    in->Fail("algorithm mismatch: the file holds a " + c.algorithm + " agent, this agent is " +
             config_.algorithm);
  }
  if (h.info.observation_dim != observation_dim_ || h.info.action_dim != action_dim_) {
    in->Fail("dimension mismatch: the file has observation_dim " +
             std::to_string(h.info.observation_dim) + ", action_dim " +
             std::to_string(h.info.action_dim) + "; this agent has " +
             std::to_string(observation_dim_) + ", " + std::to_string(action_dim_));
  }
  if (c.actor_hidden != config_.actor_hidden || c.critic_hidden != config_.critic_hidden) {
    in->Fail("hidden size mismatch: the file has actor " + Join(c.actor_hidden) + ", critic " +
             Join(c.critic_hidden) + "; this agent has actor " + Join(config_.actor_hidden) +
             ", critic " + Join(config_.critic_hidden));
  }
  if (policy_only) {
    ReadPolicyState(in);
  } else {
    ReadState(in);
  }
  policy_only_ = policy_only;
  update_steps_ = h.info.update_steps;
  learning_rate_scale_ = h.learning_rate_scale;
  return h.info.metadata;
}

void Agent::Save(const std::string& path, const Metadata& metadata) const {
  if (policy_only_) {
    throw CheckpointError(path + ": this agent was loaded from a policy file (actor only); "
                                 "it can only be saved with SavePolicy");
  }
  BinaryWriter out;
  out.PutU8(kAgentOnly);
  WriteSection(&out, metadata);
  WriteCheckpointFile(path, out.bytes());
}

void Agent::SavePolicy(const std::string& path, const Metadata& metadata) const {
  BinaryWriter out;
  out.PutU8(kPolicyOnly);
  WriteHeader(&out, metadata);
  WritePolicyState(&out);
  WriteCheckpointFile(path, out.bytes());
}

Metadata Agent::Load(const std::string& path) {
  const std::string payload = ReadCheckpointFile(path);
  BinaryReader in(&payload, path);
  return ReadSectionAs(&in, in.GetU8() == kPolicyOnly);
}

uint32_t Agent::StateChecksum() const {
  BinaryWriter out;
  WriteState(&out);
  return Crc32(out.bytes().data(), out.bytes().size());
}

std::unique_ptr<Agent> MakeAgent(const AgentConfig& config, int observation_dim, int action_dim,
                                 Rng& rng) {
  config.Validate();
  if (config.algorithm == "sac")
    return std::make_unique<SacAgent>(config, observation_dim, action_dim, rng);
  if (config.algorithm == "td3")
    return std::make_unique<Td3Agent>(config, observation_dim, action_dim, rng);
  return std::make_unique<DdpgAgent>(config, observation_dim, action_dim, rng);
}

namespace {

CheckpointInfo ParseInfo(const std::string& payload, const std::string& path) {
  BinaryReader in(&payload, path);
  const uint8_t kind = in.GetU8();
  if (kind > kPolicyOnly) in.Fail("corrupt checkpoint: unknown kind " + std::to_string(kind));
  CheckpointInfo info = ReadHeader(&in).info;
  info.has_trainer_state = kind == kWithTrainer;
  info.policy_only = kind == kPolicyOnly;
  return info;
}

// Networks plus batch workspaces LoadAgent allocates at most, in floats (64 Mi: a 2 x 256 agent
// at batch 128 needs about 0.3 Mi).
constexpr int64_t kMaxLoadedFloats = int64_t{1} << 26;

// Parameters of an MLP with these sizes, in 64 bits (no overflow for validated configs).
int64_t ParameterCount(int input, const std::vector<int>& hidden, int output) {
  int64_t total = 0;
  int prev = input;
  for (int h : hidden) {
    total += static_cast<int64_t>(prev) * h + h;
    prev = h;
  }
  return total + static_cast<int64_t>(prev) * output + output;
}

}  // namespace

CheckpointInfo ReadCheckpointInfo(const std::string& path) {
  return ParseInfo(ReadCheckpointFile(path), path);
}

std::unique_ptr<Agent> LoadAgent(const std::string& path, Metadata* metadata) {
  const std::string payload = ReadCheckpointFile(path);
  const CheckpointInfo info = ParseInfo(payload, path);
  // Refuse sizes the file cannot hold before allocating the networks.
  const int o = info.observation_dim, a = info.action_dim;
  const int64_t needed = ParameterCount(o, info.config.actor_hidden, 2 * a) +
                         (info.policy_only ? 0 : ParameterCount(o + a, info.config.critic_hidden, 1));
  if (needed > static_cast<int64_t>(payload.size() / sizeof(float))) {
    throw CheckpointError(path + ": corrupt checkpoint: network sizes exceed the file size");
  }
  // A policy file holds no critic, and no file holds the batch workspaces, so those sizes are
  // not bounded by the file: bound what MakeAgent allocates (a 434-byte policy file with
  // critic_hidden [10756] and batch_size 62980 asked for gigabytes).
  int64_t widths = 2 * (o + a);
  for (const auto* hidden : {&info.config.actor_hidden, &info.config.critic_hidden}) {
    for (const int h : *hidden) widths += h;
  }
  const int64_t allocated = ParameterCount(o, info.config.actor_hidden, 2 * a) +
                            ParameterCount(o + a, info.config.critic_hidden, 1) +
                            static_cast<int64_t>(info.config.batch_size) * widths;
  if (allocated > kMaxLoadedFloats) {
    throw CheckpointError(path + ": corrupt checkpoint: network and batch sizes need " +
                          std::to_string(allocated) + " floats, more than " +
                          std::to_string(kMaxLoadedFloats));
  }
  Rng rng(0);
  auto agent = MakeAgent(info.config, o, a, rng);
  BinaryReader in(&payload, path);
  in.GetU8();
  const Metadata m = agent->ReadSectionAs(&in, info.policy_only);
  if (metadata != nullptr) *metadata = m;
  return agent;
}

void ExportPolicy(const std::string& checkpoint_path, const std::string& policy_path) {
  Metadata metadata;
  const std::unique_ptr<Agent> agent = LoadAgent(checkpoint_path, &metadata);
  agent->SavePolicy(policy_path, metadata);
}

}  // namespace uavnav::policy
