# The data folder: what the CLI and the Python module read when the user names no file (the
# default scenario, the bench config, the shipped models, the viewer bundle; the lookup is
# core/include/uavnav/core/data_files.h). Installed as <prefix>/share/uavnav:
#   configs/   every scenario, env, supervisor, training, bench and sweep config
#   models/    the shipped checkpoints, policy files, their logs and README
#   viewer/    uavnav_viewer.js, the replay viewer's bundle (scripts/setup builds it with npm)
# The CLI finds it from its own executable through UAVNAV_DATA_FROM_BINDIR (relative, so an
# installed prefix may move), the Python module from its package (python/CMakeLists.txt). The
# build tree has the same layout at <build>/share/uavnav: links to the source tree's configs/
# and models/ and to <build>/viewer, so a build runs as an install does, with no source path
# compiled in.
set(UAVNAV_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/uavnav)
file(RELATIVE_PATH UAVNAV_DATA_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/uavnav)
# The CLI is built into <build>/apps: its data folder is where the same relative path leads.
get_filename_component(UAVNAV_BUILD_DATA_DIR ${PROJECT_BINARY_DIR}/apps/${UAVNAV_DATA_FROM_BINDIR}
                       ABSOLUTE)
file(MAKE_DIRECTORY ${UAVNAV_BUILD_DATA_DIR} ${PROJECT_BINARY_DIR}/viewer)
foreach(link configs models)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${link} ${UAVNAV_BUILD_DATA_DIR}/${link} SYMBOLIC)
endforeach()
file(CREATE_LINK ${PROJECT_BINARY_DIR}/viewer ${UAVNAV_BUILD_DATA_DIR}/viewer SYMBOLIC)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${UAVNAV_DATA_INSTALL_DIR}/configs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${UAVNAV_DATA_INSTALL_DIR}/models)
# The bundle is built outside CMake (npm, scripts/setup): installed when it is there, and said
# when it is not (`uavnav view` then names the file it looked for).
set(bundle ${PROJECT_BINARY_DIR}/viewer/uavnav_viewer.js)
install(FILES ${bundle} DESTINATION ${UAVNAV_DATA_INSTALL_DIR}/viewer OPTIONAL)
install(CODE "if(NOT EXISTS \"${bundle}\")
  message(WARNING \"uavnav: no viewer bundle at ${bundle}: the install has no uavnav view \"
                  \"(scripts/setup builds it when node and npm are installed)\")
endif()")

# The docs (README, docs/, examples/) where Debian keeps a package's documentation.
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
        PATTERN CMakeLists.txt EXCLUDE PATTERN Doxyfile.in EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples
        PATTERN CMakeLists.txt EXCLUDE)
