file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER cli_sources EXCLUDE REGEX ".*/main\\.cpp$")
# `partsynth serve`: the HTTP server of the browser viewer, one file per concern (docs/API.md).
file(GLOB server_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/server/*.cpp)
list(APPEND cli_sources ${server_sources})
# The subcommands as a library, so tests can call them in-process; main.cpp only dispatches.
add_library(partsynth_cli STATIC ${cli_sources})
target_include_directories(partsynth_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(partsynth_cli PUBLIC partsynth_io partsynth_store partsynth_sample partsynth_coanalysis
  partsynth_graph partsynth_param partsynth_explore partsynth_synth CLI11::CLI11
  nlohmann_json::nlohmann_json PkgConfig::HTTPLIB PRIVATE partsynth_warnings)
# Where `serve` finds the viewer and three.js unless --web / --node-modules say otherwise: the
# source tree's when the binary runs from this build folder, else PREFIX/share/partsynth
# beside the installed PREFIX/bin/partsynth (server/server.h).
target_compile_definitions(partsynth_cli PRIVATE
  PARTSYNTH_WEB_DIR="${PROJECT_SOURCE_DIR}/web"
  PARTSYNTH_NODE_MODULES_DIR="${PROJECT_SOURCE_DIR}/node_modules"
  PARTSYNTH_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_executable(partsynth main.cpp)
target_link_libraries(partsynth PRIVATE partsynth_cli partsynth_warnings)
# The version and source commit that `export` writes into GLB provenance extras, regenerated at
# every build (cmake/source_commit.cmake rewrites the header only when the commit changes).
set(PARTSYNTH_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(partsynth_source_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${PARTSYNTH_GENERATED_DIR}/partsynth_source_commit.h
          -P ${PROJECT_SOURCE_DIR}/cmake/source_commit.cmake
  BYPRODUCTS ${PARTSYNTH_GENERATED_DIR}/partsynth_source_commit.h
  COMMENT "" VERBATIM)
add_dependencies(partsynth_cli partsynth_source_commit)
target_include_directories(partsynth_cli PRIVATE ${PARTSYNTH_GENERATED_DIR})
