#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <utility>

#include "cli_util.h"
#include "commands.h"
#include "progress.h"
#include "uavnav/experiments/bench_shard.h"
#include "uavnav/experiments/benchmark.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::apps {

void AddBenchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "The comparison benchmark: every method on the same test episodes");
  cmd->footer("The comparison: every method of the config on the same test episodes. Writes\n"
      "<out>/summary.json, <out>/summary.md (the table, also printed) and <out>/episodes.csv;\n"
      "with --record-episodes K also <out>/recordings/bench.json (uavnav view shows it).\n"
      "Plot with scripts/plot_results <out>. Across machines: `bench --shard K/N --out DIR_K` for\n"
      "K = 0 .. N-1 writes DIR_K/shard.json, and `uavnav merge --bench DIR_0 ... --out DIR` the\n"
      "files of the unsharded bench (timing aside). A method may list `seeds` with a checkpoint\n"
      "pattern holding {seed}: summary.json then gives per-seed rates and bootstrap intervals.");
  struct Args {
    std::string config = "configs/bench.yaml", out, shard, disturbances;
    int episodes = 0, record_episodes = 0, threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    bool quiet = false;
  };
  auto a = std::make_shared<Args>();
  auto* config_option = AddDefaultFileOption(cmd, "--config", &a->config, "Benchmark config YAML");
  cmd->add_option("--out", a->out, "Output folder")->required();
  cmd->add_option("--episodes", a->episodes, "Override the config's episode count (> 0)");
  cmd->add_option("--threads", a->threads, "Worker threads (results do not depend on it)")
      ->capture_default_str();
  cmd->add_option("--record-episodes", a->record_episodes,
                  "Record the first K episodes of every method into <out>/recordings/bench.json "
                  "(show it with uavnav view)");
  cmd->add_option("--shard", a->shard,
                  "Run only share K/N of the episodes (0 <= K < N) into <out>/shard.json, for "
                  "uavnav merge --bench");
  cmd->add_option("--disturbances", a->disturbances,
                  "A disturbances file (e.g. configs/disturbances/realistic.yaml) for every "
                  "method, replacing the methods' own")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
  cmd->callback([a, config_option] {
    UseDefaultFile(config_option, &a->config);
    experiments::BenchConfig config = experiments::LoadBenchConfig(a->config);
    if (a->episodes < 0) throw geometry::ConfigError("command line", "--episodes", "must be > 0");
    if (a->episodes > 0) config.episodes = a->episodes;
    if (a->record_episodes < 0) {
      throw geometry::ConfigError("command line", "--record-episodes",
                                  "must be >= 0, got " + std::to_string(a->record_episodes));
    }
    config.record_episodes = a->record_episodes;
    if (!a->disturbances.empty()) {
      const hybrid::DisturbanceConfig disturbances = hybrid::LoadDisturbances(a->disturbances);
      for (experiments::BenchMethod& m : config.methods) m.disturbances = disturbances;
    }
    // Per method: episodes done, elapsed and remaining time (a line per quarter in a log file).
    auto printer = std::make_shared<ProgressPrinter>("bench", a->quiet, 4);
    const auto progress = [printer](const std::string& method, int done, int total) {
      std::string label = method;
      label.resize(std::max<size_t>(label.size(), 34), ' ');  // the methods' counts line up
      printer->Report(label, done, total);
    };
    if (!a->shard.empty()) {
      const experiments::ShardSpec shard = experiments::ParseShardSpec("--shard", a->shard);
      if (config.record_episodes > 0) {
        throw geometry::ConfigError("command line", "--record-episodes",
                                    "not with --shard (record with an unsharded bench)");
      }
      std::error_code ec;
      std::filesystem::create_directories(a->out, ec);
      if (ec)
        throw geometry::ConfigError("command line", "--out",
                                    "cannot create '" + a->out + "': " + ec.message());
      experiments::WriteBenchShard(experiments::RunBenchShard(config, shard, a->threads, progress),
                                   a->out);
      std::printf("bench: wrote shard %s (episodes %d..%d of %d) to %s/shard.json\n",
                  shard.ToString().c_str(), shard.begin(config.episodes),
                  shard.end(config.episodes) - 1, config.episodes, a->out.c_str());
      return;
    }
    PrintBenchResult(experiments::RunBenchmark(config, a->out, a->threads, progress));
  });
}

void PrintBenchResult(const experiments::BenchResult& result) {
  const auto& summary = result.summary;
  std::printf("%d episodes of %s from seed %llu (reference path %.2f m)\n\n%s",
              summary["episodes"].get<int>(), summary["scenario"].get<std::string>().c_str(),
              static_cast<unsigned long long>(summary["seed"].get<uint64_t>()),
              summary["reference_path_length"].is_number()
                  ? summary["reference_path_length"].get<double>() : 0.0,
              result.table.c_str());
}

}  // namespace uavnav::apps
