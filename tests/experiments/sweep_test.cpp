// Sweeps: the file schema, the task plan, the Slurm scripts and idempotent, resumable tasks.
#include "uavnav/experiments/sweep.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test_files.h"
#include "uavnav/experiments/training.h"
#include "uavnav/hybrid/policy_controller.h"

namespace uavnav::experiments {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

const std::string kSource = UAVNAV_SOURCE_DIR;

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A sweep of the tiny training config with `seeds`, written into `dir`.
std::string WriteSweep(const std::string& dir, const std::string& seeds, int shards = 2) {
  const std::string path = dir + "/sweep.yaml";
  std::ofstream(path)
      << "name: t\ntrain: {configs: [" << kSource
      << "/configs/train/tiny_sac.yaml], seeds: " << seeds << "}\neval: {scenario: " << kSource
      << "/configs/scenarios/paper_test.yaml, episodes: 4, shards: " << shards << "}\n"
      << "slurm:\n  train: {cpus_per_task: 2, time: '00:20:00', mem: 1G, max_parallel: 3,"
      << " partition: gpu, options: ['--account=nav']}\n";
  return path;
}

TEST_CASE("The shipped sweeps load", "[sweep]") {
  const SweepConfig tiny = LoadSweepConfig(kSource + "/configs/sweeps/tiny.yaml");
  CHECK(tiny.seeds.size() == 5);
  CHECK(tiny.shards == 2);
  const SweepConfig sac = LoadSweepConfig(kSource + "/configs/sweeps/hybrid_sac_5seeds.yaml");
  CHECK(sac.seeds == std::vector<int64_t>{1, 2, 3, 4, 5});
  CHECK(sac.model == "best_model.ckpt");
  CHECK(sac.episodes == 2000);
  CHECK(sac.train_resources.cpus_per_task == 2);
  CHECK(fs::exists(sac.train_configs.at(0)));
  CHECK(LoadTrainingConfig(sac.train_configs[0]).validation_episodes >
        0);  // best_model.ckpt exists
}

TEST_CASE("A sweep plans config x seed training, eval shards and a merge", "[sweep]") {
  const std::string dir = TempDir("sweep_plan");
  const SweepConfig config = LoadSweepConfig(WriteSweep(dir, "[3, 1, 2]", 2));
  const auto plan = PlanSweep(config, dir + "/out");
  REQUIRE(plan.size() == 3 + 2 + 1);
  CHECK(plan[0].id() == "train:0");
  CHECK(plan[0].train_seed == 3);
  CHECK(plan[2].out_dir == dir + "/out/train/tiny_sac/seed_2");
  CHECK(plan[3].id() == "eval:0");
  CHECK(plan[4].out_dir == dir + "/out/eval/shard_1");
  CHECK(plan[5].id() == "merge");
  CHECK(FindTask(plan, "eval:1").index == 1);
  REQUIRE_THROWS_WITH(
      FindTask(plan, "eval:2"),
      "command line: --run-task: no task 'eval:2' in this sweep (expected train:0..2, "
      "eval:0..1 or merge)");
  const BenchConfig bench = SweepBenchConfig(config, dir + "/out");
  REQUIRE(bench.methods.size() == 1);
  CHECK(bench.methods[0].name == "tiny_sac");
  CHECK(bench.methods[0].checkpoint == dir + "/out/train/tiny_sac/seed_{seed}/model.ckpt");
  CHECK(bench.methods[0].seeds == std::vector<int64_t>{3, 1, 2});
  CHECK(bench.methods[0].env == LoadTrainingConfig(config.train_configs[0]).env);
  CHECK(TaskStatus(config, dir + "/out", plan[0]) == "to do");
}

TEST_CASE("sweep --slurm writes job arrays with the sweep's resources and afterok dependencies",
          "[sweep]") {
  const std::string dir = TempDir("sweep_slurm");
  const std::string file = WriteSweep(dir, "[1, 2, 3, 4]", 3);
  const SweepConfig config = LoadSweepConfig(file);
  const std::string line = WriteSlurmScripts(config, file, dir + "/out", "/opt/uavnav");
  const std::string train = Read(dir + "/out/slurm/train.sbatch");
  CHECK(train.rfind("#!/bin/bash\n", 0) == 0);
  for (const char* expected :
       {"#SBATCH --array=0-3%3\n", "#SBATCH --cpus-per-task=2\n", "#SBATCH --time=00:20:00\n",
        "#SBATCH --mem=1G\n", "#SBATCH --partition=gpu\n", "#SBATCH --account=nav\n",
        "#SBATCH --job-name=t-train\n", "#SBATCH --requeue\n"}) {
    CHECK(train.find(expected) != std::string::npos);
  }
  CHECK(train.find("exec '/opt/uavnav' sweep --config '" + file + "' --out '" + dir +
                   "/out' --run-task \"train:$SLURM_ARRAY_TASK_ID\"\n") != std::string::npos);
  const std::string eval = Read(dir + "/out/slurm/eval.sbatch");
  CHECK(eval.find("#SBATCH --array=0-2\n") != std::string::npos);  // no max_parallel: no %M
  CHECK(eval.find(
            "--run-task \"eval:$SLURM_ARRAY_TASK_ID\" --threads \"${SLURM_CPUS_PER_TASK:-1}\"") !=
        std::string::npos);
  const std::string merge = Read(dir + "/out/slurm/merge.sbatch");
  CHECK(merge.find("--array") == std::string::npos);
  CHECK(merge.find("--run-task merge") != std::string::npos);
  CHECK(line.find("e=$(sbatch --parsable --dependency=afterok:${t%%;*} '" + dir +
                  "/out/slurm/eval.sbatch')") != std::string::npos);
  CHECK(line.find("--dependency=afterok:${e%%;*} '" + dir + "/out/slurm/merge.sbatch'") !=
        std::string::npos);
  CHECK(Read(dir + "/out/slurm/submit.sh").find(line + "\n") != std::string::npos);
  CHECK((fs::status(dir + "/out/slurm/submit.sh").permissions() & fs::perms::owner_exec) !=
        fs::perms::none);
}

TEST_CASE("Bad sweep files name the file, key and value", "[sweep][errors]") {
  const std::string dir = TempDir("sweep_bad");
  const std::string ok_train =
      "train: {configs: [" + kSource + "/configs/train/tiny_sac.yaml], seeds: [1]}\n";
  const std::string ok_eval = "eval: {scenario: s.yaml, episodes: 4}\n";
  auto load = [&](const std::string& text) {
    std::ofstream(dir + "/s.yaml") << text;
    return LoadSweepConfig(dir + "/s.yaml");
  };
  const std::string f = dir + "/s.yaml: ";
  CHECK(load(ok_train + ok_eval).shards == 1);
  REQUIRE_THROWS_WITH(load(ok_train + ok_eval + "extra: 1\n"),
                      f + "extra: unknown key (allowed: eval, name, slurm, train)");
  REQUIRE_THROWS_WITH(load(ok_eval), f + "train: missing (configs and seeds)");
  REQUIRE_THROWS_WITH(load(ok_train), f + "eval: missing (scenario, episodes, shards)");
  REQUIRE_THROWS_WITH(load("train: {configs: [none.yaml], seeds: [1]}\n" + ok_eval),
                      f + "train.configs[0]: no file '" + dir + "/none.yaml'");
  REQUIRE_THROWS_WITH(load("train: {configs: [a.yaml], seeds: [1, -1]}\n" + ok_eval),
                      f + "train.seeds: expected a list of distinct integers >= 0, got [1, -1]");
  REQUIRE_THROWS_WITH(load("train: {configs: [], seeds: [1]}\n" + ok_eval),
                      f + "train.configs: expected a non-empty list of strings, got []");
  REQUIRE_THROWS_WITH(load(ok_train + "eval: {scenario: s.yaml, episodes: 4, shards: 5}\n"),
                      f + "eval.shards: must be in [1, eval.episodes], got 5");
  REQUIRE_THROWS_WITH(load(ok_train + "eval: {scenario: s.yaml, episodes: 4, shard: 2}\n"),
                      Catch::StartsWith(f + "eval.shard: unknown key"));
  REQUIRE_THROWS_WITH(load(ok_train + "eval: {episodes: 4}\n"), f + "eval.scenario: missing");
  REQUIRE_THROWS_WITH(
      load("train: {configs: [" + kSource +
           "/configs/train/tiny_sac.yaml], seeds: [1], model: last.ckpt}\n" + ok_eval),
      f + "train.model: must be model.ckpt or best_model.ckpt, got 'last.ckpt'");
  REQUIRE_THROWS_WITH(load(ok_train + ok_eval + "slurm: {train: {cpus_per_task: 0}}\n"),
                      f + "slurm.train.cpus_per_task: must be >= 1, got 0");
  REQUIRE_THROWS_WITH(load(ok_train + ok_eval + "slurm: {gpu: {}}\n"),
                      f + "slurm.gpu: unknown key (allowed: eval, merge, train)");
  REQUIRE_THROWS_WITH(load(ok_train + ok_eval + "slurm: {eval: {time: [1]}}\n"),
                      f + "slurm.eval.time: expected a string, got a list");
}

TEST_CASE("Sweep tasks are idempotent and a preempted training task resumes", "[sweep]") {
  const std::string dir = TempDir("sweep_tasks");
  const SweepConfig config = LoadSweepConfig(WriteSweep(dir, "[7]", 2));
  const auto straight = PlanSweep(config, dir + "/straight");
  const auto preempted = PlanSweep(config, dir + "/preempted");
  RunSweepTask(config, dir + "/straight", straight[0], 1);
  const std::string model = TrainingOutputs::In(straight[0].out_dir).final_model;
  REQUIRE(fs::exists(model));
  CHECK(TaskStatus(config, dir + "/straight", straight[0]) == "done");
  // Done: running it again changes nothing.
  const auto written = fs::last_write_time(model);
  RunSweepTask(config, dir + "/straight", straight[0], 1);
  CHECK(fs::last_write_time(model) == written);

  // Preempted after 4 of 6 episodes (its checkpoint at 4 is there, no model yet): it resumes and
  // ends where the uninterrupted task ended, bit for bit.
  TrainingConfig first = LoadTrainingConfig(preempted[0].train_config);
  first.episodes = 4;
  Train(first, preempted[0].out_dir, 7, false);
  fs::remove(TrainingOutputs::In(preempted[0].out_dir).final_model);
  CHECK(TaskStatus(config, dir + "/preempted", preempted[0]).rfind("partial", 0) == 0);
  RunSweepTask(config, dir + "/preempted", preempted[0], 1);
  CHECK(hybrid::PolicyController(TrainingOutputs::In(preempted[0].out_dir).final_model)
            .agent()
            .StateChecksum() == hybrid::PolicyController(model).agent().StateChecksum());

  // Evaluation shards, then the merge; a current shard is not run again.
  RunSweepTask(config, dir + "/straight", straight[1], 1);
  const std::string shard = straight[1].out_dir + "/shard.json";
  const auto shard_time = fs::last_write_time(shard);
  CHECK(TaskStatus(config, dir + "/straight", straight[1]) == "done");
  RunSweepTask(config, dir + "/straight", straight[1], 1);
  CHECK(fs::last_write_time(shard) == shard_time);
  REQUIRE_THROWS_WITH(RunSweepTask(config, dir + "/straight", straight[3], 1),
                      Catch::Contains("eval/shard_1/shard.json: cannot read the bench shard"));
  RunSweepTask(config, dir + "/straight", straight[2], 1);
  RunSweepTask(config, dir + "/straight", straight[3], 1);
  CHECK(fs::exists(dir + "/straight/bench/summary.json"));
}

}  // namespace
}  // namespace uavnav::experiments
