# The API reference: doxygen over the public headers' doc comments, with the README as the main
# page and docs/*.md as pages. `cmake --build build --target docs` writes build/docs/html; the
# target exists only when doxygen is found (graphviz is not needed).
find_package(Doxygen QUIET)
if(NOT DOXYGEN_FOUND)
  message(STATUS "uavnav: doxygen not found, no docs target (apt-get install doxygen)")
  return()
endif()

set(UAVNAV_DOCS_OUTPUT ${CMAKE_CURRENT_BINARY_DIR})
set(include_dirs)
foreach(module core core/yaml geometry planning policy hybrid experiments)
  list(APPEND include_dirs "${PROJECT_SOURCE_DIR}/${module}/include")
endforeach()
set(UAVNAV_DOCS_INPUT)
foreach(dir ${include_dirs})
  string(APPEND UAVNAV_DOCS_INPUT " \"${dir}\"")
endforeach()
# The README (main page), docs/*.md and models/README.md, which the README links to.
string(APPEND UAVNAV_DOCS_INPUT " \"${PROJECT_SOURCE_DIR}/README.md\" \"${CMAKE_CURRENT_SOURCE_DIR}\""
       " \"${PROJECT_SOURCE_DIR}/models/README.md\"")
set(UAVNAV_DOCS_INCLUDE_DIRS)
foreach(dir ${include_dirs})
  string(APPEND UAVNAV_DOCS_INCLUDE_DIRS " \"${dir}\"")
endforeach()
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)

add_custom_target(docs
  COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "doxygen: API reference in ${CMAKE_CURRENT_BINARY_DIR}/html"
  VERBATIM)
