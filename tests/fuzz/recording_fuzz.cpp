// Fuzzes the recording loader (experiments::LoadRecording). A recording that loads must write back
// (ToJson) to JSON that loads to the same recording: the same text again (recording.h: "writing
// a loaded recording again gives the same text").

#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "fuzz_support.h"
#include "uavnav/experiments/recording.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = uavnav::fuzz::WriteInput(data, size, "recording.json");
  uavnav::experiments::Recording recording;
  try {
    recording = uavnav::experiments::LoadRecording(path);
  } catch (const std::invalid_argument& e) {
    uavnav::fuzz::CheckMessage(e.what());
    return 0;
  }
  const std::string text = uavnav::experiments::ToJson(recording).dump();
  std::string again;
  try {
    again = uavnav::experiments::ToJson(
                uavnav::experiments::RecordingFromJson(nlohmann::json::parse(text), "written"))
                .dump();
  } catch (const std::exception& e) {
    uavnav::fuzz::Fail(std::string("a loaded recording, written again, does not load: ") +
                       e.what());
  }
  if (again != text) {
    uavnav::fuzz::Fail("a loaded recording, written and loaded again, differs:\n" + text + "\n" +
                       again);
  }
  return 0;
}
