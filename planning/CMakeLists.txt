find_package(ompl REQUIRED)
uavnav_module_sources(PLANNING_SOURCES)
uavnav_add_module(planning SOURCES ${PLANNING_SOURCES}
  PUBLIC_DEPS uavnav::geometry
  PRIVATE_DEPS ${OMPL_LIBRARIES})
if(TARGET uavnav_planning)
  target_include_directories(uavnav_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
endif()
