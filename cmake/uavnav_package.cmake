# The Debian packages, made by CPack from the install components (CMakeLists.txt):
#   uavnav_<version>_<arch>.deb      runtime: /usr/bin/uavnav, the Python module, configs/,
#                                    models/ and the viewer in /usr/share/uavnav, the docs and
#                                    examples in /usr/share/doc/uavnav
#   uavnav-dev_<version>_<arch>.deb  dev: headers, static libraries, the CMake package
# `cmake --build build --target package` packages the build as it is configured (by default
# -march=native: for this machine kind; `uavnav --version` says so); scripts/package makes a
# portable build first. The runtime package's library dependencies are read from the binaries
# by dpkg-shlibdeps (Debian's own package names and versions); the others are named below.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME uavnav)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "uavnav")
set(CPACK_PACKAGE_CONTACT "uavnav maintainers <uavnav@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "learning-based UAV navigation among moving obstacles (SAC, safety supervisor, RRT*)")
set(CPACK_PACKAGE_DESCRIPTION
    "uavnav flies a UAV through static and moving obstacles with a Soft Actor-Critic policy, a
safety supervisor with emergency maneuvers, and OMPL RRT* reference paths. This package holds
the uavnav command-line tool, the Python module, the scenario and training configs, the shipped
trained models and the browser replay viewer.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME uavnav)
get_property(python_depends GLOBAL PROPERTY UAVNAV_PYTHON_DEB_DEPENDS)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "${python_depends}")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SUGGESTS "chromium | firefox-esr, python3-matplotlib, python3-gymnasium")

# What find_package(uavnav) finds again (cmake/uavnavConfig.cmake.in) and OMPL's Boost parts
# (NOTES.md), by their Debian -dev packages.
set(CPACK_DEBIAN_DEV_PACKAGE_NAME uavnav-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(dev_depends "uavnav (= ${PROJECT_VERSION}), libeigen3-dev, libfcl-dev, liboctomap-dev, libassimp-dev, libccd-dev, libyaml-cpp-dev, libompl-dev, libboost-serialization-dev, libboost-filesystem-dev, libboost-system-dev, nlohmann-json3-dev, libssl-dev")
# A build with OpenBLAS (policy/CMakeLists.txt) exports its libopenblas.so to the consumers.
if(TARGET uavnav_policy)
  get_target_property(policy_links uavnav_policy LINK_LIBRARIES)
  if(policy_links MATCHES "openblas")
    string(APPEND dev_depends ", libopenblas-pthread-dev")
  endif()
endif()
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "${dev_depends}")
set(CPACK_DEBIAN_DEV_PACKAGE_SHLIBDEPS OFF)

set(CPACK_COMPONENT_RUNTIME_DISPLAY_NAME "uavnav tool, Python module, data")
set(CPACK_COMPONENT_DEV_DISPLAY_NAME "uavnav headers, libraries, CMake package")
set(CPACK_COMPONENT_DEV_DEPENDS runtime)
# Packages go to <build>/packages, away from the build's own files.
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/packages)
include(CPack)
