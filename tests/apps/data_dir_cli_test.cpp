// The CLI's default files and its build identity as a user meets them (issue 31): run from an
// empty folder outside the source tree, the build's binary finds its defaults in its data
// folder (<build>/share/uavnav), --data-dir and UAVNAV_DATA_DIR override it, typed paths are
// read as given, --version names the build, and the files it writes carry that string.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "apps/cli_runner.h"
#include "uavnav/core/build_info.h"
#include "uavnav/experiments/recording.h"

namespace {

namespace fs = std::filesystem;
using uavnav::testing::CliIn;
using uavnav::testing::Run;

// An empty working folder of its own, with a data folder "mine" whose default scenario is the
// empty world (so that a run that reads it says so by the scenario's name).
struct EmptyFolder {
  fs::path dir = fs::temp_directory_path() / ("uavnav_data_dir_cli_" + std::to_string(getpid()));
  EmptyFolder() {
    fs::remove_all(dir);
    fs::create_directories(dir / "mine" / "configs" / "scenarios");
    fs::copy_file(fs::path(UAVNAV_SOURCE_DIR) / "configs" / "scenarios" / "empty.yaml",
                  dir / "mine" / "configs" / "scenarios" / "paper_test.yaml");
    dir = fs::canonical(dir);
  }
  ~EmptyFolder() { fs::remove_all(dir); }
  Run Cli(const std::string& args, const std::string& env = "") const {
    return CliIn(dir.string(), args, env);
  }
};

std::string SceneName(const Run& run) {
  REQUIRE(run.exit_code == 0);
  return nlohmann::json::parse(run.out)["name"].get<std::string>();
}

TEST_CASE("uavnav --version prints the build's one line", "[cli]") {
  const EmptyFolder f;
  for (const std::string args : {"--version", "scene --version"}) {
    const Run run = f.Cli(args);
    CHECK(run.exit_code == 0);
    CHECK(run.out == uavnav::core::VersionString() + "\n");
    CHECK(run.err.empty());
  }
}

TEST_CASE("Defaults come from the data folder when the working folder has none", "[cli]") {
  const EmptyFolder f;
  // The build's data folder: <build>/share/uavnav, links to the source tree's configs/.
  CHECK(SceneName(f.Cli("scene --json")) == "paper_test");
  const Run help = f.Cli("--help");
  const fs::path build_data =
      fs::canonical(fs::path(UAVNAV_BINARY_DIR) / "apps").parent_path() / "share" / "uavnav";
  CHECK_THAT(help.out, Catch::Contains("Data folder now: " + build_data.string() + "\n"));
  // --data-dir (before or after the subcommand) and UAVNAV_DATA_DIR override it.
  CHECK(SceneName(f.Cli("--data-dir mine scene --json")) == "empty");
  CHECK(SceneName(f.Cli("scene --data-dir mine --json")) == "empty");
  CHECK(SceneName(f.Cli("scene --json", "UAVNAV_DATA_DIR=mine")) == "empty");
  CHECK(
      SceneName(f.Cli("--data-dir " + std::string(UAVNAV_BINARY_DIR) + "/share/uavnav scene --json",
                      "UAVNAV_DATA_DIR=mine")) == "paper_test");
  // The working folder first: its own configs/ wins over every data folder.
  CHECK(SceneName(CliIn((f.dir / "mine").string(), "scene --json")) == "empty");
  CHECK(SceneName(CliIn((f.dir / "mine").string(), "--data-dir " + std::string(UAVNAV_BINARY_DIR) +
                                                       "/share/uavnav scene --json")) == "empty");
  // Every subcommand with a default file: plan, clearance, eval, eval --model.
  Run run = f.Cli("plan --data-dir mine --json");
  REQUIRE(run.exit_code == 0);
  CHECK(nlohmann::json::parse(run.out)["scenario"] == "empty");
  run = f.Cli("clearance --time 0 --point 30,30,7.5 --json");
  REQUIRE(run.exit_code == 0);
  run = f.Cli("eval --controller straight --episodes 2 --no-reference --quiet --json");
  REQUIRE(run.exit_code == 0);
  CHECK(nlohmann::json::parse(run.out)["scenario"] == "paper_test");
  run = f.Cli("eval --model navigator_sac --episodes 2 --no-reference --quiet --json");
  REQUIRE(run.exit_code == 0);
  CHECK(nlohmann::json::parse(run.out)["method"] == "navigator/sac");
}

TEST_CASE("Typed paths are read as given, and bad data folders are refused", "[cli]") {
  const EmptyFolder f;
  struct Case {
    std::string args, env, message;
  };
  const std::string dir = f.dir.string();
  const std::vector<Case> cases = {
      // A path the user typed is not looked up in the data folder.
      {"scene --scenario configs/scenarios/paper_test.yaml", "",
       "uavnav: configs/scenarios/paper_test.yaml: cannot read file: No such file or directory\n"},
      {"eval --checkpoint models/navigator_sac.ckpt --episodes 1", "", "models/navigator_sac.ckpt"},
      {"--data-dir " + dir + "/none scene", "",
       "uavnav: --data-dir: not a folder: '" + dir + "/none'\n"},
      {"scene", "UAVNAV_DATA_DIR=" + dir + "/none",
       "uavnav: configs/scenarios/paper_test.yaml: not in the working folder " + dir +
           " nor in the data folder " + dir +
           "/none (UAVNAV_DATA_DIR); give the file, or the data folder with --data-dir DIR or "
           "UAVNAV_DATA_DIR\n"},
      {"--data-dir mine bench --out b", "",
       "uavnav: configs/bench.yaml: not in the working folder " + dir +
           " nor in the data folder mine (--data-dir); give the file, or the data folder with "
           "--data-dir DIR or UAVNAV_DATA_DIR\n"},
      {"eval --model nothing --episodes 1", "",
       "uavnav: models/nothing.ckpt: not in the working folder"},
      {"eval --model ../models/navigator_sac --episodes 1", "",
       "uavnav: command line: --model: expected a shipped model's name (e.g. navigator_sac), "
       "got '../models/navigator_sac'\n"},
      {"eval --model navigator_sac --controller straight", "", "excludes"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const Run run = f.Cli(c.args, c.env);
    CHECK(run.exit_code == 2);
    CHECK(run.out.empty());
    CHECK_THAT(run.err, Catch::Contains(c.message));
    CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
  }
  // The viewer bundle too: a data folder without one says where it looked.
  Run run =
      f.Cli("eval --controller straight --episodes 1 --no-reference --quiet --record rec.json");
  REQUIRE(run.exit_code == 0);
  run = f.Cli("--data-dir mine view rec.json --out v.html");
  CHECK(run.exit_code == 1);
  CHECK(run.err ==
        "uavnav: error: the viewer is not built: no bundle viewer/uavnav_viewer.js: not in the "
        "working folder " +
            dir +
            " nor in the data folder mine (--data-dir); give the file, or "
            "the data folder with --data-dir DIR or UAVNAV_DATA_DIR; scripts/setup builds it when "
            "node and npm are installed\n");
}

TEST_CASE("Recordings and shard files carry the build's version string", "[cli]") {
  const EmptyFolder f;
  const Run run = f.Cli(
      "eval --controller straight --episodes 2 --no-reference --quiet "
      "--record rec.json --out shard.json");
  REQUIRE(run.exit_code == 0);
  std::ifstream shard(f.dir / "shard.json");
  CHECK(nlohmann::json::parse(shard)["uavnav_version"] == uavnav::core::VersionString());
  const uavnav::experiments::Recording rec =
      uavnav::experiments::LoadRecording((f.dir / "rec.json").string());
  CHECK(rec.uavnav_version == uavnav::core::VersionString());
  // A recording written before the field existed still loads, with no version.
  std::ifstream in(f.dir / "rec.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j.erase("uavnav_version");
  std::ofstream(f.dir / "old.json") << j.dump();
  CHECK(uavnav::experiments::LoadRecording((f.dir / "old.json").string()).uavnav_version.empty());
}

}  // namespace
