# What every module shares (std only, so that policy may use it): input errors, DEMAND, the
# portable RNG and MixSeed, atomic file writes, enum name tables.
uavnav_module_sources(CORE_SOURCES)
uavnav_add_module(core SOURCES ${CORE_SOURCES} PUBLIC_DEPS Threads::Threads)

# The one YAML reader (yaml-cpp), in a part that only the YAML users link.
add_subdirectory(yaml)
