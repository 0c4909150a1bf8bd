// Fuzzes the env config loader (hybrid::LoadEnvConfig).

#include <cstdint>
#include <stdexcept>

#include "fuzz_support.h"
#include "uavnav/hybrid/env_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = uavnav::fuzz::WriteInput(data, size, "env.yaml");
  try {
    uavnav::hybrid::LoadEnvConfig(path).Validate(path);
  } catch (const std::invalid_argument& e) {
    uavnav::fuzz::CheckMessage(e.what());
  }
  return 0;
}
