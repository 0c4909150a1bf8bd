// Fuzzes the env config loader (hybrid::LoadEnvConfig).

#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "uavnav/hybrid/env_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return uavnav::fuzz::LoadOrReject(data, size, "env.yaml", [](const std::string& path) {
    uavnav::hybrid::LoadEnvConfig(path).Validate(path);
  });
}
