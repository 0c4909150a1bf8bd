#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "eval_report.h"
#include "uavnav/experiments/bench_shard.h"
#include "uavnav/experiments/eval_run.h"
#include "uavnav/experiments/shard.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::apps {

void AddMergeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("merge", "Merge the shards of an eval or a bench into the unsharded output");
  cmd->footer(
      "uavnav merge SHARD.json... [--json] [--episodes-csv F]\n"
      "  shards of `uavnav eval ... --shard K/N --out SHARD.json`: prints what the unsharded eval\n"
      "  prints (timing aside) and writes the same episode CSV, byte for byte.\n"
      "uavnav merge --bench DIR_0 DIR_1 ... --out DIR\n"
      "  shards of `uavnav bench --shard K/N --out DIR_K`: writes DIR/summary.json, summary.md and\n"
      "  episodes.csv as the unsharded bench does, and prints its table.\n"
      "Refused, naming the shard: shards of different runs (their fingerprints differ: scenario,\n"
      "env, controller or checkpoint, supervisor, seed or episode count), a duplicate or a missing one.");
  struct Args {
    std::vector<std::string> shards;
    std::string episodes_csv, out;
    bool bench = false, json = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("shards", a->shards, "Shard files (eval) or shard folders (with --bench)")->required();
  cmd->add_flag("--bench", a->bench, "The shards are bench shard folders (each holding shard.json)");
  cmd->add_option("--out", a->out, "With --bench: the output folder");
  cmd->add_option("--episodes-csv", a->episodes_csv, "Eval shards: also write the per-episode CSV");
  cmd->add_flag("--json", a->json, "Eval shards: print JSON instead of a table");
  cmd->callback([a] {
    if (a->bench) {
      if (a->out.empty()) throw geometry::ConfigError("command line", "--out", "needed with --bench");
      if (a->json || !a->episodes_csv.empty()) {
        throw geometry::ConfigError("command line", a->json ? "--json" : "--episodes-csv",
                                    "not with --bench (the bench writes <out>/summary.json and episodes.csv)");
      }
      std::vector<experiments::BenchShard> shards;
      for (const std::string& dir : a->shards) shards.push_back(experiments::ReadBenchShard(dir));
      PrintBenchResult(
          experiments::WriteBenchResults(experiments::MergeBenchShards(shards, a->shards), a->out));
      return;
    }
    if (!a->out.empty()) {
      throw geometry::ConfigError("command line", "--out", "only with --bench (eval shards: --episodes-csv)");
    }
    if (!a->episodes_csv.empty()) RequireOutputFolder("--episodes-csv", a->episodes_csv);
    std::vector<experiments::EvalShard> shards;
    for (const std::string& file : a->shards) shards.push_back(experiments::ReadEvalShard(file));
    const experiments::EvalShard run = experiments::MergeEvalShards(shards, a->shards);
    const experiments::EvaluationResult result = experiments::ToEvaluationResult(run);
    if (!a->episodes_csv.empty())
      experiments::WriteEpisodesCsv(a->episodes_csv, run.method, result);
    PrintEvaluation(run, result, a->json);
  });
}

}  // namespace uavnav::apps
