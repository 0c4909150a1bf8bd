// Fuzzes the sweep file loader (hybrid::LoadSweepConfig).

#include <cstdint>
#include <stdexcept>

#include "fuzz_support.h"
#include "uavnav/hybrid/sweep.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = uavnav::fuzz::WriteInput(data, size, "sweep.yaml");
  try {
    uavnav::hybrid::LoadSweepConfig(path);
  } catch (const std::invalid_argument& e) {
    uavnav::fuzz::CheckMessage(e.what());
  }
  return 0;
}
