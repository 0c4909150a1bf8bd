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
# Where the package is installed: the folder of the interpreter's own prefix that it searches
# (Debian's python3 reads <prefix>/lib/python3.X/dist-packages for /usr and /usr/local, so the
# Debian package and `sudo cmake --install build` need no PYTHONPATH; elsewhere site-packages).
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
          "import sys; v = 'python%d.%d' % sys.version_info[:2]; print('dist-packages' if any(p.endswith(v + '/dist-packages') for p in sys.path) else 'site-packages')"
  OUTPUT_VARIABLE python_packages_kind OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT python_packages_kind)
  set(python_packages_kind site-packages)
endif()
set(python_version_dir "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}")
# A build folder configured when site-packages was the default everywhere moves to the new one.
if(UAVNAV_PYTHON_INSTALL_DIR STREQUAL "${python_version_dir}/site-packages" AND
   NOT python_packages_kind STREQUAL site-packages)
  set_property(CACHE UAVNAV_PYTHON_INSTALL_DIR PROPERTY VALUE
               "${python_version_dir}/${python_packages_kind}")
endif()
set(UAVNAV_PYTHON_INSTALL_DIR "${python_version_dir}/${python_packages_kind}"
    CACHE STRING "Folder under the install prefix that receives the uavnav Python package")
# The package's data folder (its default files; core/include/uavnav/core/data_files.h): the
# build tree's <build>/share/uavnav here, <prefix>/share/uavnav once installed (relative to the
# package, so that the prefix may move).
set(UAVNAV_DATA_DIR_CODE "os.path.normpath(\"${UAVNAV_BUILD_DATA_DIR}\")")
configure_file(uavnav/_paths.py.in ${package_dir}/_paths.py @ONLY)
file(RELATIVE_PATH data_from_package /p/${UAVNAV_PYTHON_INSTALL_DIR}/uavnav
     /p/${UAVNAV_DATA_INSTALL_DIR})
set(UAVNAV_DATA_DIR_CODE
    "os.path.normpath(os.path.join(os.path.dirname(__file__), \"${data_from_package}\"))")
configure_file(uavnav/_paths.py.in ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py @ONLY)
# What the Debian package needs for the module (cmake/uavnav_package.cmake).
math(EXPR python_next_minor "${Python3_VERSION_MINOR} + 1")
set_property(GLOBAL PROPERTY UAVNAV_PYTHON_DEB_DEPENDS
  "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${python_next_minor}), python3-numpy")
set_property(GLOBAL PROPERTY UAVNAV_PYTHON_INSTALL_DIR ${UAVNAV_PYTHON_INSTALL_DIR})
add_custom_target(uavnav_python_files ALL DEPENDS ${copied})
add_dependencies(uavnav_python uavnav_python_files)

install(TARGETS uavnav_python LIBRARY DESTINATION ${UAVNAV_PYTHON_INSTALL_DIR}/uavnav)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py
        DESTINATION ${UAVNAV_PYTHON_INSTALL_DIR}/uavnav)
foreach(file ${python_sources})
  install(FILES uavnav/${file} DESTINATION ${UAVNAV_PYTHON_INSTALL_DIR}/uavnav)
endforeach()
