# Python tests (python3 -m unittest), one ctest entry per file, against the module in
# <build>/python. uavnav_env_trace is the C++ side of the step-for-step equality test.
add_executable(uavnav_env_trace env_trace.cpp)
target_link_libraries(uavnav_env_trace PRIVATE uavnav::hybrid uavnav_warnings)

file(GLOB PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${PYTHON_TESTS})
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME python/${name}
    COMMAND ${Python3_EXECUTABLE} -m unittest -v ${name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python/${name} PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;UAVNAV_SOURCE_DIR=${PROJECT_SOURCE_DIR};UAVNAV_BINARY_DIR=${PROJECT_BINARY_DIR};UAVNAV_CLI=$<TARGET_FILE:uavnav>;UAVNAV_ENV_TRACE=$<TARGET_FILE:uavnav_env_trace>;UAVNAV_PYTHON=${Python3_EXECUTABLE};UAVNAV_PYTHON_INSTALL_DIR=${UAVNAV_PYTHON_INSTALL_DIR}")
endforeach()

# The examples run as smoke tests (a few episodes).
add_test(NAME python/example_random_agent
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/random_agent.py)
add_test(NAME python/example_evaluate_policy
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/evaluate_policy.py 5)
set_tests_properties(python/example_random_agent python/example_evaluate_policy PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")

# The module's thread pool is plain C++: its own Catch2 test (exceptions reach the caller).
add_executable(uavnav_worker_pool_tests worker_pool_test.cpp ${PROJECT_SOURCE_DIR}/python/src/worker_pool.cpp
  $<TARGET_OBJECTS:uavnav_catch_main>)
target_include_directories(uavnav_worker_pool_tests PRIVATE ${PROJECT_SOURCE_DIR}/python/src)
target_link_libraries(uavnav_worker_pool_tests PRIVATE Catch2::Catch2 Threads::Threads uavnav_warnings)
catch_discover_tests(uavnav_worker_pool_tests TEST_PREFIX "python/")
