#include "eval_report.h"

#include <cstdio>

#include "cli_util.h"
#include "uavnav/core/atomic_file.h"
#include "uavnav/experiments/benchmark.h"
#include "uavnav/experiments/eval_run.h"

namespace uavnav::apps {
namespace {

std::string Rate(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f %%", 100.0 * x);
  return buffer;
}

}  // namespace

void PrintEvaluation(const experiments::EvalShard& run, const experiments::EvaluationResult& result,
                     bool json) {
  if (json) {
    PrintJson(experiments::EvalSummaryJson(run, result));
    return;
  }
  const experiments::Metrics& m = result.metrics;
  std::printf("%s on %s, %d episodes from seed %llu\n", run.method.c_str(), run.scenario_name.c_str(),
              m.episodes, static_cast<unsigned long long>(run.seed));
  std::printf("  success %s   collision %s   timeout %s   safety violation %s\n",
              Rate(m.success_rate).c_str(), Rate(m.collision_rate).c_str(),
              Rate(m.timeout_rate).c_str(), Rate(m.safety_violation_rate).c_str());
  std::printf("  mean return %.1f   path %.1f m (ratio to reference %.3f)   time to goal %.1f s\n",
              m.mean_return, m.mean_path_length, m.path_length_ratio, m.mean_time_to_goal);
  std::printf("  min clearance: mean %.2f m, p5 %.2f m, min %.2f m\n", m.min_clearance.mean,
              m.min_clearance.p5, m.min_clearance.min);
  std::printf("  interventions/episode %.2f   supervised steps %.2f %%   %.4f ms/step\n",
              m.interventions_per_episode, 100 * m.supervised_step_fraction, m.ms_per_step);
  if (run.supervisor) {
    const hybrid::SupervisorStats& s = result.supervisor;
    std::printf("  supervisor: %d interventions, %d fallbacks; steps per maneuver:", s.interventions,
                s.fallbacks);
    for (int k = 0; k < hybrid::kNumManeuvers; ++k) {
      std::printf(" %s %d", hybrid::ToString(static_cast<hybrid::Maneuver>(k)).c_str(),
                  s.maneuver_steps[k]);
    }
    std::printf("\n");
  }
}

void RequireOutputFolder(const std::string& flag, const std::string& path) {
  core::RequireFolderFor(path, "command line", flag);
}

}  // namespace uavnav::apps
