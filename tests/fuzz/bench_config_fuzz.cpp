// Fuzzes the bench config loader (experiments::LoadBenchConfig).

#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "uavnav/experiments/benchmark.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return uavnav::fuzz::LoadOrReject(data, size, "bench.yaml", [](const std::string& path) {
    uavnav::experiments::LoadBenchConfig(path);
  });
}
