# The hybrid navigation system: the env (the paper's MDP), kinematics, controllers, the supervisor.
find_package(yaml-cpp REQUIRED)
uavnav_module_sources(HYBRID_SOURCES)
uavnav_add_module(hybrid SOURCES ${HYBRID_SOURCES}
  PUBLIC_DEPS uavnav::geometry uavnav::planning uavnav::policy
  PRIVATE_DEPS uavnav::core_yaml)
