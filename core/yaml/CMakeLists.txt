# The one YAML reader of uavnav: typed, bounded reads with nested key paths in every error.
find_package(yaml-cpp REQUIRED)
uavnav_module_sources(CORE_YAML_SOURCES)
uavnav_add_module(core_yaml SOURCES ${CORE_YAML_SOURCES} PUBLIC_DEPS uavnav::core Eigen3::Eigen yaml-cpp)
