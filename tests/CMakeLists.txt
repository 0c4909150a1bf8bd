find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(uavnav_catch_main OBJECT catch_main.cpp)
target_link_libraries(uavnav_catch_main PUBLIC Catch2::Catch2)

# One test binary per module folder: tests/<module>/*_test.cpp -> uavnav_<module>_tests.
set(TEST_LINK_core uavnav::core_yaml)  # core tests link std and yaml-cpp only
set(TEST_LINK_geometry uavnav::geometry)
set(TEST_LINK_planning uavnav::planning)
set(TEST_LINK_policy uavnav::policy)  # policy tests link no UAV code at all
set(TEST_LINK_hybrid uavnav::hybrid)  # the navigation system alone
set(TEST_LINK_experiments uavnav::experiments)
set(TEST_LINK_apps uavnav::experiments)
set(TEST_LINK_ros uavnav::ros)  # the ROS interface's ROS-free logic: no master, no ROS headers
foreach(module core geometry planning policy hybrid experiments apps ros)
  file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(TEST_SOURCES AND TARGET ${TEST_LINK_${module}})
    add_executable(uavnav_${module}_tests ${TEST_SOURCES} $<TARGET_OBJECTS:uavnav_catch_main>)
    target_link_libraries(uavnav_${module}_tests PRIVATE ${TEST_LINK_${module}} Catch2::Catch2 uavnav_warnings)
    target_include_directories(uavnav_${module}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(uavnav_${module}_tests PRIVATE
      UAVNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      UAVNAV_BINARY_DIR="${PROJECT_BINARY_DIR}"
      UAVNAV_CLI="${PROJECT_BINARY_DIR}/apps/uavnav")
    if(TARGET uavnav)
      add_dependencies(uavnav_${module}_tests uavnav)
    endif()
    catch_discover_tests(uavnav_${module}_tests TEST_PREFIX "${module}/")
  endif()
endforeach()

# tests/planning/motion_validator_test.cpp checks an internal OMPL class against OMPL's own.
if(TARGET uavnav_planning_tests)
  target_include_directories(uavnav_planning_tests SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(uavnav_planning_tests PRIVATE ${OMPL_LIBRARIES})
endif()

# tests/geometry/map_file_test.cpp writes its OctoMaps with the octomap API (docs/map_files.md).
# tests/experiments/map_file_flight_test.cpp likewise.
find_package(octomap REQUIRED)
foreach(module geometry experiments)
  if(TARGET uavnav_${module}_tests)
    target_link_libraries(uavnav_${module}_tests PRIVATE octomap)
  endif()
endforeach()

# The fuzz harnesses, replaying their seed corpora and regression inputs (tests/fuzz).
add_subdirectory(fuzz)

# The ONNX and C exports against the library's actions (tests/export).
if(TARGET uavnav::hybrid)
  add_subdirectory(export)
endif()

# The Python module's tests (when the module is built).
if(TARGET uavnav_python)
  add_subdirectory(python)
endif()

# The ROS 1 interface against a real master that each test starts on 127.0.0.1 (label ros;
# tests/ros/ros_system_test.py with Debian's python3 and rospy; skipped, exit 77, without ROS).
if(TARGET uavnav_node AND TARGET uavnav)
  # The real-time cases fly missions_test episode 1000013 (a 21 s mission).
  # nodelet flies the first 5 of closed_loop's missions through the navigation nodelet.
  foreach(case closed_loop odometry_gap obstacle_gap restart malformed launch_bag nodelet)
    set(seed 1000013)
    set(missions 20)
    if(case STREQUAL closed_loop OR case STREQUAL nodelet)
      set(seed 1000000)
    endif()
    if(case STREQUAL nodelet)
      set(missions 5)
    endif()
    add_test(NAME ros_system/${case}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ros/ros_system_test.py ${case}
              --build ${PROJECT_BINARY_DIR} --source ${PROJECT_SOURCE_DIR} --seed ${seed}
              --missions ${missions} --work ${CMAKE_CURRENT_BINARY_DIR}/ros_system/${case})
    set_tests_properties(ros_system/${case} PROPERTIES LABELS ros SKIP_RETURN_CODE 77 TIMEOUT 900)
  endforeach()
endif()

# A separate CMake project that finds the installed package and links every module.
add_test(NAME install/consumer_project
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -DNATIVE=${UAVNAV_NATIVE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer_test.cmake)
set_tests_properties(install/consumer_project PROPERTIES LABELS install)

# uavnav installed and used from an empty folder with the source and build trees out of reach
# (label install): into a temporary prefix, and as the Debian packages of this build (root
# only: apt-get install into overlays of /usr, /etc, /var that vanish after the test; skipped,
# exit 77, otherwise). tests/install/use_installed_test.sh says what each checks.
if(TARGET uavnav)
  foreach(mode prefix deb)
    add_test(NAME install/use_installed_${mode}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/use_installed_test.sh ${mode}
              ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} "${UAVNAV_PYTHON_INSTALL_DIR}")
    set_tests_properties(install/use_installed_${mode} PROPERTIES
      LABELS install SKIP_RETURN_CODE 77 TIMEOUT 900)
  endforeach()
endif()

# The replay viewer in headless Chromium (label browser): scripts/test installs Debian's chromium
# and playwright-core (npm, into <build>/browser-test); skipped (exit 77) only without chromium.
add_test(NAME browser/viewer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/run_viewer_test.sh $<TARGET_FILE:uavnav>
          ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(browser/viewer PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 600
  ENVIRONMENT "UAVNAV_BROWSER_MODULES=${PROJECT_BINARY_DIR}/browser-test/node_modules")

# A real single-node Slurm cluster on localhost runs a tiny `uavnav sweep --slurm` (label slurm;
# skipped, exit 77, without root or the Debian packages that scripts/test installs).
if(TARGET uavnav)
  add_test(NAME slurm/sweep_on_a_local_cluster
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/sweep_on_slurm_test.sh $<TARGET_FILE:uavnav> ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm/sweep_on_a_local_cluster PROPERTIES
    LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)
endif()
