// Fuzzes the supervisor config loader (hybrid::LoadSupervisorConfig).

#include <cstdint>
#include <stdexcept>

#include "fuzz_support.h"
#include "uavnav/hybrid/supervisor_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = uavnav::fuzz::WriteInput(data, size, "supervisor.yaml");
  try {
    uavnav::hybrid::LoadSupervisorConfig(path).Validate(path);
  } catch (const std::invalid_argument& e) {
    uavnav::fuzz::CheckMessage(e.what());
  }
  return 0;
}
