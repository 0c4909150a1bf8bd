# The RL library: depends on Eigen only (no geometry, planning or hybrid code).
uavnav_module_sources(POLICY_SOURCES)
uavnav_add_module(policy SOURCES ${POLICY_SOURCES} PUBLIC_DEPS Eigen3::Eigen)
