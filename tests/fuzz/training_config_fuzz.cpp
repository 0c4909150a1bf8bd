// Fuzzes the training config loader (hybrid::LoadTrainingConfig).

#include <cstdint>
#include <stdexcept>

#include "fuzz_support.h"
#include "uavnav/hybrid/training.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = uavnav::fuzz::WriteInput(data, size, "train.yaml");
  try {
    uavnav::hybrid::LoadTrainingConfig(path).Validate(path);
  } catch (const std::invalid_argument& e) {
    uavnav::fuzz::CheckMessage(e.what());
  }
  return 0;
}
