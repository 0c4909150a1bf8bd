// Uses the installed library: loads a scenario and prints the clearance at its start point.
#include <cstdio>
#include <memory>

#include <uavnav/geometry/world.h>
#include <uavnav/policy/environment.h>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer SCENARIO.yaml\n");
    return 2;
  }
  auto scenario = std::make_shared<const uavnav::geometry::Scenario>(
      uavnav::geometry::Scenario::LoadFile(argv[1]));
  uavnav::geometry::World world(scenario, 0.3);
  const double clearance = world.MinClearance(scenario->start());
  std::printf("consumer: %s, start clearance %.3f m\n", scenario->name().c_str(), clearance);
  return clearance > 0 ? 0 : 1;
}
