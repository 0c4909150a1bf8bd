// The C++ side of the export tests: flies a checkpoint's deterministic policy in its env and
// writes observations met on the way with the library's action for each, for comparison with
// the ONNX model in OpenCV and the C header (tests/export/check_export.py).
//
// Usage: uavnav_export_trace CHECKPOINT SCENARIO ENV_YAML COUNT OUT
// Flies episodes with seeds 1000000, 1000001, ... (eval's first test episodes), no supervisor,
// and keeps every 3rd decision until COUNT are kept. OUT: a line "OBS_DIM ACTION_DIM COUNT",
// then a line per decision: the observation's floats, then the action's, each printed with 9
// significant digits (which reads back as the same float). Prints how many episodes it flew.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/checkpoint_env.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/uav_nav_env.h"
#include "uavnav/policy/agent.h"

int main(int argc, char** argv) {
  using namespace uavnav;
  if (argc != 6) {
    std::cerr << "usage: uavnav_export_trace CHECKPOINT SCENARIO ENV_YAML COUNT OUT\n";
    return 2;
  }
  try {
    policy::Metadata metadata;
    const std::unique_ptr<policy::Agent> agent = policy::LoadAgent(argv[1], &metadata);
    auto scenario =
        std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(argv[2]));
    // As eval flies a checkpoint: the env file, then the checkpoint's recorded env settings.
    const hybrid::EnvConfig config =
        hybrid::ApplyEnvMetadata(hybrid::LoadEnvConfig(argv[3]), metadata);
    const int count = std::stoi(argv[4]);
    hybrid::UavNavEnv env(scenario, config);
    if (env.observation_dim() != agent->observation_dim()) {
      throw std::invalid_argument(std::string(argv[1]) + ": observation of " +
                                  std::to_string(agent->observation_dim()) + ", the env's has " +
                                  std::to_string(env.observation_dim()));
    }
    FILE* out = std::fopen(argv[5], "w");
    if (out == nullptr) throw std::runtime_error(std::string(argv[5]) + ": cannot open");
    std::fprintf(out, "%d %d %d\n", agent->observation_dim(), agent->action_dim(), count);
    policy::Rng rng(0);  // unused: deterministic actions draw nothing
    int kept = 0, decision = 0, episodes = 0;
    for (uint64_t seed = 1000000; kept < count; ++seed, ++episodes) {
      policy::Observation observation = env.Reset(seed);
      for (bool done = false; !done && kept < count; ++decision) {
        const policy::Action action = agent->Act(observation, true, rng);
        if (decision % 3 == 0) {
          for (int i = 0; i < observation.size(); ++i) std::fprintf(out, "%.9g ", observation[i]);
          for (int i = 0; i < action.size(); ++i)
            std::fprintf(out, i + 1 < action.size() ? "%.9g " : "%.9g\n", action[i]);
          ++kept;
        }
        const policy::StepResult step = env.Step(action);
        observation = step.observation;
        done = step.terminated || step.truncated;
      }
    }
    if (std::fclose(out) != 0) throw std::runtime_error(std::string(argv[5]) + ": write failed");
    std::printf("%d observations of %d decisions in %d episodes\n", kept, decision, episodes);
  } catch (const std::exception& e) {
    std::cerr << "uavnav_export_trace: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
