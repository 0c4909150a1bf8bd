// Fuzzes the supervisor config loader (hybrid::LoadSupervisorConfig).

#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "uavnav/hybrid/supervisor_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return uavnav::fuzz::LoadOrReject(data, size, "supervisor.yaml", [](const std::string& path) {
    uavnav::hybrid::LoadSupervisorConfig(path).Validate(path);
  });
}
