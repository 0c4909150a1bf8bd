find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 fingerprints of shards
uavnav_module_sources(HYBRID_SOURCES)
uavnav_add_module(hybrid SOURCES ${HYBRID_SOURCES}
  PUBLIC_DEPS uavnav::geometry uavnav::planning uavnav::policy nlohmann_json::nlohmann_json
  PRIVATE_DEPS uavnav::core_yaml Threads::Threads OpenSSL::Crypto)
