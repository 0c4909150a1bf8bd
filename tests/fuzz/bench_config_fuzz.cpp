// Fuzzes the bench config loader (hybrid::LoadBenchConfig).

#include <cstdint>
#include <stdexcept>

#include "fuzz_support.h"
#include "uavnav/hybrid/benchmark.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = uavnav::fuzz::WriteInput(data, size, "bench.yaml");
  try {
    uavnav::hybrid::LoadBenchConfig(path);
  } catch (const std::invalid_argument& e) {
    uavnav::fuzz::CheckMessage(e.what());
  }
  return 0;
}
