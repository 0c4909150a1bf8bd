#pragma once
// Runs the uavnav executable as a user does, from the repository root, capturing stdout and
// stderr separately. Each test process writes stderr to its own file, so that ctest -j runs the
// test cases (one process each) side by side.
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include <catch2/catch.hpp>

namespace uavnav::testing {

struct Run {
  int exit_code = -1;
  std::string out, err;
};

// Runs uavnav from folder `dir`; `env` holds variable assignments put before the command
// (e.g. "UAVNAV_VIEWER_BUNDLE=x").
inline Run CliIn(const std::string& dir, const std::string& args, const std::string& env = "") {
  const std::string err_file = std::string(UAVNAV_BINARY_DIR) + "/cli_test_stderr." +
                               std::to_string(static_cast<long>(getpid())) + ".txt";
  const std::string command =
      "cd " + dir + " && " + env + " " + UAVNAV_CLI + " " + args + " 2>" + err_file;
  Run run;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_file);
  std::stringstream text;
  text << err.rdbuf();
  run.err = text.str();
  std::remove(err_file.c_str());
  return run;
}

// Runs uavnav from the repository root, as a user of the checkout does.
inline Run Cli(const std::string& args, const std::string& env = "") {
  return CliIn(UAVNAV_SOURCE_DIR, args, env);
}

}  // namespace uavnav::testing
