# The build's identity for core::VersionString() (`uavnav --version`, the `uavnav_version` of
# summaries, shards, checkpoints and recordings): <build>/generated/uavnav_build_info.h, written
# by cmake/write_build_info.cmake on every build and replaced only when its text changes (so a
# new commit recompiles one file). A build from a tarball without .git says "unknown", or
# -DUAVNAV_GIT_COMMIT=... names the commit.
set(UAVNAV_GIT_COMMIT "" CACHE STRING "The commit to report when the sources are not a git checkout")
set(UAVNAV_BUILD_INFO_DIR ${PROJECT_BINARY_DIR}/generated)
add_custom_target(uavnav_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${UAVNAV_BUILD_INFO_DIR}/uavnav_build_info.h
          -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=$<CONFIG> -DNATIVE=${UAVNAV_NATIVE}
          -DCOMMIT=${UAVNAV_GIT_COMMIT}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_build_info.cmake
  BYPRODUCTS ${UAVNAV_BUILD_INFO_DIR}/uavnav_build_info.h
  VERBATIM)
if(TARGET uavnav_core)
  target_include_directories(uavnav_core PRIVATE ${UAVNAV_BUILD_INFO_DIR})
  add_dependencies(uavnav_core uavnav_build_info)
endif()
