#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "commands.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/hybrid/benchmark.h"

namespace uavnav::apps {

void AddBenchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "The comparison benchmark: every method on the same test episodes");
  cmd->footer("The comparison: every method of the config on the same test episodes. Writes\n"
      "<out>/summary.json, <out>/summary.md (the table, also printed) and <out>/episodes.csv;\n"
      "with --record-episodes K also <out>/recordings/bench.json (uavnav view shows it).\n"
      "Plot with scripts/plot_results <out>.");
  struct Args {
    std::string config = "configs/bench.yaml", out;
    int episodes = 0, record_episodes = 0, threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    bool quiet = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--config", a->config, "Benchmark config YAML")->capture_default_str();
  cmd->add_option("--out", a->out, "Output folder")->required();
  cmd->add_option("--episodes", a->episodes, "Override the config's episode count (> 0)");
  cmd->add_option("--threads", a->threads, "Worker threads (results do not depend on it)")
      ->capture_default_str();
  cmd->add_option("--record-episodes", a->record_episodes,
                  "Record the first K episodes of every method into <out>/recordings/bench.json "
                  "(show it with uavnav view)");
  cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
  cmd->callback([a] {
    hybrid::BenchConfig config = hybrid::LoadBenchConfig(a->config);
    if (a->episodes < 0) throw geometry::ConfigError("command line", "--episodes", "must be > 0");
    if (a->episodes > 0) config.episodes = a->episodes;
    if (a->record_episodes < 0) {
      throw geometry::ConfigError("command line", "--record-episodes",
                                  "must be >= 0, got " + std::to_string(a->record_episodes));
    }
    config.record_episodes = a->record_episodes;
    const hybrid::BenchResult result = hybrid::RunBenchmark(
        config, a->out, a->threads, [a](const std::string& method, int done, int total) {
          if (a->quiet) return;
          if (done % std::max(1, total / 20) == 0 || done == total) {
            std::fprintf(stderr, "\rbench: %-34s %d/%d", method.c_str(), done, total);
            if (done == total) std::fprintf(stderr, "\n");
          }
        });
    std::printf("%d episodes of %s from seed %llu (reference path %.2f m)\n\n%s",
                config.episodes, result.summary["scenario"].get<std::string>().c_str(),
                static_cast<unsigned long long>(config.seed),
                result.summary["reference_path_length"].is_number()
                    ? result.summary["reference_path_length"].get<double>() : 0.0,
                result.table.c_str());
  });
}

}  // namespace uavnav::apps
