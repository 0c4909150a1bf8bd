# Shared build settings: warnings stay private to our own targets; the native-architecture flag
# is PUBLIC so that every consumer compiles Eigen with the same alignment (ABI) as the library.
add_library(uavnav_warnings INTERFACE)
target_compile_options(uavnav_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  # GCC 12 reports false positives inside Eigen's AVX-512 kernels.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

# uavnav_add_module(<name> SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...)
# Defines the library uavnav_<name>, alias uavnav::<name>, with headers in <name>/include.
function(uavnav_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  if(NOT ARG_SOURCES)
    message(STATUS "uavnav: module ${name} has no sources yet, skipped")
    return()
  endif()
  foreach(dep ${ARG_PUBLIC_DEPS})
    if(dep MATCHES "^uavnav::" AND NOT TARGET ${dep})
      message(STATUS "uavnav: module ${name} skipped, ${dep} is missing")
      return()
    endif()
  endforeach()
  add_library(uavnav_${name} ${ARG_SOURCES})
  add_library(uavnav::${name} ALIAS uavnav_${name})
  set_target_properties(uavnav_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_compile_features(uavnav_${name} PUBLIC cxx_std_17)
  target_include_directories(uavnav_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(uavnav_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS}
    $<BUILD_INTERFACE:uavnav_warnings>)
  if(UAVNAV_NATIVE)
    target_compile_options(uavnav_${name} PUBLIC -march=native)
  endif()
  # A sanitized library needs the sanitizer runtime in whatever links it (also after install).
  if(UAVNAV_SANITIZER_LINK_FLAGS)
    target_link_options(uavnav_${name} INTERFACE ${UAVNAV_SANITIZER_LINK_FLAGS})
  endif()
  # For other CMake projects: the dev component (the uavnav-dev Debian package).
  install(TARGETS uavnav_${name} EXPORT uavnavTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
endfunction()

# uavnav_module_sources(<var>): the module's src/*.cpp (globbed so that parallel work on one
# module never edits a shared list; CONFIGURE_DEPENDS re-globs on every build).
macro(uavnav_module_sources var)
  file(GLOB ${var} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
endmacro()
