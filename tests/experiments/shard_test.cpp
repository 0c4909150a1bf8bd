// Sharded evaluation and bench: merged shards equal the unsharded run; bad sets are refused.
#include "uavnav/experiments/shard.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_files.h"
#include "uavnav/experiments/bench_shard.h"
#include "uavnav/experiments/episode_csv.h"
#include "uavnav/experiments/seed_statistics.h"
#include "uavnav/experiments/training.h"
#include "uavnav/hybrid/controller_factory.h"
#include "uavnav/policy/agent.h"

namespace uavnav::experiments {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using testing::TempDir;

const std::string kSource = UAVNAV_SOURCE_DIR;
const std::string kTest = kSource + "/configs/scenarios/paper_test.yaml";

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The JSON without its timing fields (ms_per_step), which differ between any two runs.
Json WithoutTiming(Json j) {
  if (j.is_object()) {
    j.erase("ms_per_step");
    for (auto& [key, value] : j.items()) value = WithoutTiming(value);
  }
  return j;
}

// A short-episode env (fast) with the extended observation the test agents take.
std::string WriteEnv(const std::string& dir) {
  const std::string path = dir + "/env.yaml";
  std::ofstream(path) << "profile: hybrid\nobservation: extended27\nmax_steps: 120\n";
  return path;
}

// An untrained SAC agent with seed-specific weights, saved as a checkpoint trained in `env`.
std::string WriteAgent(const std::string& path, uint64_t seed, const hybrid::EnvConfig& env) {
  policy::AgentConfig config;
  config.actor_hidden = {16, 16};
  config.critic_hidden = {16, 16};
  policy::Rng rng(seed);
  const auto agent = policy::MakeAgent(config, 27, 3, rng);
  agent->Save(path, hybrid::EnvMetadata(env, "paper_test"));
  return path;
}

TEST_CASE("Shard K of N covers floor(K E / N) .. floor((K + 1) E / N)", "[shard]") {
  const int total = 10;
  int next = 0;
  for (int k = 0; k < 3; ++k) {
    const ShardSpec s{k, 3};
    CHECK(s.begin(total) == next);
    next = s.end(total);
  }
  CHECK(next == total);
  CHECK(ShardSpec{0, 3}.end(total) == 3);
  CHECK(ShardSpec{2, 3}.begin(total) == 6);
  CHECK(ParseShardSpec("--shard", "2/5").index == 2);
  CHECK(ParseShardSpec("--shard", "2/5").count == 5);
  for (const char* bad : {"5/5", "-1/3", "1/0", "1", "1/3x", "a/b", ""}) {
    INFO(bad);
    REQUIRE_THROWS_WITH(
        ParseShardSpec("--shard", bad),
        "command line: --shard: expected K/N with 0 <= K < N, got '" + std::string(bad) + "'");
  }
}

TEST_CASE("Merged eval shards equal the unsharded evaluation", "[shard]") {
  const std::string dir = TempDir("eval_shards");
  auto scenario = std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(kTest));
  hybrid::EnvConfig env = hybrid::LoadEnvConfig(WriteEnv(dir));
  const auto controller = hybrid::MakeController("potential_field", "", scenario, &env);
  EvaluationConfig config;
  config.episodes = 10;
  config.seed = 4242;
  config.threads = 2;
  config.supervisor = true;
  config.reference_path_length_m = 61.0;
  // The independent truth: Evaluate, as eval ran before shards existed.
  const EvaluationResult whole = Evaluate(scenario, env, *controller, config);

  const Json fingerprint = EvalFingerprint(kTest, env, "potential_field", "", config);
  std::vector<EvalShard> shards;
  std::vector<std::string> paths;
  for (int k : {2, 0, 1}) {  // any order
    paths.push_back(dir + "/shard_" + std::to_string(k) + ".json");
    WriteEvalShard(EvaluateShard(scenario, env, *controller, config, ShardSpec{k, 3}, fingerprint,
                                 "hybrid/potential_field+supervisor"),
                   paths.back());
    shards.push_back(ReadEvalShard(paths.back()));
  }
  const EvalShard merged = MergeEvalShards(shards, paths);
  const EvaluationResult result = ToEvaluationResult(merged);
  REQUIRE(result.episodes.size() == whole.episodes.size());
  REQUIRE(result.difficulty.size() == whole.episodes.size());
  std::string csv_whole, csv_merged;
  for (size_t i = 0; i < whole.episodes.size(); ++i) {
    csv_whole += EpisodeCsvRow("m", whole.episodes[i], whole.difficulty[i]);
    csv_merged += EpisodeCsvRow("m", result.episodes[i], result.difficulty[i]);
  }
  CHECK(csv_merged == csv_whole);
  // Every field of every episode survived the file, not only the CSV's digits.
  for (size_t i = 0; i < whole.episodes.size(); ++i) {
    CHECK(EpisodeToJson(result.episodes[i]) == EpisodeToJson(whole.episodes[i]));
    CHECK(DifficultyToJson(result.difficulty[i]) == DifficultyToJson(whole.difficulty[i]));
  }
  CHECK(WithoutTiming(ToJson(result.metrics)) == WithoutTiming(ToJson(whole.metrics)));
  CHECK(SupervisorStatsToJson(result.supervisor) == SupervisorStatsToJson(whole.supervisor));
  CHECK(whole.supervisor.interventions > 0);  // the supervisor had something to do
  CHECK(merged.method == "hybrid/potential_field+supervisor");
}

TEST_CASE("Merging refuses other runs, duplicates and gaps, naming the shard", "[shard][errors]") {
  const std::string dir = TempDir("eval_shard_errors");
  auto scenario = std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(kTest));
  hybrid::EnvConfig env = hybrid::LoadEnvConfig(WriteEnv(dir));
  const auto controller = hybrid::MakeController("straight", "", scenario, &env);
  EvaluationConfig config;
  config.episodes = 4;
  config.seed = 10;
  auto shard = [&](int k, int n, const EvaluationConfig& c, const hybrid::EnvConfig& e) {
    const std::string path = dir + "/s" + std::to_string(k) + "_" + std::to_string(n) + "_" +
                             std::to_string(c.seed) + "_" + std::to_string(e.max_steps) + ".json";
    WriteEvalShard(EvaluateShard(scenario, e, *controller, c, ShardSpec{k, n},
                                 EvalFingerprint(kTest, e, "straight", "", c), "hybrid/straight"),
                   path);
    return path;
  };
  const std::string a = shard(0, 2, config, env), b = shard(1, 2, config, env);
  auto merge = [](const std::vector<std::string>& paths) {
    std::vector<EvalShard> shards;
    for (const std::string& p : paths) shards.push_back(ReadEvalShard(p));
    return MergeEvalShards(shards, paths);
  };
  CHECK(merge({a, b}).episodes.size() == 4);
  REQUIRE_THROWS_WITH(merge({a}), "command line: shards: missing shard 1/2 of the set of " + a);
  REQUIRE_THROWS_WITH(merge({a, b, b}), b + ": shard: duplicate shard 1/2 (also in " + b + ")");
  EvaluationConfig other_seed = config;
  other_seed.seed = 11;
  const std::string c = shard(1, 2, other_seed, env);
  REQUIRE_THROWS_WITH(merge({a, c}),
                      c + ": fingerprint: differs from " + a +
                          "'s (fingerprint.seed: 10 vs 11): not shards of the same run");
  // Every env field is in the fingerprint, also one no flag sets.
  hybrid::EnvConfig longer = env;
  longer.max_steps = 121;
  const std::string d = shard(1, 2, config, longer);
  REQUIRE_THROWS_WITH(merge({a, d}),
                      Catch::Contains("fingerprint.env.max_steps: \"120\" vs \"121\""));
  // A shard of older code (another fingerprint version) is not merged with current ones.
  EvalShard old = ReadEvalShard(b);
  old.fingerprint["fingerprint_version"] = 1;
  const std::string b_old = dir + "/old.json";
  WriteEvalShard(old, b_old);
  REQUIRE_THROWS_WITH(merge({a, b_old}),
                      Catch::Contains("(fingerprint.fingerprint_version: 2 vs 1)"));
  const std::string e = shard(1, 3, config, env);
  REQUIRE_THROWS_WITH(merge({a, e}),
                      e + ": shards: shard 1/3 does not belong to the set of 2 of " + a);
  // Damaged files name the file and the key.
  Json j = Json::parse(Read(b));
  j["episodes"].erase(0);
  std::ofstream(dir + "/short.json") << j.dump();
  REQUIRE_THROWS_WITH(ReadEvalShard(dir + "/short.json"),
                      dir + "/short.json: episodes: expected 2 rows for shard 1/2 of 4 episodes");
  j = Json::parse(Read(b));
  j["episodes"][1]["outcome"] = "crash";
  std::ofstream(dir + "/bad.json") << j.dump();
  REQUIRE_THROWS_WITH(
      ReadEvalShard(dir + "/bad.json"),
      dir + "/bad.json: episodes[1].outcome: expected success, collision or timeout, got 'crash'");
  std::ofstream(dir + "/text.json") << "not json";
  REQUIRE_THROWS_WITH(ReadEvalShard(dir + "/text.json"),
                      Catch::StartsWith(dir + "/text.json: not a shard file"));
}

TEST_CASE("Merged bench shards write the unsharded bench's files", "[shard][bench]") {
  const std::string dir = TempDir("bench_shards");
  const std::string env_path = WriteEnv(dir);
  const hybrid::EnvConfig env = hybrid::LoadEnvConfig(env_path);
  for (int seed = 1; seed <= 5; ++seed) {
    WriteAgent(dir + "/sac_s" + std::to_string(seed) + ".ckpt", 100 + seed, env);
  }
  std::ofstream(dir + "/bench.yaml")
      << "scenario: " << kTest << "\nepisodes: 5\nseed: 900\nsupervisor: " << kSource
      << "/configs/supervisor.yaml\nmethods:\n"
      << "  - {name: hybrid/potential_field+supervisor, controller: potential_field, env: "
         "env.yaml, supervisor: true}\n"
      << "  - {name: learned/sac, checkpoint: \"sac_s{seed}.ckpt\", seeds: [1, 2, 3, 4, 5], env: "
         "env.yaml}\n"
      << "  - {name: learned/sac+supervisor, checkpoint: \"sac_s{seed}.ckpt\", seeds: [4, 1], env: "
         "env.yaml, supervisor: true}\n"
      << "  - {name: learned/ghost, checkpoint: \"ghost_s{seed}.ckpt\", seeds: [1, 2], env: "
         "env.yaml}\n";
  const BenchConfig config = LoadBenchConfig(dir + "/bench.yaml");
  const BenchResult whole = RunBenchmark(config, dir + "/whole", 2);

  std::vector<BenchShard> shards;
  std::vector<std::string> dirs;
  for (int k : {1, 0}) {
    dirs.push_back(dir + "/shard_" + std::to_string(k));
    WriteBenchShard(RunBenchShard(config, ShardSpec{k, 2}, 1), dirs.back());
    shards.push_back(ReadBenchShard(dirs.back()));
  }
  const BenchResult merged = WriteBenchResults(MergeBenchShards(shards, dirs), dir + "/merged");
  CHECK(Read(dir + "/merged/episodes.csv") == Read(dir + "/whole/episodes.csv"));
  CHECK(WithoutTiming(Json::parse(Read(dir + "/merged/summary.json"))) ==
        WithoutTiming(Json::parse(Read(dir + "/whole/summary.json"))));
  CHECK(merged.table.substr(0, merged.table.find("learned")).size() > 0);

  // Seeds: per-seed rates, pooled rates over all seeds' episodes, intervals across seeds.
  const Json& sac = whole.summary["methods"]["learned/sac"];
  REQUIRE(sac["seeds"].size() == 5);
  CHECK(sac["episodes"] == 25);
  std::vector<double> success;
  double mean = 0;
  for (const Json& s : sac["seeds"]) {
    success.push_back(s["success_rate"].get<double>());
    mean += success.back() / 5;
  }
  CHECK(sac["seeds"][2]["seed"] == 3);
  CHECK(sac["seeds"][2]["checkpoint"] == dir + "/sac_s3.ckpt");
  CHECK(sac["success_rate"].get<double>() == Approx(mean));
  const Interval ci = BootstrapMeanInterval(success);
  CHECK(sac["success_rate_ci95"] == Json::array({ci.low, ci.high}));
  CHECK(sac["success_rate_iqm"].get<double>() == Approx(InterquartileMean(success)));
  const Json& supervised = whole.summary["methods"]["learned/sac+supervisor"];
  CHECK(supervised["seeds"][0]["seed"] == 4);  // in the order listed
  CHECK(supervised.contains("timeout_rate_ci95"));
  CHECK_FALSE(supervised.contains("timeout_rate_iqm"));  // fewer than 5 seeds
  CHECK_FALSE(whole.summary["methods"]["hybrid/potential_field+supervisor"].contains("seeds"));
  CHECK(whole.summary["skipped"]["learned/ghost"] ==
        "no checkpoint at " + dir + "/ghost_s1.ckpt and 1 more (train it: see models/README.md)");
  // Rows of a seed's run are named after it.
  const auto rows = testing::Lines(dir + "/whole/episodes.csv");
  CHECK(rows.size() == 1 + 5 + 25 + 10);
  CHECK(rows[6].rfind("learned/sac@seed1,900,", 0) == 0);
  CHECK(rows[31].rfind("learned/sac+supervisor@seed4,900,", 0) == 0);
  CHECK(whole.table.find("| learned/sac | ") != std::string::npos);

  // A shard of another bench (other episodes) is refused.
  BenchConfig other = config;
  other.episodes = 6;
  WriteBenchShard(RunBenchShard(other, ShardSpec{1, 2}, 1), dir + "/other_1");
  REQUIRE_THROWS_WITH(
      MergeBenchShards({shards[1], ReadBenchShard(dir + "/other_1")}, {dirs[1], dir + "/other_1"}),
      Catch::Contains(dir + "/other_1/shard.json: fingerprint: differs from " + dirs[1] +
                      "/shard.json's (fingerprint.episodes: 5 vs 6)"));
}

TEST_CASE("A bench row with seeds shows mean and interval", "[shard][bench]") {
  Json summary;
  summary["methods"]["a/sac"] = {{"success_rate", 0.9},
                                 {"collision_rate", 0.0},
                                 {"safety_violation_rate", 0.1},
                                 {"timeout_rate", 0.1},
                                 {"path_length_ratio", 1.2},
                                 {"min_clearance", {{"p5", 2.5}}},
                                 {"interventions_per_episode", 0.0},
                                 {"ms_per_step", 0.004},
                                 {"success_rate_ci95", {0.875, 0.925}},
                                 {"collision_rate_ci95", {0.0, 0.0}},
                                 {"timeout_rate_ci95", {0.075, 0.125}}};
  summary["skipped"] = Json::object();
  CHECK(ResultsTable(summary).find("| a/sac | 90.0 % [87.5, 92.5] | 0.0 % [0.0, 0.0] | 10.0 % | "
                                   "10.0 % [7.5, 12.5] | 1.200 |") != std::string::npos);
}

TEST_CASE("Bench seeds are checked when the config loads", "[shard][bench][errors]") {
  const std::string dir = TempDir("bench_seed_errors");
  const std::string env = kSource + "/configs/env/hybrid.yaml";
  auto load = [&](const std::string& method) {
    std::ofstream(dir + "/b.yaml") << "scenario: " << kTest << "\nmethods:\n  - " << method << "\n";
    return LoadBenchConfig(dir + "/b.yaml");
  };
  CHECK(load("{name: a, checkpoint: \"m{seed}.ckpt\", seeds: [3, 1], env: " + env + "}")
            .methods[0]
            .seeds == std::vector<int64_t>{3, 1});
  CHECK(SeedCheckpoint("runs/s{seed}/m{seed}.ckpt", 7) == "runs/s7/m7.ckpt");
  REQUIRE_THROWS_WITH(
      load("{name: a, checkpoint: m.ckpt, seeds: [1], env: " + env + "}"),
      dir +
          "/b.yaml: methods[0].checkpoint: with seeds, must hold {seed} (one checkpoint "
          "per seed), got 'm.ckpt'");
  REQUIRE_THROWS_WITH(load("{name: a, checkpoint: \"m{seed}.ckpt\", env: " + env + "}"),
                      Catch::Contains("methods[0].seeds: missing: the checkpoint"));
  REQUIRE_THROWS_WITH(
      load("{name: a, checkpoint: \"m{seed}.ckpt\", seeds: [1, 1], env: " + env + "}"),
      dir + "/b.yaml: methods[0].seeds: expected a list of distinct integers >= 0, got [1, 1]");
  REQUIRE_THROWS_WITH(
      load("{name: a, checkpoint: \"m{seed}.ckpt\", seeds: [-2], env: " + env + "}"),
      Catch::Contains("methods[0].seeds: expected a list of distinct integers >= 0, got [-2]"));
  REQUIRE_THROWS_WITH(load("{name: a, controller: straight, seeds: [1], env: " + env + "}"),
                      Catch::Contains("methods[0].seeds: only for checkpoints"));
}

}  // namespace
}  // namespace uavnav::experiments
