# Every third-party library, found once, from Debian's packages (see ../shared/design/TOOLCHAIN.md).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED CONFIG)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
find_package(CLI11 2 REQUIRED CONFIG)
find_package(tinyobjloader REQUIRED CONFIG)  # no version: its version string is "2rc10"
find_package(TinyGLTF REQUIRED CONFIG)
find_package(nanoflann REQUIRED CONFIG)
find_package(Threads REQUIRED)
# Embree (target: embree; ray casting for the SDF): Debian 13 ships Embree 4, Debian 12 Embree 3.
# The major version found selects the header and API in src/partsynth/coanalysis/features/sdf.cpp
# (compile definition PARTSYNTH_EMBREE_MAJOR, set in CMakeLists.txt).
find_package(embree 4 QUIET CONFIG)
if(NOT embree_FOUND)
  find_package(embree 3 REQUIRED CONFIG)
endif()
set(PARTSYNTH_EMBREE_MAJOR ${embree_VERSION_MAJOR})
message(STATUS "partsynth: Embree ${embree_VERSION}")
find_package(Spectra 1.0 REQUIRED CONFIG)       # sparse eigensolvers (normalized cuts)
find_package(Boost REQUIRED)                    # header-only Boost.Graph (max-flow of the label refinement)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
if(PARTSYNTH_BUILD_TESTS)
  find_package(GTest REQUIRED CONFIG)
  include(GoogleTest)
endif()
if(PARTSYNTH_BUILD_BENCH)
  find_package(benchmark REQUIRED CONFIG)
endif()
if(PARTSYNTH_BUILD_BENCH OR PARTSYNTH_BUILD_TESTS)
  # Peer of the SDF (features_bench, test_features). No version in find_package: CGAL's version
  # file accepts only its own major version, and Debian 12 ships 5.5, Debian 13 6.0.
  find_package(CGAL REQUIRED)
  if(CGAL_VERSION VERSION_LESS 5.5)
    message(FATAL_ERROR "partsynth: CGAL >= 5.5 required, found ${CGAL_VERSION}")
  endif()
endif()
