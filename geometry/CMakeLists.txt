find_package(fcl 0.7 REQUIRED)
find_package(yaml-cpp REQUIRED)
# Map files (docs/map_files.md): OctoMap (libfcl-dev pulls liboctomap-dev) and assimp meshes.
find_package(octomap REQUIRED)
find_package(assimp REQUIRED)
uavnav_module_sources(GEOMETRY_SOURCES)
uavnav_add_module(geometry SOURCES ${GEOMETRY_SOURCES}
  PUBLIC_DEPS uavnav::core Eigen3::Eigen
  PRIVATE_DEPS fcl uavnav::core_yaml octomap assimp::assimp)
