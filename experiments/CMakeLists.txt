# What measures the navigation system: training runs, evaluation, the benchmark, seed statistics,
# shards and merge, sweeps, recordings. Depends on hybrid; hybrid never on it.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 fingerprints of shards
uavnav_module_sources(EXPERIMENTS_SOURCES)
uavnav_add_module(experiments SOURCES ${EXPERIMENTS_SOURCES}
  PUBLIC_DEPS uavnav::hybrid nlohmann_json::nlohmann_json
  PRIVATE_DEPS uavnav::core_yaml Threads::Threads OpenSSL::Crypto)
