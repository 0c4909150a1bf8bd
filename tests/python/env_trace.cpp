// The C++ side of the Python equality test: flies UavNavEnv (optionally supervised) on a fixed
// action sequence and prints every step exactly (hex floats), for comparison with
// uavnav.UavNavEnv step for step.
//
// Usage: uavnav_env_trace SCENARIO ENV_YAML|- SUPERVISOR_YAML|- FIRST_SEED EPISODES ACTIONS_FILE
// ACTIONS_FILE: one action a line, three numbers; the sequence restarts with every episode.
// Output, one line a step: "seed step reward terminated truncated supervised maneuver obs..."
// (obs, reward as %a; maneuver -1 when the supervisor did not fly), after a line per reset:
// "reset seed obs...".
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/simulated_flight.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace {

void PrintObservation(const uavnav::policy::Observation& obs) {
  for (int i = 0; i < obs.size(); ++i) std::printf(" %a", static_cast<double>(obs[i]));
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace uavnav;
  if (argc != 7) {
    std::cerr << "usage: uavnav_env_trace SCENARIO ENV|- SUPERVISOR|- FIRST_SEED EPISODES ACTIONS\n";
    return 2;
  }
  try {
    auto scenario =
        std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(argv[1]));
    const hybrid::EnvConfig config =
        std::string(argv[2]) == "-" ? hybrid::EnvConfig{} : hybrid::LoadEnvConfig(argv[2]);
    std::unique_ptr<hybrid::SafetySupervisor> supervisor;
    if (std::string(argv[3]) != "-") {
      supervisor = std::make_unique<hybrid::SafetySupervisor>(hybrid::LoadSupervisorConfig(argv[3]));
    }
    const uint64_t first_seed = std::stoull(argv[4]);
    const int episodes = std::stoi(argv[5]);
    std::vector<policy::Action> actions;
    std::ifstream in(argv[6]);
    for (float x, y, z; in >> x >> y >> z;) {
      policy::Action a(3);
      a << x, y, z;
      actions.push_back(a);
    }
    if (actions.empty()) throw std::invalid_argument(std::string(argv[6]) + ": no actions");

    hybrid::UavNavEnv env(scenario, config);
    for (int e = 0; e < episodes; ++e) {
      const uint64_t seed = first_seed + static_cast<uint64_t>(e);
      std::printf("reset %llu", static_cast<unsigned long long>(seed));
      PrintObservation(env.Reset(seed));
      if (supervisor) supervisor->Reset();
      for (size_t k = 0; env.running(); ++k) {
        const policy::Action& a = actions[k % actions.size()];
        hybrid::SupervisorDecision decision;
        const policy::StepResult r = supervisor ? hybrid::SupervisedStep(env, *supervisor, a, &decision) : env.Step(a);
        std::printf("%llu %zu %a %d %d %d %d", static_cast<unsigned long long>(seed), k, r.reward,
                    r.terminated, r.truncated, decision.supervising(),
                    decision.supervising() ? static_cast<int>(decision.maneuver) : -1);
        PrintObservation(r.observation);
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "uavnav_env_trace: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
