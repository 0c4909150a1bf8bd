// LoadSweepConfig: a sweep file (configs/sweeps/*.yaml) read and checked; its relative paths
// resolved against the file's folder.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "uavnav/core/yaml_reader.h"
#include "uavnav/experiments/sweep.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::experiments {
namespace {

namespace fs = std::filesystem;
using geometry::ConfigError;

std::string FlowText(const YAML::Node& node) {
  YAML::Emitter text;
  text << YAML::Flow << node;
  return text.c_str();
}

template <typename Config>
typename core::YamlFields<Config>::Reader StringList(std::vector<std::string> Config::*field) {
  return [field](const std::string& source, const std::string& key, const YAML::Node& node,
                 Config* c) {
    bool ok = node.IsSequence() && node.size() > 0;
    std::vector<std::string> values;
    for (size_t i = 0; ok && i < node.size(); ++i) {
      ok = node[i].IsScalar() && !node[i].Scalar().empty();
      if (ok) values.push_back(node[i].Scalar());
    }
    if (!ok)
      throw ConfigError(source, key, "expected a non-empty list of strings, got " + FlowText(node));
    c->*field = values;
  };
}

// Distinct integers >= 0.
core::YamlFields<SweepConfig>::Reader SeedList() {
  return [](const std::string& source, const std::string& key, const YAML::Node& node,
            SweepConfig* c) { c->seeds = core::YamlSeedList(node, source, key); };
}

const core::YamlFields<SlurmResources>& ResourceFields() {
  static const auto fields =
      core::YamlFields<SlurmResources>()
          .Int("cpus_per_task", &SlurmResources::cpus_per_task)
          .String("time", &SlurmResources::time)
          .String("mem", &SlurmResources::mem)
          .String("partition", &SlurmResources::partition)
          .Int("max_parallel", &SlurmResources::max_parallel)
          .Custom("options", StringList<SlurmResources>(&SlurmResources::options));
  return fields;
}

void ValidateResources(const std::string& path, const std::string& key, const SlurmResources& r) {
  if (r.cpus_per_task < 1) {
    throw ConfigError(path, key + ".cpus_per_task",
                      "must be >= 1, got " + std::to_string(r.cpus_per_task));
  }
  if (r.max_parallel < 0) {
    throw ConfigError(path, key + ".max_parallel",
                      "must be >= 0 (0: no limit), got " + std::to_string(r.max_parallel));
  }
  if (r.time.empty()) throw ConfigError(path, key + ".time", "must not be empty");
}

std::string Stem(const std::string& path) { return fs::path(path).stem().string(); }

}  // namespace

SweepConfig LoadSweepConfig(const std::string& path) {
  const YAML::Node root = core::LoadYamlMapFile(path);
  SweepConfig c;
  for (const auto& item : root) {
    const std::string key = core::YamlKey(item.first, path, "");
    if (key != "name" && key != "train" && key != "eval" && key != "slurm") {
      throw ConfigError(path, key, "unknown key (allowed: eval, name, slurm, train)");
    }
  }
  if (root["name"]) {
    if (!root["name"].IsScalar() || root["name"].Scalar().empty()) {
      throw ConfigError(path, "name", "expected a job name, got " + FlowText(root["name"]));
    }
    c.name = root["name"].Scalar();
  }
  if (!root["train"]) throw ConfigError(path, "train", "missing (configs and seeds)");
  core::YamlFields<SweepConfig>()
      .Custom("configs", StringList<SweepConfig>(&SweepConfig::train_configs))
      .Custom("seeds", SeedList())
      .String("model", &SweepConfig::model)
      .Read(root["train"], path, &c, "train");
  if (c.train_configs.empty()) throw ConfigError(path, "train.configs", "missing");
  if (c.seeds.empty()) throw ConfigError(path, "train.seeds", "missing");
  if (c.model != "model.ckpt" && c.model != "best_model.ckpt") {
    throw ConfigError(path, "train.model",
                      "must be model.ckpt or best_model.ckpt, got '" + c.model + "'");
  }
  if (!root["eval"]) throw ConfigError(path, "eval", "missing (scenario, episodes, shards)");
  core::YamlFields<SweepConfig>()
      .String("scenario", &SweepConfig::scenario)
      .Int("episodes", &SweepConfig::episodes)
      .Integer("seed", &SweepConfig::seed)
      .Int("shards", &SweepConfig::shards)
      .String("env", &SweepConfig::env)
      .String("supervisor", &SweepConfig::supervisor_config)
      .Bool("with_supervisor", &SweepConfig::with_supervisor)
      .Read(root["eval"], path, &c, "eval");
  if (c.scenario.empty()) throw ConfigError(path, "eval.scenario", "missing");
  if (c.episodes < 1)
    throw ConfigError(path, "eval.episodes", "must be >= 1, got " + std::to_string(c.episodes));
  if (c.shards < 1 || c.shards > c.episodes) {
    throw ConfigError(path, "eval.shards",
                      "must be in [1, eval.episodes], got " + std::to_string(c.shards));
  }
  const YAML::Node slurm = root["slurm"];
  if (slurm && !slurm.IsNull()) {
    if (!slurm.IsMap()) throw ConfigError(path, "slurm", "expected a map, got " + FlowText(slurm));
    const std::map<std::string, SlurmResources*> kinds = {
        {"train", &c.train_resources}, {"eval", &c.eval_resources}, {"merge", &c.merge_resources}};
    for (const auto& item : slurm) {
      const std::string key = core::YamlKey(item.first, path, "slurm");
      const auto it = kinds.find(key);
      if (it == kinds.end())
        throw ConfigError(path, "slurm." + key, "unknown key (allowed: eval, merge, train)");
      ResourceFields().Read(item.second, path, it->second, "slurm." + key);
      ValidateResources(path, "slurm." + key, *it->second);
    }
  }
  const std::string base = fs::path(path).parent_path().string();
  std::vector<std::string> stems;
  for (size_t i = 0; i < c.train_configs.size(); ++i) {
    std::string& file = c.train_configs[i];
    file = core::ResolvePath(base, file);
    const std::string key = "train.configs[" + std::to_string(i) + "]";
    if (!fs::exists(file)) throw ConfigError(path, key, "no file '" + file + "'");
    if (std::count(stems.begin(), stems.end(), Stem(file)) > 0) {
      throw ConfigError(path, key,
                        "a second config named '" + Stem(file) + "' (the stem names the method)");
    }
    stems.push_back(Stem(file));
  }
  c.scenario = core::ResolvePath(base, c.scenario);
  c.env = core::ResolvePath(base, c.env);
  c.supervisor_config = core::ResolvePath(base, c.supervisor_config);
  return c;
}

}  // namespace uavnav::experiments
