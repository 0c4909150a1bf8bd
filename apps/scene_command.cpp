#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_util.h"
#include "commands.h"
#include "uavnav/core/atomic_file.h"
#include "uavnav/experiments/benchmark.h"
#include "uavnav/experiments/eval_run.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/geometry/map_file.h"
#include "uavnav/geometry/scene_summary.h"
#include "uavnav/planning/layout_path_check.h"

namespace uavnav::apps {

void AddSceneCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("scene", "Validate a scenario file and summarise it");
  cmd->footer(
      "With --seed N, the episode N: for a scenario with a layout: section, the layout it flies\n"
      "(layout index N / episodes_per_layout; the same layout as in eval and training), and\n"
      "which moving obstacles are active with which phases. --export G.yaml writes that layout\n"
      "as a fixed scenario file that loads back to the same obstacles.");
  auto scenario_path = std::make_shared<std::string>(experiments::EvalOptions{}.scenario);
  auto json = std::make_shared<bool>(false);
  auto seed = std::make_shared<std::optional<long long>>();
  auto export_path = std::make_shared<std::string>();
  auto* scenario_option =
      AddDefaultFileOption(cmd, "--scenario", scenario_path.get(), "Scenario YAML file");
  cmd->add_option("--seed", *seed, "Episode seed: show the layout (and episode draw) it flies");
  cmd->add_option("--export", *export_path,
                  "Write the layout of --seed (default 0) as a fixed scenario YAML file");
  cmd->add_flag("--json", *json, "Print JSON instead of a table");
  cmd->callback([scenario_path, scenario_option, json, seed, export_path] {
    UseDefaultFile(scenario_option, scenario_path.get());
    if (!export_path->empty() &&
        !std::filesystem::is_directory(std::filesystem::absolute(*export_path).parent_path())) {
      throw geometry::ConfigError("command line", "--export",
                                  "no folder to write '" + *export_path + "' into");
    }
    const auto file =
        std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(*scenario_path));
    if (seed->has_value() && **seed < 0) {
      throw geometry::ConfigError("command line", "--seed",
                                  "must be >= 0, got " + std::to_string(**seed));
    }
    const bool draw = seed->has_value() || !export_path->empty();
    const uint64_t episode_seed = seed->has_value() ? static_cast<uint64_t>(**seed) : 0;
    geometry::EpisodeSample sample;
    std::shared_ptr<const geometry::Scenario> shown = file;
    if (draw) {
      sample = geometry::SampleEpisode(*file, episode_seed, planning::MakeLayoutPathCheck());
      if (sample.layout) shown = sample.layout;
    }
    const geometry::Scenario& scenario = *shown;
    if (!export_path->empty()) {
      core::WriteFileAtomically(*export_path, geometry::ScenarioToYaml(scenario));
    }
    const geometry::SceneSummary summary = geometry::Summarize(scenario);
    // A map file's obstacles are summarised per map, not one by one (thousands of them).
    std::vector<char> from_map(scenario.obstacles().size(), 0);
    for (const geometry::ScenarioMapFile& m : scenario.map_files()) {
      std::fill(from_map.begin() + m.first_obstacle,
                from_map.begin() + m.first_obstacle + m.summary.obstacles, 1);
    }
    if (*json) {
      Json out;
      out["name"] = summary.name;
      out["layout"] =
          file->has_layout() ? (draw ? Json("generated") : Json("generator")) : Json("fixed");
      if (draw) {
        out["seed"] = episode_seed;
        out["layout_index"] = sample.layout_index;
        out["active_dynamic"] = Json::array();
        for (int j : sample.active_dynamic) {
          out["active_dynamic"].push_back(scenario.obstacles()[scenario.dynamic_index(j)].name);
        }
        out["phases"] = sample.phase_s;
      }
      out["bounds"] = {{"min", ToJson(scenario.bounds_min())},
                       {"max", ToJson(scenario.bounds_max())}};
      out["min_altitude"] = scenario.min_altitude();
      out["start"] = ToJson(scenario.start());
      out["goal"] = ToJson(scenario.goal());
      out["straight_line_length"] = summary.straight_line_length_m;
      out["static_count"] = scenario.num_static();
      out["dynamic_count"] = scenario.num_dynamic();
      out["active_dynamic_per_episode"] = scenario.active_dynamic_count();
      out["random_phase"] = scenario.episode().random_phase;
      out["maps"] = Json::array();
      for (const geometry::ScenarioMapFile& m : scenario.map_files()) {
        const geometry::MapFileSummary& ms = m.summary;
        Json jm = {{"file", ms.file},
                   {"path", m.spec.path},
                   {"name", m.spec.name},
                   {"kind", geometry::ToString(ms.kind)},
                   {"obstacles", ms.obstacles},
                   {"first_obstacle", m.first_obstacle},
                   {"bounds", {{"min", ToJson(ms.bounds_min_m)}, {"max", ToJson(ms.bounds_max_m)}}},
                   {"load_seconds", ms.load_seconds}};
        if (ms.kind == geometry::MapFileKind::kOctomap) {
          jm["voxels"] = ms.voxels;
          jm["leaves"] = ms.leaves;
          jm["boxes"] = ms.boxes;
          jm["dropped_voxels"] = ms.dropped_voxels;
          jm["resolution"] = ms.resolution_m;
        } else {
          jm["triangles"] = ms.triangles;
          jm["vertices"] = ms.vertices;
        }
        out["maps"].push_back(std::move(jm));
      }
      out["obstacles"] = Json::array();
      for (size_t k = 0; k < summary.obstacles.size(); ++k) {
        if (from_map[k]) continue;
        const auto& o = summary.obstacles[k];
        out["obstacles"].push_back({{"name", o.name},
                                    {"dynamic", o.dynamic},
                                    {"shape", o.shape},
                                    {"trajectory", o.trajectory},
                                    {"bounding_radius", o.bounding_radius_m},
                                    {"period", o.period_s},
                                    {"max_speed", o.max_speed_mps},
                                    {"min_distance_to_line", o.min_distance_to_line_m},
                                    {"min_start_clearance", o.min_start_clearance_m},
                                    {"min_goal_clearance", o.min_goal_clearance_m}});
      }
      PrintJson(out);
      return;
    }
    std::printf("scenario %s (%s)\n", summary.name.c_str(), scenario.source().c_str());
    if (file->has_layout() && !draw) {
      std::printf(
          "  a layout generator: the obstacles below are the file's fixed ones; give --seed N\n"
          "  to see the layout episode N flies\n");
    }
    if (draw) {
      std::printf("  episode seed %llu: layout index %llu, active moving obstacles:",
                  static_cast<unsigned long long>(episode_seed),
                  static_cast<unsigned long long>(sample.layout_index));
      for (int j : sample.active_dynamic) {
        std::printf(" %s", scenario.obstacles()[scenario.dynamic_index(j)].name.c_str());
      }
      std::printf("\n");
    }
    if (!export_path->empty()) std::printf("  written to %s\n", export_path->c_str());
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
    for (const geometry::ScenarioMapFile& m : scenario.map_files()) {
      const geometry::MapFileSummary& ms = m.summary;
      if (ms.kind == geometry::MapFileKind::kOctomap) {
        std::printf("  map %s: %s, octomap, %lld occupied voxels (%lld leaves, resolution %g m) "
                    "-> %lld boxes in %d chunks\n",
                    m.spec.name.c_str(), ms.file.c_str(), ms.voxels, ms.leaves, ms.resolution_m,
                    ms.boxes, ms.obstacles);
        if (m.spec.drop_isolated_voxels) {
          std::printf("    %lld isolated voxels dropped\n", ms.dropped_voxels);
        }
      } else {
        std::printf("  map %s: %s, mesh, %lld triangles, %lld vertices -> %d chunks\n",
                    m.spec.name.c_str(), ms.file.c_str(), ms.triangles, ms.vertices, ms.obstacles);
      }
      std::printf("    bounds [%g %g %g] - [%g %g %g] m, loaded in %.3f s\n", ms.bounds_min_m.x(),
                  ms.bounds_min_m.y(), ms.bounds_min_m.z(), ms.bounds_max_m.x(),
                  ms.bounds_max_m.y(), ms.bounds_max_m.z(), ms.load_seconds);
    }
    if (!scenario.map_files().empty()) std::printf("\n");
    std::printf("  %-12s %-8s %-10s %8s %8s %9s %9s %9s %9s\n", "obstacle", "shape", "motion",
                "period s", "v max", "to line", "start cl", "goal cl", "bound r");
    for (size_t k = 0; k < summary.obstacles.size(); ++k) {
      if (from_map[k]) continue;
      const auto& o = summary.obstacles[k];
      std::printf("  %-12s %-8s %-10s %8.1f %8.2f %9.2f %9.2f %9.2f %9.2f\n", o.name.c_str(),
                  o.shape.c_str(), o.trajectory.c_str(), o.period_s, o.max_speed_mps,
                  o.min_distance_to_line_m, o.min_start_clearance_m, o.min_goal_clearance_m,
                  o.bounding_radius_m);
    }
    std::printf(
        "\n  'to line': closest approach of the centre to the straight start-goal segment;\n"
        "  'start cl'/'goal cl': smallest clearance of start/goal to the obstacle surface\n"
        "  over one period (all values in m, m/s).\n");
  });
}

}  // namespace uavnav::apps
