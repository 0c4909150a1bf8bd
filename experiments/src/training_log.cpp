#include <fstream>

#include "training_internal.h"
#include "uavnav/core/atomic_file.h"
#include "uavnav/core/config_error.h"

namespace uavnav::experiments::internal {

const char* const kTrainingLogHeader =
    "episode,env_steps,return,outcome,reward_ma50,success_rate_50,epsilon,lr,alpha,wall_seconds";

std::vector<std::string> TruncateLog(const std::string& path, int64_t rows) {
  std::vector<std::string> kept;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (static_cast<int64_t>(kept.size()) < rows && std::getline(in, line)) kept.push_back(line);
  in.close();
  std::string text = std::string(kTrainingLogHeader) + "\n";
  for (const auto& row : kept) text += row + "\n";
  core::WriteFileAtomically(path, text);
  return kept;
}

void AppendToFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::app | std::ios::binary);
  out << text << std::flush;
  if (!out) throw core::ConfigError(path, "", "cannot append to the file");
}

}  // namespace uavnav::experiments::internal
