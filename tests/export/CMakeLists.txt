# The exported policies outside the library (label export): uavnav_export_trace records the
# shipped models' observations and actions, check_export.py runs the ONNX files in onnx.checker
# and OpenCV's dnn (python3-onnx, python3-opencv) and compiles the C headers with gcc into
# c_driver.c; both compare with the library's actions (1e-5). Skipped (exit 77) without those
# packages or gcc; scripts/test installs the Python ones.
add_executable(uavnav_export_trace export_trace.cpp)
target_link_libraries(uavnav_export_trace PRIVATE uavnav::hybrid uavnav_warnings)

if(NOT Python3_EXECUTABLE)
  find_package(Python3 COMPONENTS Interpreter)
endif()
find_program(UAVNAV_GCC gcc)
if(Python3_EXECUTABLE AND TARGET uavnav)
  add_test(NAME export/onnx_in_opencv
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_export.py onnx
            $<TARGET_FILE:uavnav> $<TARGET_FILE:uavnav_export_trace> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/onnx)
  add_test(NAME export/c_header
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_export.py c
            $<TARGET_FILE:uavnav> $<TARGET_FILE:uavnav_export_trace> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/c ${UAVNAV_GCC})
  set_tests_properties(export/onnx_in_opencv export/c_header PROPERTIES
    LABELS export SKIP_RETURN_CODE 77 TIMEOUT 600 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()
