// Fuzzes the scenario loader (geometry::Scenario::LoadFile) including the `layout:` generator
// section. A loaded fixed scenario must export (ScenarioToYaml) to YAML that loads back; a
// generator small enough to run quickly (see SmallEnough) is also run: SampleLayout with the
// project's OMPL path check on a reduced iteration budget, then the generated layout's export
// must load back and an episode is drawn on it.

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "fuzz_support.h"
#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/planning/layout_path_check.h"

namespace {

using uavnav::geometry::LayoutSpec;
using uavnav::geometry::Scenario;

// Generation cost grows with the attempts, the obstacle counts, the samples per period and the
// world's size (the cut test samples the start-goal segment every 5 cm; OMPL checks motions
// every 0.1 m); run it only where one input stays well under libFuzzer's timeout.
bool SmallEnough(const Scenario& s) {
  const LayoutSpec& l = *s.layout();
  if ((s.bounds_max() - s.bounds_min()).maxCoeff() > 200.0) return false;
  if (l.max_attempts > 3 || l.constraints.samples_per_period > 512) return false;
  int statics = 0;
  for (const auto& kind : l.static_kinds) statics += kind.count.max;
  return statics <= 20 && l.dynamic_count.max <= 6;
}

const uavnav::geometry::LayoutPathCheck& PathCheck() {
  static const uavnav::geometry::LayoutPathCheck check = [] {
    uavnav::planning::PlannerConfig config = uavnav::planning::LayoutPathCheckPlanner();
    config.max_iterations = 100;
    config.time_limit_s = 0.1;
    return uavnav::planning::MakeLayoutPathCheck(config);
  }();
  return check;
}

// The export of a valid fixed scenario is a valid scenario (ScenarioToYaml's contract).
void CheckExportLoads(const Scenario& s) {
  const std::string yaml = uavnav::geometry::ScenarioToYaml(s);
  try {
    Scenario::FromYaml(yaml, "export");
  } catch (const std::invalid_argument& e) {
    uavnav::fuzz::Fail(std::string("the export of a loaded scenario does not load: ") + e.what() +
                       "\n" + yaml);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = uavnav::fuzz::WriteInput(data, size, "scenario.yaml");
  std::optional<Scenario> scenario;
  try {
    scenario.emplace(Scenario::LoadFile(path));
  } catch (const std::invalid_argument& e) {
    uavnav::fuzz::CheckMessage(e.what());
    return 0;
  }
  if (!scenario->has_layout()) {
    CheckExportLoads(*scenario);
    uavnav::geometry::SampleEpisode(*scenario, 7);
    return 0;
  }
  if (!SmallEnough(*scenario)) return 0;
  std::shared_ptr<const Scenario> layout;
  try {
    layout = uavnav::geometry::SampleLayout(*scenario, 0, PathCheck());
  } catch (const std::invalid_argument& e) {
    // No attempt met a constraint: a ConfigError naming it.
    uavnav::fuzz::CheckMessage(e.what());
    return 0;
  }
  CheckExportLoads(*layout);
  uavnav::geometry::SampleEpisodeOn(layout, 3, 0);
  return 0;
}
