#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "cli_util.h"
#include "commands.h"
#include "uavnav/geometry/scene_summary.h"

namespace uavnav::apps {

void AddSceneCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("scene", "Validate a scenario file and summarise it");
  auto scenario_path = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("--scenario", *scenario_path, "Scenario YAML file")->required();
  cmd->add_flag("--json", *json, "Print JSON instead of a table");
  cmd->callback([scenario_path, json] {
    const geometry::Scenario scenario = geometry::Scenario::LoadFile(*scenario_path);
    const geometry::SceneSummary summary = geometry::Summarize(scenario);
    if (*json) {
      Json out;
      out["name"] = summary.name;
      out["bounds"] = {{"min", ToJson(scenario.bounds_min())}, {"max", ToJson(scenario.bounds_max())}};
      out["min_altitude"] = scenario.min_altitude();
      out["start"] = ToJson(scenario.start());
      out["goal"] = ToJson(scenario.goal());
      out["straight_line_length"] = summary.straight_line_length_m;
      out["static_count"] = scenario.num_static();
      out["dynamic_count"] = scenario.num_dynamic();
      out["active_dynamic_per_episode"] = scenario.active_dynamic_count();
      out["random_phase"] = scenario.episode().random_phase;
      out["obstacles"] = Json::array();
      for (const auto& o : summary.obstacles) {
        out["obstacles"].push_back({{"name", o.name},
                                    {"dynamic", o.dynamic},
                                    {"shape", o.shape},
                                    {"trajectory", o.trajectory},
                                    {"bounding_radius", o.bounding_radius_m},
                                    {"period", o.period_s},
                                    {"max_speed", o.max_speed_m_s},
                                    {"min_distance_to_line", o.min_distance_to_line_m},
                                    {"min_start_clearance", o.min_start_clearance_m},
                                    {"min_goal_clearance", o.min_goal_clearance_m}});
      }
      PrintJson(out);
      return;
    }
    std::printf("scenario %s (%s)\n", summary.name.c_str(), scenario.source().c_str());
    std::printf("  bounds [%g %g %g] - [%g %g %g] m, min altitude %g m\n",
                scenario.bounds_min().x(), scenario.bounds_min().y(), scenario.bounds_min().z(),
                scenario.bounds_max().x(), scenario.bounds_max().y(), scenario.bounds_max().z(),
                scenario.min_altitude());
    std::printf("  start [%g %g %g] -> goal [%g %g %g], straight line %.2f m\n",
                scenario.start().x(), scenario.start().y(), scenario.start().z(),
                scenario.goal().x(), scenario.goal().y(), scenario.goal().z(),
                summary.straight_line_length_m);
    std::printf("  %d static, %d dynamic (%d active per episode, %s phases)\n\n",
                scenario.num_static(), scenario.num_dynamic(), scenario.active_dynamic_count(),
                scenario.episode().random_phase ? "random" : "file");
    std::printf("  %-12s %-8s %-10s %8s %8s %9s %9s %9s %9s\n", "obstacle", "shape", "motion",
                "period s", "v max", "to line", "start cl", "goal cl", "bound r");
    for (const auto& o : summary.obstacles) {
      std::printf("  %-12s %-8s %-10s %8.1f %8.2f %9.2f %9.2f %9.2f %9.2f\n", o.name.c_str(),
                  o.shape.c_str(), o.trajectory.c_str(), o.period_s, o.max_speed_m_s,
                  o.min_distance_to_line_m, o.min_start_clearance_m, o.min_goal_clearance_m,
                  o.bounding_radius_m);
    }
    std::printf("\n  'to line': closest approach of the centre to the straight start-goal segment;\n"
                "  'start cl'/'goal cl': smallest clearance of start/goal to the obstacle surface\n"
                "  over one period (all values in m, m/s).\n");
  });
}

}  // namespace uavnav::apps
