#pragma once
// Shared by the libFuzzer harnesses of tests/fuzz (README "Sanitizers and fuzzing").
//
// Every harness feeds one input to a public loader and accepts exactly two results: the input
// loads, or it is rejected with the loader's documented error (std::invalid_argument, i.e.
// geometry::ConfigError, or policy::CheckpointError) whose message is one non-empty line (the
// CLI prints it as "uavnav: <message>", exit code 2; DESIGN §7). Anything else fails the run: a
// crash or sanitizer report, another exception type (it escapes the harness, std::terminate),
// a message that spans lines, or a broken round trip (Fail).

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace uavnav::fuzz {

/** Reports a finding and aborts (libFuzzer then saves the input as a crash artifact). */
[[noreturn]] inline void Fail(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

/** A rejected input's message must be one non-empty line. */
inline void CheckMessage(const char* message) {
  const std::string text = message;
  if (text.empty()) Fail("an error with an empty message");
  if (text.find_first_of("\n\r") != std::string::npos) {
    Fail("an error message that spans lines: " + text);
  }
}

/**
 * Writes the input to <temp>/uavnav_fuzz_<pid>/<name> (the loaders take paths) and returns the
 * path; the folder is removed at exit.
 */
inline std::string WriteInput(const uint8_t* data, size_t size, const std::string& name) {
  namespace fs = std::filesystem;
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("uavnav_fuzz_" + std::to_string(getpid()));
    fs::create_directories(d);
    std::atexit([] {
      std::error_code ignored;
      fs::remove_all(fs::temp_directory_path() / ("uavnav_fuzz_" + std::to_string(getpid())),
                     ignored);
    });
    return d;
  }();
  const std::string path = (dir / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) Fail("cannot write the input file " + path);
  return path;
}

/**
 * The body of a config harness: writes the input to `name`, calls `load(path)` and accepts a
 * load or a one-line std::invalid_argument.
 */
template <typename Load>
int LoadOrReject(const uint8_t* data, size_t size, const std::string& name, const Load& load) {
  const std::string path = WriteInput(data, size, name);
  try {
    load(path);
  } catch (const std::invalid_argument& e) {
    CheckMessage(e.what());
  }
  return 0;
}

}  // namespace uavnav::fuzz
