#include "uavnav/ros/flight_map.h"

#include "uavnav/core/config_error.h"
#include "uavnav/geometry/episode_sample.h"
#include "uavnav/planning/layout_path_check.h"

namespace uavnav::ros {

std::shared_ptr<const geometry::Scenario> LoadFlightMap(const std::string& path,
                                                        std::optional<uint64_t> seed) {
  auto file = std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(path));
  if (!file->has_layout()) return file;
  if (!seed) {
    throw core::ConfigError(
        path, "seed", "a scenario with a layout: section needs the episode seed of its layout");
  }
  return geometry::SampleEpisode(*file, *seed, planning::MakeLayoutPathCheck()).layout;
}

}  // namespace uavnav::ros
