// Fuzzes the bench config loader (hybrid::LoadBenchConfig).

#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "uavnav/hybrid/benchmark.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return uavnav::fuzz::LoadOrReject(data, size, "bench.yaml", [](const std::string& path) {
    uavnav::hybrid::LoadBenchConfig(path);
  });
}
