# The Python module `uavnav`: a compiled extension `uavnav._uavnav` (pybind11) and a small
# pure-Python package (Gymnasium classes, Box fallback, registration), assembled in
# <build>/python/uavnav so that `PYTHONPATH=<build>/python python3 -c "import uavnav"` works, and
# installed into <prefix>/lib/python3.X/site-packages.
#
# Built for the Python that has Debian's numpy: /usr/bin/python3 by default (a pyenv `python3`
# earlier on PATH usually has no numpy); -DPython3_EXECUTABLE=... picks another one.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  # The interpreter is not instrumented: an ASan module cannot be imported without LD_PRELOAD.
  message(STATUS "uavnav: Python module skipped in a sanitizer build")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the uavnav module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.6 CONFIG)
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
  message(STATUS "uavnav: Python module skipped (needs pybind11-dev, python3-dev, python3-numpy "
                 "for ${Python3_EXECUTABLE})")
  return()
endif()

pybind11_add_module(uavnav_python MODULE
  src/module.cpp src/env_slot.cpp src/worker_pool.cpp src/env_outputs.cpp
  src/single_env_bindings.cpp src/vector_env_bindings.cpp src/policy_bindings.cpp
  src/tools_bindings.cpp src/conversions.cpp)
target_link_libraries(uavnav_python PRIVATE uavnav::experiments uavnav::core_yaml uavnav_warnings)
target_include_directories(uavnav_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set(package_dir ${PROJECT_BINARY_DIR}/python/uavnav)
set_target_properties(uavnav_python PROPERTIES OUTPUT_NAME _uavnav
  LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python part, copied next to the extension on every build.
set(python_sources __init__.py _spaces.py)
set(copied)
foreach(file ${python_sources})
  add_custom_command(OUTPUT ${package_dir}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/uavnav/${file} ${package_dir}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/uavnav/${file})
  list(APPEND copied ${package_dir}/${file})
endforeach()
# Where the package finds configs/ (its default scenario and env files): the source tree here,
# <prefix>/share/uavnav once installed (relative to the package, so `--prefix` works).
set(UAVNAV_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Folder under the install prefix that receives the uavnav Python package")
set(UAVNAV_DATA_DIR_CODE "os.path.normpath(\"${PROJECT_SOURCE_DIR}\")")
configure_file(uavnav/_paths.py.in ${package_dir}/_paths.py @ONLY)
file(RELATIVE_PATH data_from_package /p/${UAVNAV_PYTHON_INSTALL_DIR}/uavnav
     /p/${CMAKE_INSTALL_DATADIR}/uavnav)
set(UAVNAV_DATA_DIR_CODE
    "os.path.normpath(os.path.join(os.path.dirname(__file__), \"${data_from_package}\"))")
configure_file(uavnav/_paths.py.in ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py @ONLY)
add_custom_target(uavnav_python_files ALL DEPENDS ${copied})
add_dependencies(uavnav_python uavnav_python_files)

install(TARGETS uavnav_python LIBRARY DESTINATION ${UAVNAV_PYTHON_INSTALL_DIR}/uavnav)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py
        DESTINATION ${UAVNAV_PYTHON_INSTALL_DIR}/uavnav)
foreach(file ${python_sources})
  install(FILES uavnav/${file} DESTINATION ${UAVNAV_PYTHON_INSTALL_DIR}/uavnav)
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/uavnav/configs)
