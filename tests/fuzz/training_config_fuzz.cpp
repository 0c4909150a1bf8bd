// Fuzzes the training config loader (experiments::LoadTrainingConfig).

#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "uavnav/experiments/training.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return uavnav::fuzz::LoadOrReject(data, size, "train.yaml", [](const std::string& path) {
    uavnav::experiments::LoadTrainingConfig(path).Validate(path);
  });
}
