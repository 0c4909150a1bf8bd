#pragma once
// Private helpers shared by the agents' checkpoint code (not installed).

#include <stdexcept>
#include <string>

#include "uavnav/policy/actor_network.h"
#include "uavnav/policy/adam.h"
#include "uavnav/policy/checkpoint.h"
#include "uavnav/policy/environment.h"
#include "uavnav/policy/mlp.h"

namespace uavnav::policy {

inline void WriteNetwork(const Mlp<float>& net, const std::string& name, BinaryWriter* out) {
  out->PutString(name);
  out->PutVector(net.parameters());
}

inline void ReadNetwork(Mlp<float>* net, const std::string& name, BinaryReader* in) {
  if (in->GetString() != name) in->Fail("corrupt checkpoint: network '" + name + "' expected");
  in->GetVectorInto(&net->parameters(), name + " parameters");
}

// The layers of `net`, its last layer cut to its first `output_rows` rows (SAC: the mean head).
inline ActorNetwork ActorNetworkOf(const Mlp<float>& net, int output_rows) {
  ActorNetwork actor;
  for (int l = 0; l < net.num_layers(); ++l) {
    const bool last = l + 1 == net.num_layers();
    const auto w = net.weight(l);
    const auto b = net.bias(l);
    const Eigen::Index rows = last ? output_rows : w.rows();
    actor.layers.push_back({w.topRows(rows), b.head(rows)});
  }
  return actor;
}

inline void WriteAdam(const Adam<float>& adam, BinaryWriter* out) {
  out->PutI64(adam.steps());
  out->PutVector(adam.m());
  out->PutVector(adam.v());
}

inline void ReadAdam(Adam<float>* adam, const std::string& name, BinaryReader* in) {
  const int64_t steps = in->GetI64();
  if (steps < 0) in->Fail("corrupt checkpoint: negative " + name + " step count");
  in->GetVectorInto(&adam->m(), name + " first moments");
  in->GetVectorInto(&adam->v(), name + " second moments");
  adam->set_steps(steps);
}

inline void CheckActSizes(const Eigen::Ref<const Observation>& observation,
                          const Eigen::Ref<Action>& action, int observation_dim, int action_dim) {
  if (observation.size() != observation_dim || action.size() != action_dim) {
    throw std::invalid_argument(
        "Agent::Act: expected an observation of size " + std::to_string(observation_dim) +
        " and an action of size " + std::to_string(action_dim) + ", got " +
        std::to_string(observation.size()) + " and " + std::to_string(action.size()));
  }
}

}  // namespace uavnav::policy
