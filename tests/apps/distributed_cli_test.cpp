// The CLI of DESIGN §11 as a user runs it: eval/bench shards and merge, sweeps, export.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

using uavnav::testing::Cli;
using uavnav::testing::Run;

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string TempDir(const std::string& name) {
  const fs::path dir = fs::path(UAVNAV_BINARY_DIR) / "test_tmp" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

// Output without its timing: the ms/step figures (last field of the line naming them).
std::string WithoutTiming(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    const size_t at = line.find("ms/step");
    if (at != std::string::npos) line = line.substr(0, line.rfind("   ", at));
    if (line.rfind("| ", 0) == 0) line = line.substr(0, line.rfind(" | ", line.size() - 3));  // table's last column
    out += line + "\n";
  }
  return out;
}

Json Untimed(Json j) {
  if (j.is_object()) {
    j.erase("ms_per_step");
    for (auto& [key, value] : j.items()) value = Untimed(value);
  }
  return j;
}

const std::string kEval = "eval --controller potential_field --episodes 9 --supervisor on --quiet";

TEST_CASE("eval shards merged print and write what the unsharded eval does", "[cli][shard]") {
  const std::string dir = TempDir("cli_eval_shards");
  const Run table = Cli(kEval + " --episodes-csv " + dir + "/whole.csv");
  const Run json = Cli(kEval + " --json");
  REQUIRE(table.exit_code == 0);
  REQUIRE(json.exit_code == 0);
  for (int k = 0; k < 2; ++k) {
    const Run shard = Cli(kEval + " --shard " + std::to_string(k) + "/2 --out " + dir + "/s" + std::to_string(k) + ".json");
    REQUIRE(shard.exit_code == 0);
    CHECK(shard.out.find("wrote shard " + std::to_string(k) + "/2") != std::string::npos);
  }
  const std::string shards = dir + "/s1.json " + dir + "/s0.json";
  const Run merged = Cli("merge " + shards + " --episodes-csv " + dir + "/merged.csv");
  REQUIRE(merged.exit_code == 0);
  CHECK(Read(dir + "/merged.csv") == Read(dir + "/whole.csv"));  // byte for byte
  CHECK(Read(dir + "/whole.csv").size() > 100);
  CHECK(WithoutTiming(merged.out) == WithoutTiming(table.out));
  CHECK(merged.out.find("supervisor:") != std::string::npos);
  const Run merged_json = Cli("merge " + shards + " --json");
  REQUIRE(merged_json.exit_code == 0);
  CHECK(Untimed(Json::parse(merged_json.out)) == Untimed(Json::parse(json.out)));

  // Refusals: one line naming the shard, exit 2.
  REQUIRE(Cli(kEval + " --seed 5 --shard 1/2 --out " + dir + "/other.json").exit_code == 0);
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           {"merge " + dir + "/s0.json", "missing shard 1/2 of the set of " + dir + "/s0.json"},
           {"merge " + dir + "/s0.json " + dir + "/s0.json", dir + "/s0.json: shard: duplicate shard 0/2"},
           {"merge " + dir + "/s0.json " + dir + "/other.json", dir + "/other.json: fingerprint: differs from"},
           {"merge " + dir + "/none.json", dir + "/none.json: cannot read the shard file"},
           {kEval + " --shard 2/2 --out " + dir + "/x.json", "--shard: expected K/N with 0 <= K < N, got '2/2'"},
           {kEval + " --shard 0/2", "--shard: needs --out"},
           {kEval + " --shard 0/2 --out " + dir + "/x.json --episodes-csv " + dir + "/x.csv",
            "--episodes-csv: not with --shard"},
       }) {
    INFO(c.args);
    const Run run = Cli(c.args);
    CHECK(run.exit_code == 2);
    CHECK(run.err.find(c.message) != std::string::npos);
    CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
  }
}

TEST_CASE("Shards of a generated suite merge to the unsharded eval (per-layout references)", "[cli][shard]") {
  const std::string dir = TempDir("cli_eval_layout_shards");
  const std::string eval = "eval --controller straight --supervisor on --scenario "
                           "configs/scenarios/generated_test.yaml --episodes 12 --quiet --json";
  const Run whole = Cli(eval + " --episodes-csv " + dir + "/whole.csv");
  REQUIRE(whole.exit_code == 0);
  for (int k = 0; k < 2; ++k) {
    REQUIRE(Cli(eval + " --shard " + std::to_string(k) + "/2 --out " + dir + "/s" + std::to_string(k) + ".json")
                .exit_code == 0);
  }
  const Run merged = Cli("merge " + dir + "/s0.json " + dir + "/s1.json --json --episodes-csv " + dir + "/merged.csv");
  REQUIRE(merged.exit_code == 0);
  const Json a = Untimed(Json::parse(whole.out)), b = Untimed(Json::parse(merged.out));
  CHECK(a["reference"] == "per_layout");
  CHECK(b == a);
  CHECK(Read(dir + "/merged.csv") == Read(dir + "/whole.csv"));
}

TEST_CASE("bench shards merged write the unsharded bench's files", "[cli][shard]") {
  const std::string dir = TempDir("cli_bench_shards");
  const std::string source = UAVNAV_SOURCE_DIR;
  std::ofstream(dir + "/bench.yaml")
      << "scenario: " << source << "/configs/scenarios/paper_test.yaml\nepisodes: 5\nseed: 31\n"
      << "methods:\n  - {name: hybrid/straight, controller: straight, env: " << source << "/configs/env/hybrid.yaml}\n"
      << "  - {name: hybrid/straight+supervisor, controller: straight, env: " << source
      << "/configs/env/hybrid.yaml, supervisor: true}\n";
  const Run whole = Cli("bench --config " + dir + "/bench.yaml --out " + dir + "/whole --quiet");
  REQUIRE(whole.exit_code == 0);
  for (int k = 0; k < 3; ++k) {
    REQUIRE(Cli("bench --config " + dir + "/bench.yaml --quiet --shard " + std::to_string(k) + "/3 --out " + dir +
                "/shard_" + std::to_string(k)).exit_code == 0);
  }
  const Run merged = Cli("merge --bench " + dir + "/shard_2 " + dir + "/shard_0 " + dir + "/shard_1 --out " + dir + "/merged");
  REQUIRE(merged.exit_code == 0);
  CHECK(Read(dir + "/merged/episodes.csv") == Read(dir + "/whole/episodes.csv"));
  CHECK(Untimed(Json::parse(Read(dir + "/merged/summary.json"))) == Untimed(Json::parse(Read(dir + "/whole/summary.json"))));
  CHECK(WithoutTiming(Read(dir + "/merged/summary.md")) == WithoutTiming(Read(dir + "/whole/summary.md")));
  CHECK(WithoutTiming(merged.out) == WithoutTiming(whole.out));
  const Run missing = Cli("merge --bench " + dir + "/shard_0 " + dir + "/shard_2 --out " + dir + "/m2");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("missing shard 1/3 of the set of " + dir + "/shard_0/shard.json") != std::string::npos);
}

TEST_CASE("sweep --local 2 runs a 5-seed sweep end to end; its merged bench has intervals", "[cli][sweep]") {
  const std::string dir = TempDir("cli_sweep_local");
  const Run plan = Cli("sweep --config configs/sweeps/tiny.yaml --out " + dir + " --plan");
  REQUIRE(plan.exit_code == 0);
  CHECK(plan.out.find("train:4   tiny_sac.yaml seed 5") != std::string::npos);
  CHECK(plan.out.find("eval:1") != std::string::npos);
  CHECK(plan.out.find("[to do]") != std::string::npos);
  const Run run = Cli("sweep --config configs/sweeps/tiny.yaml --out " + dir + " --local 2");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const Json summary = Json::parse(Read(dir + "/bench/summary.json"));
  const Json& m = summary["methods"]["tiny_sac"];
  CHECK(m["episodes"] == 100);
  REQUIRE(m["seeds"].size() == 5);
  for (const char* key : {"success_rate_ci95", "collision_rate_ci95", "timeout_rate_ci95"}) {
    INFO(key);
    REQUIRE(m[key].size() == 2);
    CHECK(m[key][0].get<double>() <= m[key][1].get<double>());
  }
  CHECK(m.contains("success_rate_iqm"));
  CHECK(Read(dir + "/bench/summary.md").find("| tiny_sac | ") != std::string::npos);
  // Everything is done now: the plan says so, and a second run skips every task.
  const Run again = Cli("sweep --config configs/sweeps/tiny.yaml --out " + dir + " --plan");
  CHECK(again.out.find("[to do") == std::string::npos);
  CHECK(Cli("sweep --config configs/sweeps/tiny.yaml --out " + dir + " --local 2").exit_code == 0);
  CHECK(Read(dir + "/logs/train_0.log").find("done already") != std::string::npos);
  CHECK(Read(dir + "/logs/eval_1.log").find("done already") != std::string::npos);
}

TEST_CASE("export writes a policy-only file that eval flies identically", "[cli][export]") {
  const std::string dir = TempDir("cli_export");
  const std::string model = std::string(UAVNAV_SOURCE_DIR) + "/models/hybrid_sac.ckpt";
  const Run run = Cli("export --checkpoint " + model + " --out " + dir + "/sac.policy");
  REQUIRE(run.exit_code == 0);
  const auto full = fs::file_size(model), policy = fs::file_size(dir + "/sac.policy");
  CHECK(policy * 5 < full);  // actor alone: no critics, targets or optimiser moments
  const std::string eval = " --episodes 6 --supervisor on --json --quiet --episodes-csv ";
  const Run a = Cli("eval --checkpoint " + model + eval + dir + "/a.csv");
  const Run b = Cli("eval --checkpoint " + dir + "/sac.policy" + eval + dir + "/b.csv");
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  CHECK(Untimed(Json::parse(a.out)) == Untimed(Json::parse(b.out)));
  CHECK(Read(dir + "/a.csv") == Read(dir + "/b.csv"));
  const Run bad = Cli("export --checkpoint " + dir + "/none.ckpt --out " + dir + "/x.policy");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find(dir + "/none.ckpt") != std::string::npos);
}

TEST_CASE("The new subcommands have --help", "[cli]") {
  for (const std::string cmd : {"merge", "sweep", "export"}) {
    INFO(cmd);
    const Run run = Cli(cmd + " --help");
    CHECK(run.exit_code == 0);
    CHECK(run.out.size() > 300);
  }
}

}  // namespace
