// Fuzzes the sweep file loader (hybrid::LoadSweepConfig).

#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "uavnav/hybrid/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return uavnav::fuzz::LoadOrReject(data, size, "sweep.yaml", [](const std::string& path) {
    uavnav::hybrid::LoadSweepConfig(path);
  });
}
