# The RL library: depends on Eigen only (no geometry, planning or hybrid code), plus OpenBLAS for
# its single-precision products when available (see uavnav/policy/gemm.h).
uavnav_module_sources(POLICY_SOURCES)
uavnav_add_module(policy SOURCES ${POLICY_SOURCES} PUBLIC_DEPS uavnav::core Eigen3::Eigen)

if(UAVNAV_BLAS)
  # Debian: libopenblas-pthread-dev ships OpenBLASConfig.cmake (plain variables, no target).
  find_package(OpenBLAS CONFIG QUIET)
  if(OpenBLAS_FOUND)
    message(STATUS "uavnav: single-precision GEMMs through OpenBLAS ${OpenBLAS_VERSION}")
    target_compile_definitions(uavnav_policy PRIVATE UAVNAV_POLICY_HAVE_OPENBLAS)
    target_include_directories(uavnav_policy PRIVATE ${OpenBLAS_INCLUDE_DIRS})
    target_link_libraries(uavnav_policy PRIVATE ${OpenBLAS_LIBRARIES})
  else()
    message(STATUS "uavnav: OpenBLAS not found, GEMMs use Eigen's kernel (install libopenblas-pthread-dev)")
  endif()
endif()
