// Fuzzes the training config loader (hybrid::LoadTrainingConfig).

#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "uavnav/hybrid/training.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return uavnav::fuzz::LoadOrReject(data, size, "train.yaml", [](const std::string& path) {
    uavnav::hybrid::LoadTrainingConfig(path).Validate(path);
  });
}
