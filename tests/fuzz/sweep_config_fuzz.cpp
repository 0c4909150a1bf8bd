// Fuzzes the sweep file loader (experiments::LoadSweepConfig).

#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "uavnav/experiments/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return uavnav::fuzz::LoadOrReject(data, size, "sweep.yaml", [](const std::string& path) {
    uavnav::experiments::LoadSweepConfig(path);
  });
}
