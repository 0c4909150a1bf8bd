#include "uavnav/hybrid/episode_info.h"

#include <cstdio>

namespace uavnav::hybrid {

const core::EnumNames<Outcome>& OutcomeNames() {
  static const core::EnumNames<Outcome> names{{Outcome::kRunning, "running"},
                                              {Outcome::kSuccess, "success"},
                                              {Outcome::kCollision, "collision"},
                                              {Outcome::kTimeout, "timeout"}};
  return names;
}

std::string ToString(Outcome outcome) { return OutcomeNames().ToString(outcome); }

std::string EpisodeCsvHeader() {
  return "method,episode_seed,outcome,steps,return,path_length,time,min_clearance,"
         "safety_violated,interventions,supervised_steps,final_x,final_y,final_z,"
         "final_goal_distance,start_x,start_y,start_z,goal_x,goal_y,goal_z\n";
}

std::string EpisodeCsvRow(const std::string& method, const EpisodeInfo& e) {
  char row[640];
  std::snprintf(row, sizeof(row),
                "%s,%llu,%s,%d,%.6g,%.6g,%.6g,%.6g,%d,%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,"
                "%.4f,%.4f\n",
                method.c_str(), static_cast<unsigned long long>(e.seed), ToString(e.outcome).c_str(),
                e.steps, e.episode_return, e.path_length_m, e.time_s, e.min_clearance_m,
                static_cast<int>(e.safety_violated), e.supervisor_interventions, e.supervised_steps,
                e.final_position[0], e.final_position[1], e.final_position[2],
                e.final_goal_distance_m, e.start[0], e.start[1], e.start[2], e.goal[0], e.goal[1],
                e.goal[2]);
  return row;
}

}  // namespace uavnav::hybrid
