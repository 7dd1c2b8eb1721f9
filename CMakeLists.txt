cmake_minimum_required(VERSION 3.20)
project(partsynth VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(PARTSYNTH_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(PARTSYNTH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PARTSYNTH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(PARTSYNTH_PYTHON "Build the Python module (python/; skipped when pybind11 or NumPy for /usr/bin/python3 is missing)" ON)
option(PARTSYNTH_FUZZ "Instrument the libraries for libFuzzer and build fuzz/ (clang; docs/FUZZING.md)" OFF)

# Sanitizers for every target (CI's second pass: `make sanitize`, address,undefined).
set(PARTSYNTH_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
if(PARTSYNTH_SANITIZE)
  add_compile_options(-fsanitize=${PARTSYNTH_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${PARTSYNTH_SANITIZE})
endif()

include(cmake/dependencies.cmake)
include(cmake/stages.cmake)
if(PARTSYNTH_FUZZ)
  include(cmake/fuzzing.cmake)
endif()

# Library stages, in dependency order (imports go one way: core <- io/store/... <- apps).
partsynth_stage(core     DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)
partsynth_stage(geometry DEPS partsynth_core nanoflann::nanoflann)
partsynth_stage(io       DEPS partsynth_core partsynth_geometry tinyobjloader::tinyobjloader_double TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
partsynth_stage(store    DEPS partsynth_core SQLite::SQLite3)
partsynth_stage(sample   DEPS partsynth_core partsynth_geometry)
partsynth_stage(coanalysis DEPS partsynth_core partsynth_geometry partsynth_store TBB::tbb embree Spectra::Spectra nanoflann::nanoflann Boost::boost)
target_compile_definitions(partsynth_coanalysis PRIVATE PARTSYNTH_EMBREE_MAJOR=${PARTSYNTH_EMBREE_MAJOR})
partsynth_stage(graph    DEPS partsynth_core partsynth_geometry TBB::tbb nanoflann::nanoflann nlohmann_json::nlohmann_json)
partsynth_stage(param    DEPS partsynth_graph partsynth_store TBB::tbb)
partsynth_stage(explore  DEPS partsynth_param nanoflann::nanoflann)
partsynth_stage(synth    DEPS partsynth_explore partsynth_io partsynth_sample)

add_subdirectory(apps/partsynth)

if(PARTSYNTH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PARTSYNTH_PYTHON)
  add_subdirectory(python)
endif()
if(PARTSYNTH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PARTSYNTH_FUZZ)
  add_subdirectory(fuzz)
endif()

# `cmake --install build --prefix P`: executable, libraries, headers, CMake package, pkg-config
# file, the viewer (docs/PYTHON.md "Installing").
include(cmake/install.cmake)
