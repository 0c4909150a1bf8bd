// `uavnav export --format policy|onnx|c` as a user runs it: what it writes and how it refuses
// bad input (one line, exit code 2, nothing left behind). The files' agreement with the
// library's actions in OpenCV and gcc: tests/export.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_runner.h"
#include "test_files.h"
#include "uavnav/policy/agent.h"

namespace {

namespace fs = std::filesystem;
using uavnav::testing::Cli;
using uavnav::testing::Run;

const std::string kNavigator = std::string(UAVNAV_SOURCE_DIR) + "/models/navigator_sac.ckpt";

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// One line on stderr, exit code 2, and no file at `out` (nor its temporary).
void CheckRefused(const Run& run, const std::string& out, const std::string& message) {
  INFO(run.err);
  CHECK(run.exit_code == 2);
  CHECK(run.err == "uavnav: " + message + "\n");
  CHECK(run.out.empty());
  CHECK_FALSE(fs::exists(out));
  CHECK_FALSE(fs::exists(out + ".tmp"));
}

TEST_CASE("export --format onnx and c write the navigator with its metadata", "[cli][export]") {
  const std::string dir = uavnav::testing::TempDir("cli_export_formats");
  const Run onnx =
      Cli("export --checkpoint " + kNavigator + " --format onnx --out " + dir + "/nav.onnx");
  REQUIRE(onnx.exit_code == 0);
  CHECK(onnx.out.find("-> " + dir + "/nav.onnx (onnx, ") != std::string::npos);
  const std::string model = Read(dir + "/nav.onnx");
  // 59 -> 256 -> 256 -> 3 floats: 82 435 parameters, 4 bytes each, plus the graph.
  CHECK(model.size() > 4 * 82435);
  CHECK(model.size() < 4 * 82435 + 8000);
  for (const std::string text : {"uavnav.observation", "egocentric (59 floats", "uavnav.action",
                                 "v_x = 1.5 a_x, v_y = 1.5 a_y, v_z = -0.75 + 0.75 (a_z + 1) m/s",
                                 "goal-aligned frame", "env.action_repeat"}) {
    INFO(text);
    CHECK(model.find(text) != std::string::npos);
  }

  const Run c = Cli("export --checkpoint " + kNavigator + " --format c --name navigator --out " +
                    dir + "/navigator.h");
  REQUIRE(c.exit_code == 0);
  const std::string header = Read(dir + "/navigator.h");
  CHECK(header.rfind("/*\n * navigator.h: the deterministic policy of ", 0) == 0);
  CHECK(header.find(" *   uavnav.checkpoint = " + kNavigator + " (CRC-32 ") != std::string::npos);
  for (const std::string text :
       {"#define NAVIGATOR_OBSERVATION_DIM 59\n", "#define NAVIGATOR_ACTION_DIM 3\n",
        "static inline void navigator_act(", "Observation: `egocentric`, 59 floats",
        "env.observation = egocentric", "59 -> 256 (ReLU) -> 256 (ReLU) -> 3 (tanh)"}) {
    INFO(text);
    CHECK(header.find(text) != std::string::npos);
  }

  // The default stays the library's policy file.
  const Run policy = Cli("export --checkpoint " + kNavigator + " --out " + dir + "/nav.policy");
  REQUIRE(policy.exit_code == 0);
  CHECK(uavnav::policy::ReadCheckpointInfo(dir + "/nav.policy").policy_only);
}

TEST_CASE("export refuses bad input with one line and exit code 2", "[cli][export]") {
  const std::string dir = uavnav::testing::TempDir("cli_export_errors");
  const std::string out = dir + "/x.onnx";
  CheckRefused(Cli("export --checkpoint " + kNavigator + " --format tflite --out " + out), out,
               "command line: --format: must be one of policy, onnx, c, got 'tflite'");
  CheckRefused(Cli("export --checkpoint " + kNavigator + " --format onnx --out " + dir +
                   "/no/such/folder/x.onnx"),
               dir + "/no/such/folder/x.onnx",
               "command line: --out: no folder '" + dir + "/no/such/folder' to write into");
  CheckRefused(Cli("export --checkpoint " + kNavigator + " --format c --name 2fast --out " + out),
               out,
               "command line: --name: must be a C identifier (a letter or '_', then letters, "
               "digits or '_'), got '2fast'");
  for (const std::string format : {"policy", "onnx", "c"}) {
    INFO(format);
    const Run missing =
        Cli("export --checkpoint " + dir + "/none.ckpt --format " + format + " --out " + out);
    CHECK(missing.exit_code == 2);
    CHECK(missing.err.rfind("uavnav: " + dir + "/none.ckpt: ", 0) == 0);
    CHECK(missing.err.find('\n') == missing.err.size() - 1);
    CHECK_FALSE(fs::exists(out));
  }
  // A checkpoint cut short and one with a flipped byte (the CRC catches it).
  const std::string bytes = Read(kNavigator);
  std::ofstream(dir + "/short.ckpt", std::ios::binary) << bytes.substr(0, bytes.size() - 100);
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x20;
  std::ofstream(dir + "/flipped.ckpt", std::ios::binary) << flipped;
  for (const std::string bad : {"short", "flipped"}) {
    for (const std::string format : {"onnx", "c"}) {
      INFO(bad << " " << format);
      const Run run = Cli("export --checkpoint " + dir + "/" + bad + ".ckpt --format " + format +
                          " --out " + out);
      CHECK(run.exit_code == 2);
      CHECK(run.err.rfind("uavnav: " + dir + "/" + bad + ".ckpt: ", 0) == 0);
      CHECK(run.err.find('\n') == run.err.size() - 1);
      CHECK_FALSE(fs::exists(out));
    }
  }
}

}  // namespace
