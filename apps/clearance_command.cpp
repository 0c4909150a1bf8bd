#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "cli_util.h"
#include "uavnav/planning/layout_path_check.h"
#include "commands.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/experiments/eval_run.h"
#include "uavnav/geometry/world.h"

namespace uavnav::apps {

void AddClearanceCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("clearance", "Clearance and nearest point of every obstacle for a sphere at a point and time");
  cmd->footer("Clearance from a sphere at a point to every obstacle at a time: surface-to-surface\n"
      "distance (negative depth when overlapping) and the nearest point on each obstacle.\n"
      "Without --seed every obstacle of the file is present with the file's phases (0 unless\n"
      "the file sets 'phase'); with --seed, that episode's active subset and phases.");
  struct Args {
    std::string scenario, point;
    double time = 0.0, radius = 0.0;
    long long seed = -1;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  args->scenario = experiments::EvalOptions{}.scenario;
  auto* scenario_option =
      AddDefaultFileOption(cmd, "--scenario", &args->scenario, "Scenario YAML file");
  cmd->add_option("--time", args->time, "Time in seconds")->required();
  cmd->add_option("--point", args->point, "Sphere centre as x,y,z in metres")->required();
  cmd->add_option("--radius", args->radius, "Sphere radius in metres (default 0: a point)");
  cmd->add_option("--seed", args->seed, "Episode seed (>= 0): active subset and phases");
  cmd->add_flag("--json", args->json, "Print JSON instead of a table");
  cmd->callback([args, scenario_option] {
    const Eigen::Vector3d p = ParsePoint("--point", args->point);
    UseDefaultFile(scenario_option, &args->scenario);
    if (!std::isfinite(args->time)) {
      throw geometry::ConfigError("command line", "--time", "must be finite");
    }
    std::shared_ptr<const geometry::Scenario> scenario =
        std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(args->scenario));
    geometry::EpisodeSample sample;
    if (args->seed >= 0) {
      sample = geometry::SampleEpisode(*scenario, static_cast<uint64_t>(args->seed),
                                       planning::MakeLayoutPathCheck());
      if (sample.layout) scenario = sample.layout;  // a generator: the seed's layout
    }
    geometry::World world(scenario, args->radius);
    if (args->seed >= 0) world.SetEpisode(sample);
    world.SetTime(args->time);
    std::vector<geometry::ObstacleClearance> clearances;
    world.Clearances(p, &clearances);
    double min_clearance = std::numeric_limits<double>::infinity();
    for (const auto& c : clearances) min_clearance = std::min(min_clearance, c.distance_m);

    if (args->json) {
      Json out;
      out["time"] = args->time;
      out["point"] = ToJson(p);
      out["radius"] = args->radius;
      out["min_clearance"] = clearances.empty() ? Json(nullptr) : Json(min_clearance);
      out["obstacles"] = Json::array();
      for (const auto& c : clearances) {
        const auto& o = scenario->obstacles()[c.obstacle];
        out["obstacles"].push_back({{"name", o.name},
                                    {"shape", geometry::ToString(o.shape.type)},
                                    {"clearance", c.distance_m},
                                    {"nearest_point", ToJson(c.nearest_point)}});
      }
      PrintJson(out);
      return;
    }
    std::printf("t = %g s, point [%g %g %g], radius %g m: min clearance %.4f m\n", args->time,
                p.x(), p.y(), p.z(), args->radius, min_clearance);
    std::printf("  %-12s %-8s %12s   %s\n", "obstacle", "shape", "clearance m", "nearest point");
    for (const auto& c : clearances) {
      const auto& o = scenario->obstacles()[c.obstacle];
      std::printf("  %-12s %-8s %12.4f   [%.3f %.3f %.3f]\n", o.name.c_str(),
                  geometry::ToString(o.shape.type).c_str(), c.distance_m, c.nearest_point.x(),
                  c.nearest_point.y(), c.nearest_point.z());
    }
  });
}

}  // namespace uavnav::apps
