// uavnav eval --record, bench --record-episodes and view as a user runs them: files written,
// exit codes and the one-line refusals.
#include <sys/wait.h>

#include <array>
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "apps/cli_runner.h"
#include "test_files.h"
#include "uavnav/experiments/recording.h"

namespace {

using uavnav::testing::Cli;
using uavnav::testing::Run;

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int Lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// A fake bundle, so that these tests do not need node (the browser test uses the real one).
std::string FakeBundle(const std::string& dir) {
  const std::string path = dir + "/bundle.js";
  std::ofstream(path) << "window.uavnavFake = 1;\n";
  return path;
}

TEST_CASE("eval --record writes a recording of the first episodes", "[cli][recording]") {
  const std::string dir = uavnav::testing::TempDir("view_cli_record");
  const Run run = Cli("eval --controller straight --supervisor on --episodes 3 --no-reference --quiet --record " +
                      dir + "/rec.json --json");
  REQUIRE(run.exit_code == 0);
  const uavnav::experiments::Recording rec = uavnav::experiments::LoadRecording(dir + "/rec.json");
  REQUIRE(rec.episodes.size() == 3);  // default: all, up to 20
  CHECK(rec.episodes[0].method == "hybrid/straight+supervisor");
  CHECK(rec.episodes[2].seed == 1000002);
  CHECK(rec.reference_path_m.empty());  // --no-reference
  CHECK(rec.scenario.name == "paper_test");

  REQUIRE(Cli("eval --controller straight --episodes 3 --no-reference --quiet --record " + dir +
              "/two.json --record-episodes 2").exit_code == 0);
  CHECK(uavnav::experiments::LoadRecording(dir + "/two.json").episodes.size() == 2);
}

TEST_CASE("Bad recording flags are refused before any work", "[cli][recording]") {
  Run run = Cli("eval --controller straight --episodes 3 --record-episodes 2");
  CHECK(run.exit_code == 2);
  CHECK(run.err == "uavnav: command line: --record-episodes: needs --record FILE\n");
  run = Cli("eval --controller straight --episodes 3 --record /no/such/folder/rec.json");
  CHECK(run.exit_code == 2);
  CHECK(run.err == "uavnav: command line: --record: no folder '/no/such/folder' to write into\n");
  run = Cli("eval --controller straight --episodes 3 --record x.json --record-episodes 0");
  CHECK(run.exit_code == 2);
  CHECK(run.err == "uavnav: command line: --record-episodes: must be >= 1, got 0\n");
  run = Cli("bench --out /tmp/never --record-episodes -1");
  CHECK(run.exit_code == 2);
  CHECK(run.err == "uavnav: command line: --record-episodes: must be >= 0, got -1\n");
}

TEST_CASE("view --out writes one self-contained HTML file", "[cli][view]") {
  const std::string dir = uavnav::testing::TempDir("view_cli_out");
  REQUIRE(Cli("eval --controller straight --episodes 2 --no-reference --quiet --record " + dir +
              "/rec.json").exit_code == 0);
  const Run run = Cli("view " + dir + "/rec.json --out " + dir + "/v.html --bundle " + FakeBundle(dir));
  REQUIRE(run.exit_code == 0);
  const std::string html = Read(dir + "/v.html");
  // The data and the bundle inline, as classic scripts: nothing to fetch from file://.
  const std::string data =
      uavnav::experiments::ToJson(uavnav::experiments::LoadRecording(dir + "/rec.json")).dump();
  CHECK(html.find("<script>window.UAVNAV_RECORDING = " + data + ";</script>") != std::string::npos);
  CHECK(html.find("window.uavnavFake = 1;") != std::string::npos);
  CHECK(html.find("type=\"module\"") == std::string::npos);
  CHECK(html.find("src=") == std::string::npos);
}

TEST_CASE("view refuses bad recordings in one line naming the file", "[cli][view]") {
  const std::string dir = uavnav::testing::TempDir("view_cli_bad");
  const std::string bundle = " --bundle " + FakeBundle(dir);
  std::ofstream(dir + "/cut.json") << "{\"format\": \"uavnav-recording\", \"vers";
  Run run = Cli("view " + dir + "/cut.json --out " + dir + "/v.html" + bundle);
  CHECK(run.exit_code == 2);
  CHECK(Lines(run.err) == 1);
  CHECK_THAT(run.err, Catch::StartsWith("uavnav: " + dir + "/cut.json: not a JSON recording: parse error"));

  std::ofstream(dir + "/v3.json") << "{\"format\": \"uavnav-recording\", \"version\": 3}";
  run = Cli("view " + dir + "/v3.json --out " + dir + "/v.html" + bundle);
  CHECK(run.exit_code == 2);
  CHECK(run.err ==
        "uavnav: " + dir + "/v3.json: version: this build reads versions 1 to 2, got 3\n");

  std::ofstream(dir + "/csv.json") << "[1, 2]";
  run = Cli("view " + dir + "/csv.json --out " + dir + "/v.html" + bundle);
  CHECK(run.exit_code == 2);
  CHECK(run.err == "uavnav: " + dir + "/csv.json: (top level): expected an object, got [1,2]\n");
  CHECK_FALSE(std::ifstream(dir + "/v.html").good());  // nothing written

  run = Cli("view " + dir + "/missing.json --out " + dir + "/v.html" + bundle);
  CHECK(run.exit_code == 2);
  CHECK(run.err == "uavnav: " + dir + "/missing.json: cannot read the file\n");
}

TEST_CASE("view says when a recording is too big to inline, and when the viewer is not built",
          "[cli][view]") {
  const std::string dir = uavnav::testing::TempDir("view_cli_big");
  REQUIRE(Cli("eval --controller straight --episodes 1 --no-reference --quiet --record " + dir +
              "/rec.json").exit_code == 0);
  Run run = Cli("view " + dir + "/rec.json --out " + dir + "/v.html --max-inline-mb 0.001 --bundle " +
                FakeBundle(dir));
  CHECK(run.exit_code == 2);
  CHECK(Lines(run.err) == 1);
  CHECK_THAT(run.err, Catch::Contains("too big to inline into one HTML file (limit 0.001 MB, --max-inline-mb)"));
  CHECK_THAT(run.err, Catch::EndsWith("serve it instead: uavnav view " + dir + "/rec.json --serve 8000\n"));
  CHECK_FALSE(std::ifstream(dir + "/v.html").good());

  run = Cli("view " + dir + "/rec.json --out " + dir + "/v.html", "UAVNAV_VIEWER_BUNDLE=" + dir + "/none.js");
  CHECK(run.exit_code == 1);
  CHECK(run.err == "uavnav: error: the viewer is not built: no bundle at " + dir +
                       "/none.js (from UAVNAV_VIEWER_BUNDLE); scripts/setup builds it when node and "
                       "npm are installed\n");
  run = Cli("view " + dir + "/rec.json");
  CHECK(run.exit_code == 2);
  CHECK(run.err == "uavnav: command line: --out: give --out FILE.html or --serve PORT\n");
  run = Cli("view " + dir + "/rec.json --serve 70000");
  CHECK(run.exit_code == 2);
  CHECK(run.err == "uavnav: command line: --serve: expected a port in [0, 65535], got 70000\n");
}

}  // namespace
