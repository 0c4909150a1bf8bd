cmake_minimum_required(VERSION 3.16)
project(uavnav VERSION 0.1.0 LANGUAGES CXX)

option(UAVNAV_NATIVE "Compile with -march=native (about 4x faster MLP kernels, see NOTES)" ON)
option(UAVNAV_BLAS "Single-precision GEMMs through OpenBLAS when it is found (about 1.4x faster)" ON)
option(UAVNAV_BUILD_TESTS "Build the Catch2 tests" ON)
option(UAVNAV_BUILD_BENCH "Build the Google Benchmark microbenchmarks" ON)
option(UAVNAV_BUILD_EXAMPLES "Build the examples" ON)
option(UAVNAV_BUILD_PYTHON "Build the Python module uavnav (pybind11; skipped when not found)" ON)
option(UAVNAV_SANITIZE "Build everything with ASan + UBSan, no recovery (the sanitize preset)" OFF)
option(UAVNAV_FUZZ "Build the libFuzzer targets of tests/fuzz with clang (the fuzz preset)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
# Install components: runtime (the CLI, the Python module, configs, models, viewer, docs) and
# dev (headers, libraries, the CMake package); cmake/uavnav_package.cmake packages each.
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME runtime)
# The data folder (configs/, models/, the viewer bundle) installed and in the build tree, the
# docs and examples.
include(cmake/uavnav_install.cmake)
include(cmake/uavnav_helpers.cmake)
include(cmake/uavnav_sanitizers.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

add_subdirectory(core)
include(cmake/uavnav_build_info.cmake)
add_subdirectory(policy)
add_subdirectory(geometry)
add_subdirectory(planning)
add_subdirectory(hybrid)
add_subdirectory(experiments)
add_subdirectory(apps)
# The ROS 1 interface: its ROS-free library always, the nodes when ROS is found (docs/ros.md).
add_subdirectory(ros)
if(UAVNAV_BUILD_PYTHON AND TARGET uavnav::experiments)
  add_subdirectory(python)
endif()

if(UAVNAV_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(UAVNAV_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(UAVNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(UAVNAV_FUZZ)
  # The fuzz preset builds the libraries and tests/fuzz only.
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

# The API reference (doxygen, when found): cmake --build build --target docs -> build/docs/html.
add_subdirectory(docs)

# Package config so that another project can find_package(uavnav).
include(CMakePackageConfigHelpers)
install(EXPORT uavnavTargets NAMESPACE uavnav:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/uavnav
        COMPONENT dev)
configure_package_config_file(cmake/uavnavConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/uavnavConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/uavnav)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/uavnavConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/uavnavConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/uavnavConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/uavnav COMPONENT dev)

# The Debian packages (CPack): cmake --build build --target package, or scripts/package.
include(cmake/uavnav_package.cmake)
