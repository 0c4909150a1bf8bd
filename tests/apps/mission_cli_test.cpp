// `uavnav plan --episode-seed` on layout generators and fixed scenarios, and `uavnav eval`'s
// default env from any working folder, as a user runs them.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "apps/cli_runner.h"
#include "test_files.h"

namespace {

using uavnav::testing::Cli;
using uavnav::testing::CliIn;
using uavnav::testing::Run;
using Json = nlohmann::json;

const std::string kSource = UAVNAV_SOURCE_DIR;

TEST_CASE("plan --episode-seed plans the layout that episode flies", "[cli][plan]") {
  // Seeds 1000023 and 1000031: layouts 100002 and 100003 of missions_test (10 episodes each).
  for (const char* seed : {"1000023", "1000031"}) {
    INFO("episode seed " << seed);
    const Run plan = Cli("plan --scenario configs/scenarios/missions_test.yaml --episode-seed " +
                         std::string(seed) + " --time 0.2 --json");
    REQUIRE(plan.exit_code == 0);
    const Json p = Json::parse(plan.out);
    const Run scene = Cli("scene --scenario configs/scenarios/missions_test.yaml --seed " +
                          std::string(seed) + " --json");
    REQUIRE(scene.exit_code == 0);
    const Json s = Json::parse(scene.out);
    // The layout `scene --seed` shows (and eval flies): its name, its drawn mission.
    CHECK(p["scenario"] == s["name"]);
    CHECK(p["layout_index"] == s["layout_index"]);
    CHECK(p["episode_seed"].dump() == seed);
    CHECK(p["start"] == s["start"]);
    CHECK(p["goal"] == s["goal"]);
    if (p["status"] == "solved") {
      CHECK(p["waypoints"].front() == s["start"]);
      CHECK(p["waypoints"].back() == s["goal"]);
    }
  }
  const Json a = Json::parse(Cli("plan --scenario configs/scenarios/missions_test.yaml "
                                 "--episode-seed 1000023 --time 0.1 --json")
                                 .out);
  const Json b = Json::parse(Cli("plan --scenario configs/scenarios/missions_test.yaml "
                                 "--episode-seed 1000031 --time 0.1 --json")
                                 .out);
  CHECK(a["start"] != b["start"]);  // two layouts, two drawn missions
  // Text output names the layout.
  const Run text =
      Cli("plan --scenario configs/scenarios/generated_test.yaml --episode-seed "
          "1000000 --time 0.1");
  REQUIRE(text.exit_code == 0);
  CHECK_THAT(text.out, Catch::StartsWith("plan generated_test[100000]: "));
}

TEST_CASE("plan on a generator needs --episode-seed; on a fixed scenario it changes nothing",
          "[cli][plan][errors]") {
  Run run = Cli("plan --scenario configs/scenarios/generated_test.yaml --time 0.1");
  CHECK(run.exit_code == 2);
  CHECK(run.err ==
        "uavnav: uavnav plan: --episode-seed: missing: configs/scenarios/generated_test.yaml is a "
        "layout generator (layout: section); give --episode-seed N to plan the layout episode N "
        "flies\n");
  CHECK(run.out.empty());
  run = Cli("plan --scenario configs/scenarios/generated_test.yaml --episode-seed -1 --time 0.1");
  CHECK(run.exit_code == 2);
  CHECK(run.err == "uavnav: uavnav plan: --episode-seed: must be >= 0, got -1\n");
  // A fixed scenario: every episode has its static obstacles, so the plan is the file's; a note.
  run = Cli("plan --scenario configs/scenarios/paper_test.yaml --episode-seed 7 --time 0.1 --json");
  REQUIRE(run.exit_code == 0);
  CHECK(run.err ==
        "plan: note: configs/scenarios/paper_test.yaml is a fixed scenario: every episode has the "
        "same static obstacles, so --episode-seed changes nothing\n");
  const Json with = Json::parse(run.out);
  const Json without =
      Json::parse(Cli("plan --scenario configs/scenarios/paper_test.yaml --time 0.1 --json").out);
  CHECK(with.find("episode_seed") == with.end());
  CHECK(with["scenario"] == "paper_test");
  CHECK(with["start"] == without["start"]);
  CHECK(with["goal"] == without["goal"]);
  CHECK(with["start"].dump() == "[10.0,10.0,5.0]");
}

// The metrics of an eval --json, timing left out.
Json Metrics(const Run& run) {
  REQUIRE(run.exit_code == 0);
  Json j = Json::parse(run.out);
  j["metrics"].erase("ms_per_step");
  return j;
}

TEST_CASE("eval's default env is the built-in hybrid.yaml, from any working folder", "[cli]") {
  const std::string elsewhere = uavnav::testing::TempDir("eval_elsewhere");
  const std::string scenario = " --scenario " + kSource + "/configs/scenarios/paper_test.yaml";
  const std::string common = " --episodes 2 --no-reference --quiet --threads 1 --json";
  // A checkpoint: its recorded env settings over the built-in hybrid.yaml, from the repository
  // and from elsewhere alike.
  const std::string checkpoint = " --checkpoint " + kSource + "/models/navigator_sac.ckpt";
  const Json here = Metrics(Cli("eval" + checkpoint + scenario + common));
  CHECK(Metrics(CliIn(elsewhere, "eval" + checkpoint + scenario + common)) == here);
  CHECK(here["method"] == "navigator/sac");
  // A baseline: the built-in values are the file's (the same episodes, the same metrics).
  const std::string straight = "eval --controller straight --supervisor on" + scenario + common;
  const Json built_in = Metrics(CliIn(elsewhere, straight));
  CHECK(built_in == Metrics(Cli(straight + " --env configs/env/hybrid.yaml")));
  // Another env file does change them (the test can tell the envs apart).
  CHECK(built_in != Metrics(Cli(straight + " --env configs/env/navigator.yaml")));
  // Files named relative to the working folder are still that: a clear error elsewhere.
  const Run missing = CliIn(elsewhere, straight + " --env configs/env/hybrid.yaml");
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Catch::StartsWith("uavnav: configs/env/hybrid.yaml: cannot read"));
  const Run empty = Cli("eval --controller straight --env ''");
  CHECK(empty.exit_code == 2);
  CHECK(empty.err == "uavnav: command line: --env: expected an env config file, got ''\n");
}

}  // namespace
