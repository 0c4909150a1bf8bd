// Scenario and config loading, World clearances, the planner, and the library calls of the CLI's
// eval, bench and train subcommands.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "conversions.h"
#include "uavnav/core/yaml_reader.h"
#include "uavnav/experiments/benchmark.h"
#include "uavnav/experiments/eval_run.h"
#include "uavnav/experiments/evaluation.h"
#include "uavnav/experiments/training.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/geometry/world.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/supervisor_config.h"
#include "uavnav/planning/layout_path_check.h"
#include "uavnav/planning/reference_planner.h"
#include "uavnav/policy/agent.h"

namespace uavnav::python {
namespace {

using geometry::Scenario;
using ScenarioPtr = std::shared_ptr<Scenario>;

py::array_t<double> ToArray(const Eigen::Vector3d& v) {
  py::array_t<double> out(3);
  for (int i = 0; i < 3; ++i) out.mutable_data()[i] = v[i];
  return out;
}

/** A finite (3,) point, or a batch (n, 3), as rows. */
std::vector<Eigen::Vector3d> ReadPoints(py::handle object, bool* batched) {
  const py::array_t<double, py::array::c_style> a = AsFloat64Array(object, "point");
  *batched = a.ndim() == 2;
  if (!((a.ndim() == 1 && a.shape(0) == 3) || (a.ndim() == 2 && a.shape(1) == 3))) {
    throw py::value_error("point: expected shape (3,) or (n, 3), got " + ShapeText(a));
  }
  const py::ssize_t rows = *batched ? a.shape(0) : 1;
  std::vector<Eigen::Vector3d> points(rows);
  for (py::ssize_t r = 0; r < rows; ++r) {
    points[r] = Eigen::Vector3d(a.data()[3 * r], a.data()[3 * r + 1], a.data()[3 * r + 2]);
    if (!points[r].allFinite()) throw py::value_error("point: has a non-finite entry");
  }
  return points;
}

void CheckFinite(double x, const char* what) {
  if (!std::isfinite(x)) throw py::value_error(std::string(what) + ": must be finite, got " + std::to_string(x));
}

/**
 * The obstacles of a scenario at a time, for clearance queries. Every obstacle of the file at its
 * phase (like `uavnav clearance`), or episode `seed`'s active subset and phases.
 */
class PyWorld {
 public:
  PyWorld(ScenarioPtr scenario, std::optional<uint64_t> seed)
      : scenario_(std::move(scenario)), sample_(Sample(*scenario_, seed)) {
    // A generator scenario's episode flies its generated layout: the world and the names are
    // the layout's (as in UavNavEnv::Reset), not the file's (which holds only fixed obstacles).
    if (sample_.layout) scenario_ = sample_.layout;
  }

  py::object Clearance(py::handle point, double radius, double t) {
    bool batched = false;
    const std::vector<Eigen::Vector3d> points = ReadPoints(point, &batched);
    geometry::World& world = At(radius, t);
    if (!batched) return py::float_(world.MinClearance(points[0]));
    py::array_t<double> out(static_cast<py::ssize_t>(points.size()));
    for (size_t i = 0; i < points.size(); ++i) out.mutable_data()[i] = world.MinClearance(points[i]);
    return std::move(out);
  }

  py::list Clearances(py::handle point, double radius, double t) {
    bool batched = false;
    const std::vector<Eigen::Vector3d> points = ReadPoints(point, &batched);
    if (batched) throw py::value_error("point: clearances() takes one point of shape (3,)");
    geometry::World& world = At(radius, t);
    std::vector<geometry::ObstacleClearance> clearances;
    world.Clearances(points[0], &clearances);
    py::list out;
    for (const geometry::ObstacleClearance& c : clearances) {
      const geometry::Obstacle& o = scenario_->obstacles()[c.obstacle];
      py::dict d;
      d["name"] = o.name;
      d["shape"] = geometry::ToString(o.shape.type);
      d["dynamic"] = o.dynamic;
      d["clearance"] = c.distance_m;
      d["nearest_point"] = ToArray(c.nearest_point);
      out.append(d);
    }
    return out;
  }

  py::array_t<double> Positions(double t) { return ObstaclePositions(At(0.0, t)); }

  std::vector<std::string> ActiveNames() {
    std::vector<std::string> names;
    for (int i : At(0.0, 0.0).active()) names.push_back(scenario_->obstacles()[i].name);
    return names;
  }

 private:
  static geometry::EpisodeSample Sample(const geometry::Scenario& scenario,
                                        std::optional<uint64_t> seed) {
    if (!seed) {
      if (scenario.has_layout()) {
        throw py::value_error("World: scenario '" + scenario.name() +
                              "' generates its layouts: pass seed= (an episode seed) to pick one");
      }
      return geometry::AllObstaclesSample(scenario);
    }
    return geometry::SampleEpisode(scenario, *seed, planning::MakeLayoutPathCheck());
  }

  // The world for a UAV sphere of `radius` (FCL geometry is built per radius) at time t.
  geometry::World& At(double radius, double t) {
    CheckFinite(t, "t");
    CheckFinite(radius, "radius");
    auto it = worlds_.find(radius);
    if (it == worlds_.end()) {
      geometry::World world(scenario_, radius);  // throws ConfigError for radius < 0
      world.SetEpisode(sample_);
      it = worlds_.emplace(radius, std::move(world)).first;
    }
    it->second.SetTime(t);
    return it->second;
  }

  std::shared_ptr<const Scenario> scenario_;
  geometry::EpisodeSample sample_;
  std::map<double, geometry::World> worlds_;
};

double NumberOrNan(double x) { return x; }

py::dict Plan(const ScenarioPtr& scenario, const std::string& planner, double time_s, uint32_t seed,
              int64_t max_iterations, double safety_distance, double uav_radius,
              bool monotone_altitude) {
  planning::PlannerConfig config;
  config.planner = planning::ParsePlannerType(planner, "plan", "planner");
  config.time_limit_s = time_s;
  config.seed = seed;
  config.max_iterations = max_iterations;
  config.safety_distance_m = safety_distance;
  config.uav_radius_m = uav_radius;
  config.monotone_altitude = monotone_altitude;
  const planning::ReferencePlanner reference(scenario, config);  // validates
  planning::PlanResult result;
  {
    py::gil_scoped_release release;
    result = reference.Plan();
  }
  py::array_t<double> waypoints({static_cast<py::ssize_t>(result.waypoints.size()), py::ssize_t{3}});
  for (size_t k = 0; k < result.waypoints.size(); ++k) {
    for (int j = 0; j < 3; ++j) waypoints.mutable_at(k, j) = result.waypoints[k][j];
  }
  py::dict out;
  out["status"] = planning::ToString(result.status);
  out["planner"] = planning::ToString(result.planner);
  out["length"] = result.length_m;
  out["planning_time"] = result.planning_time_s;
  out["first_solution_time"] = NumberOrNan(result.first_solution_time_s);
  out["iterations"] = result.iterations;
  out["min_clearance"] = NumberOrNan(result.min_clearance_m);
  out["waypoints"] = waypoints;
  return out;
}

/** A point argument (x, y, z) of a function, or none. @throws ConfigError for another length. */
std::optional<Eigen::Vector3d> PointArg(const std::optional<std::vector<double>>& p,
                                        const std::string& function, const std::string& key) {
  if (!p) return std::nullopt;
  if (p->size() != 3) {
    throw geometry::ConfigError(function, key,
                                "expected 3 numbers (x, y, z), got " + std::to_string(p->size()));
  }
  return Eigen::Vector3d((*p)[0], (*p)[1], (*p)[2]);
}

/**
 * `uavnav eval` minus printing: the options as the CLI's flags (files as paths; env_given as
 * --env given; an empty supervisor_config is the built-in one), made into a request by
 * experiments::MakeEvalRequest and run by experiments::RunEval with the GIL released. Returns
 * (the JSON `uavnav eval --json` prints, per-episode dicts).
 */
py::tuple Evaluate(const std::string& controller, const std::string& checkpoint,
                   const std::string& scenario, const std::string& env, bool env_given,
                   bool supervisor, const std::string& supervisor_config, int episodes,
                   uint64_t seed, int threads, bool reference,
                   const std::optional<std::vector<double>>& start,
                   const std::optional<std::vector<double>>& goal,
                   const std::string& disturbances) {
  experiments::EvalOptions options;
  options.controller = controller;
  options.checkpoint = checkpoint;
  options.scenario = scenario;
  options.env = env;
  options.env_given = env_given;
  options.supervisor = supervisor;
  options.supervisor_config = supervisor_config;
  options.episodes = episodes;
  options.seed = seed;
  options.threads = threads;
  options.reference = reference;
  options.start = PointArg(start, "evaluate", "start");
  options.goal = PointArg(goal, "evaluate", "goal");
  options.disturbances = disturbances;
  const experiments::EvalRequest request = experiments::MakeEvalRequest(options, "evaluate");
  experiments::EvalRun run;
  try {
    py::gil_scoped_release release;
    run = experiments::RunEval(request);
  } catch (const std::exception& e) {
    ThrowIfAnyMissing({checkpoint, scenario, env, supervisor_config, disturbances}, e);
    throw;
  }
  py::list list;
  for (const hybrid::EpisodeInfo& e : run.result.episodes) list.append(EpisodeDict(e));
  return py::make_tuple(experiments::EvalSummaryJson(run.shard, run.result).dump(), list);
}

py::dict OutputsDict(const experiments::TrainingOutputs& files) {
  py::dict d;
  d["log_csv"] = files.log_csv;
  d["checkpoint"] = files.checkpoint;
  d["final_model"] = files.final_model;
  d["validation_csv"] = files.validation_csv;
  d["best_model"] = files.best_model;
  return d;
}

/** `uavnav train`: LoadTrainingConfig + Train, the GIL released; progress(dict) per episode. */
py::dict Train(const std::string& config_path, const std::string& out, int64_t seed, bool resume,
               py::object progress) {
  const experiments::TrainingConfig config =
      LoadingFile(config_path, [&] { return experiments::LoadTrainingConfig(config_path); });
  auto on_episode = [&progress](const experiments::TrainingProgress& p) {
    py::gil_scoped_acquire acquire;
    // Ctrl-C stops the run between episodes (checkpoints so far stay intact).
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (progress.is_none()) return;
    py::dict d;
    d["episode"] = p.stats.episode;
    d["episodes"] = p.total_episodes;
    d["env_steps"] = p.stats.env_steps;
    d["return"] = p.stats.episode_return;
    d["outcome"] = p.outcome;
    d["reward_ma50"] = p.reward_ma50;
    d["success_rate_50"] = p.success_rate_50;
    d["epsilon"] = p.stats.epsilon;
    d["lr"] = p.stats.learning_rate;
    d["alpha"] = p.stats.alpha;
    d["wall_seconds"] = p.stats.wall_seconds;
    progress(d);
  };
  {
    py::gil_scoped_release release;
    experiments::Train(config, out, seed, resume, on_episode);
  }
  return OutputsDict(experiments::TrainingOutputs::In(out));
}

/** `uavnav bench`: LoadBenchConfig + RunBenchmark; returns summary.json's text. */
std::string Bench(const std::string& config_path, const std::string& out, int threads) {
  const experiments::BenchConfig config =
      LoadingFile(config_path, [&] { return experiments::LoadBenchConfig(config_path); });
  experiments::BenchResult result;
  {
    py::gil_scoped_release release;
    result = experiments::RunBenchmark(config, out, threads);
  }
  return result.summary.dump();
}

}  // namespace

void BindTools(py::module_& m) {
  py::class_<Scenario, ScenarioPtr>(m, "Scenario", "A validated scenario file (DESIGN §2).")
      .def_property_readonly("name", &Scenario::name)
      .def_property_readonly("source", &Scenario::source)
      .def_property_readonly("start", [](const Scenario& s) { return ToArray(s.start()); })
      .def_property_readonly("goal", [](const Scenario& s) { return ToArray(s.goal()); })
      .def_property_readonly("bounds_min", [](const Scenario& s) { return ToArray(s.bounds_min()); })
      .def_property_readonly("bounds_max", [](const Scenario& s) { return ToArray(s.bounds_max()); })
      .def_property_readonly("min_altitude", &Scenario::min_altitude)
      .def_property_readonly("num_static", &Scenario::num_static)
      .def_property_readonly("num_dynamic", &Scenario::num_dynamic)
      .def_property_readonly("obstacle_names", [](const Scenario& s) {
        std::vector<std::string> names;
        for (const auto& o : s.obstacles()) names.push_back(o.name);
        return names;
      })
      .def(
          "with_mission",
          [](const Scenario& s, const std::optional<std::vector<double>>& start,
             const std::optional<std::vector<double>>& goal) {
            return std::make_shared<Scenario>(s.WithMission(PointArg(start, "UavNavEnv", "start"),
                                                            PointArg(goal, "UavNavEnv", "goal"),
                                                            "UavNavEnv", "start", "goal"));
          },
          py::arg("start") = py::none(), py::arg("goal") = py::none(),
          "This scenario with another start and/or goal (x, y, z), checked as `uavnav eval "
          "--start/--goal` (geometry::Scenario::WithMission).");
  m.def("load_scenario", [](const std::string& path) {
    return LoadingFile(path, [&] { return std::make_shared<Scenario>(Scenario::LoadFile(path)); });
  }, py::arg("path"));
  m.def("scenario_from_yaml", [](const std::string& text, const std::string& source) {
    return std::make_shared<Scenario>(Scenario::FromYaml(text, source));
  }, py::arg("text"), py::arg("source"));

  py::class_<hybrid::EnvConfig>(m, "EnvConfig", "UavNavEnv's settings (configs/env/*.yaml).")
      .def(py::init<>())
      .def_property_readonly("profile", [](const hybrid::EnvConfig& c) { return hybrid::ToString(c.profile); })
      .def_property_readonly("observation", [](const hybrid::EnvConfig& c) { return hybrid::ToString(c.observation); })
      .def_property_readonly("goal_reward", [](const hybrid::EnvConfig& c) { return hybrid::ToString(c.goal_reward); })
      .def_readonly("dt", &hybrid::EnvConfig::dt)
      .def_readonly("max_steps", &hybrid::EnvConfig::max_steps)
      .def_readonly("action_repeat", &hybrid::EnvConfig::action_repeat)
      .def_readonly("uav_radius", &hybrid::EnvConfig::uav_radius_m)
      .def_readonly("safety_distance", &hybrid::EnvConfig::safety_distance_m)
      .def_property_readonly(
          "disturbances",
          [](const hybrid::EnvConfig& c) { return hybrid::FieldValues(c.disturbances); },
          "The disturbances block's settings that are on, as key -> text (empty: the perfect "
          "simulator)");
  m.def("load_env_config", [](const std::string& path) {
    return LoadingFile(path, [&] { return hybrid::LoadEnvConfig(path); });
  }, py::arg("path"));
  m.def("env_config_from_yaml", &hybrid::EnvConfigFromYaml, py::arg("text"), py::arg("source"));
  m.def("with_disturbances_file", [](hybrid::EnvConfig env, const std::string& path) {
    env.disturbances = LoadingFile(path, [&] { return hybrid::LoadDisturbances(path); });
    return env;
  }, py::arg("env"), py::arg("path"), "`env` with its disturbances block replaced by a file's.");
  m.def("with_disturbances_yaml", [](hybrid::EnvConfig env, const std::string& text,
                                     const std::string& source) {
    env.disturbances = hybrid::DisturbancesFromYamlText(text, source);
    return env;
  }, py::arg("env"), py::arg("text"), py::arg("source"),
        "`env` with its disturbances block replaced by YAML (or JSON) text of the block.");
  m.def("apply_checkpoint_env", [](const hybrid::EnvConfig& env, const std::string& checkpoint) {
    const policy::CheckpointInfo info =
        LoadingFile(checkpoint, [&] { return policy::ReadCheckpointInfo(checkpoint); });
    return hybrid::ApplyEnvMetadata(env, info.metadata);
  }, py::arg("env"), py::arg("checkpoint"),
        "The env settings a checkpoint was trained with (profile, observation, goal_reward) "
        "applied onto `env`, as `uavnav eval --checkpoint` does.");

  py::class_<hybrid::SupervisorConfig>(m, "SupervisorConfig", "SafetySupervisor's settings.")
      .def(py::init<>())
      .def_readonly("trigger_ratio", &hybrid::SupervisorConfig::trigger_ratio)
      .def_readonly("horizon_s", &hybrid::SupervisorConfig::horizon_s);
  m.def("load_supervisor_config", [](const std::string& path) {
    return LoadingFile(path, [&] { return hybrid::LoadSupervisorConfig(path); });
  }, py::arg("path"));
  m.def("supervisor_config_from_yaml", &hybrid::SupervisorConfigFromYaml, py::arg("text"),
        py::arg("source"));

  py::class_<PyWorld>(m, "World",
                      "The obstacles of a scenario at a time t, with FCL clearance queries.")
      .def(py::init([](ScenarioPtr scenario, py::object seed) {
             return PyWorld(std::move(scenario), ToSeed(seed, "seed"));
           }),
           py::arg("scenario"), py::arg("seed") = py::none())
      .def("clearance", &PyWorld::Clearance, py::arg("point"), py::arg("radius") = 0.0,
           py::arg("t") = 0.0,
           "Smallest clearance (m, negative when overlapping) of a sphere of `radius` at `point` "
           "(3,) to the active obstacles at time t; a batch (n, 3) gives (n,).")
      .def("clearances", &PyWorld::Clearances, py::arg("point"), py::arg("radius") = 0.0,
           py::arg("t") = 0.0,
           "Per active obstacle: name, shape, dynamic, clearance and nearest surface point.")
      .def("positions", &PyWorld::Positions, py::arg("t") = 0.0,
           "Centres of the active obstacles at time t, shape (k, 3).")
      .def_property_readonly("active", &PyWorld::ActiveNames, "Names of the active obstacles.");

  m.def("plan", &Plan, py::arg("scenario"), py::arg("planner") = "rrtstar", py::arg("time") = 1.0,
        py::arg("seed") = 1, py::arg("max_iterations") = 0, py::arg("safety_distance") = 2.0,
        py::arg("uav_radius") = 0.3, py::arg("monotone_altitude") = false);
  m.def("evaluate", &Evaluate, py::arg("controller"), py::arg("checkpoint"), py::arg("scenario"),
        py::arg("env"), py::arg("env_given"), py::arg("supervisor"), py::arg("supervisor_config"),
        py::arg("episodes"), py::arg("seed"), py::arg("threads"), py::arg("reference"),
        py::arg("start") = py::none(), py::arg("goal") = py::none(),
        py::arg("disturbances") = "");
  m.def("train", &Train, py::arg("config"), py::arg("out"), py::arg("seed"), py::arg("resume"),
        py::arg("progress"));
  m.def("bench", &Bench, py::arg("config"), py::arg("out"), py::arg("threads"));
}

}  // namespace uavnav::python
