#include "uavnav/core/random.h"

#include <sstream>
#include <stdexcept>

namespace uavnav::core {

std::string Rng::SaveState() const {
  std::ostringstream out;
  out << engine_;
  return out.str();
}

void Rng::LoadState(const std::string& state) {
  std::istringstream in(state);
  std::mt19937_64 engine;
  in >> engine;
  if (in.fail()) throw std::invalid_argument("Rng::LoadState: not a valid mt19937_64 state");
  engine_ = engine;
}

}  // namespace uavnav::core
