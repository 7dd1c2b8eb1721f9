# One GoogleTest program per stage folder: tests/NAME/*_test.cpp -> test_NAME.
# Real data is looked up at ../shared/datasets relative to the project root (PARTSYNTH_DATASETS
# overrides); tests that need it skip with a message when it is absent.
set(PARTSYNTH_DATASETS "${PROJECT_SOURCE_DIR}/../shared/datasets" CACHE PATH "Real test datasets")

add_library(partsynth_testing INTERFACE)
target_include_directories(partsynth_testing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(partsynth_testing INTERFACE
  PARTSYNTH_DATASETS_DEFAULT="${PARTSYNTH_DATASETS}"
  PARTSYNTH_BINARY_DIR="${PROJECT_BINARY_DIR}"
  PARTSYNTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Floating-point traps in every test program of a debug build (tests/support/fp_traps.cpp):
# compiled once, linked into each suite (an object library, so its static registration is kept).
add_library(partsynth_fp_traps OBJECT support/fp_traps.cpp)
target_link_libraries(partsynth_fp_traps PRIVATE GTest::gtest partsynth_warnings)

function(partsynth_test_suite name)
  cmake_parse_arguments(ARG "" "DIR" "DEPS" ${ARGN})
  if(NOT ARG_DIR)
    set(ARG_DIR ${name})
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_DIR}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${name} ${sources})
  target_link_libraries(test_${name} PRIVATE ${ARG_DEPS} partsynth_testing partsynth_warnings
                        partsynth_fp_traps GTest::gtest_main GTest::gmock)
  # The test programs' own code at -O1 (the libraries they test keep -O3): their compile time
  # is 43 % of a clean build and -O1 cuts it by a quarter, while a test's time is spent in the
  # libraries (docs/BENCHMARKS.md "Build and test time"). GCC 12 at -O1 reports false
  # maybe-uninitialized warnings inside Eigen's storage copies; the libraries keep the warning.
  target_compile_options(test_${name} PRIVATE $<$<CONFIG:Release>:-O1 -Wno-maybe-uninitialized>)
  # Unity build, 8 test files per translation unit: gtest, Eigen and the headers under test are
  # parsed once per batch instead of once per file — the tests' compile time on 2 cores 4 min
  # 46 s → 3 min 5 s wall, 7.3 → 3.4 min CPU. Test files therefore keep their helpers' names
  # distinct across a folder (anonymous namespaces share a batch). GCC's subobject-linkage
  # warning fires on any anonymous-namespace fixture of an included .cpp: off for tests.
  target_compile_options(test_${name} PRIVATE -Wno-subobject-linkage)
  set_target_properties(test_${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  gtest_discover_tests(test_${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
                       DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

partsynth_test_suite(core     DEPS partsynth_core)
partsynth_test_suite(geometry DEPS partsynth_geometry)
partsynth_test_suite(io       DEPS partsynth_io)
partsynth_test_suite(store    DEPS partsynth_store partsynth_io)
partsynth_test_suite(sample   DEPS partsynth_sample partsynth_io)
# The dataset importers (PartNet, ShapeNetCore, ShapeNet-Part) on layouts built from the samples.
partsynth_test_suite(datasets DEPS partsynth_io partsynth_sample)
partsynth_test_suite(graph    DEPS partsynth_graph partsynth_io partsynth_sample)
partsynth_test_suite(param    DEPS partsynth_param partsynth_io partsynth_sample)
partsynth_test_suite(explore  DEPS partsynth_explore partsynth_io partsynth_sample)
partsynth_test_suite(synth    DEPS partsynth_synth partsynth_sample)
partsynth_test_suite(features     DIR coanalysis/features     DEPS partsynth_coanalysis partsynth_io partsynth_sample)
partsynth_test_suite(segmentation DIR coanalysis/segmentation DEPS partsynth_coanalysis partsynth_io partsynth_sample)
partsynth_test_suite(clustering   DIR coanalysis/clustering   DEPS partsynth_coanalysis partsynth_io partsynth_sample)
partsynth_test_suite(preparation  DIR coanalysis/preparation  DEPS partsynth_coanalysis partsynth_io partsynth_sample)
partsynth_test_suite(cli      DEPS partsynth_core partsynth_io partsynth_store partsynth_cli nlohmann_json::nlohmann_json)
# Suites that run the built binary as a user would.
if(TARGET test_clustering)
  add_dependencies(test_clustering partsynth)  # the co-analysis CLI tests run the binary
endif()
foreach(suite test_cli test_synth test_sample)
  if(TARGET ${suite})
    add_dependencies(${suite} partsynth)
  endif()
endforeach()
# `partsynth serve` over HTTP, in-process and as the built binary.
partsynth_test_suite(server   DEPS partsynth_cli PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
if(TARGET test_server)
  add_dependencies(test_server partsynth)
endif()
# Load and soak of `partsynth serve` (tests/load/server_load.cpp, docs/BENCHMARKS.md "Server load
# and slow clients"): a benchmark program that `make bench` runs for 30 s with 50 clients
# (tools/bench.sh); ctest runs a 4 s pass with 12 clients and the slow-client pass, which must
# have no error and keep the probe under its bound.
find_package(Threads REQUIRED)
add_executable(server_load load/server_load.cpp)
target_link_libraries(server_load PRIVATE partsynth_testing nlohmann_json::nlohmann_json
                      Threads::Threads partsynth_warnings)
add_dependencies(server_load partsynth)
add_test(NAME server_load_short
         COMMAND server_load --binary $<TARGET_FILE:partsynth> --seconds 4 --clients 12 --slow 8
                 --shapes 40 --bound-ms 1000
                 --scratch ${PROJECT_BINARY_DIR}/test-scratch/server-load-short)
set_tests_properties(server_load_short PROPERTIES TIMEOUT 300 RESOURCE_LOCK server_load)
# The SDF correlation test of test_features compares with CGAL::sdf_values (one file).
if(TARGET test_features AND TARGET CGAL::CGAL)
  target_link_libraries(test_features PRIVATE CGAL::CGAL)
endif()
# Browser tests (tests/e2e): the viewer (web/) in Debian's chromium through npm playwright-core,
# against `partsynth serve` on the 400-chair sample. They fail with a clear message when
# /usr/bin/chromium or node_modules/playwright-core is missing (make test installs both).
# Unit tests of the viewer's pure functions (node's test runner, no browser).
add_test(NAME web_unit COMMAND node --test ${PROJECT_SOURCE_DIR}/tests/web/)
# One browser test: node tests/e2e/SCRIPT PARTSYNTH_BINARY ARTIFACT_DIR, one at a time.
function(partsynth_e2e_test name script artifacts)
  add_test(NAME ${name}
           COMMAND node ${PROJECT_SOURCE_DIR}/tests/e2e/${script} $<TARGET_FILE:partsynth>
                   ${PROJECT_BINARY_DIR}/${artifacts})
  set_tests_properties(${name} PROPERTIES TIMEOUT 900 RESOURCE_LOCK browser)
endfunction()
partsynth_e2e_test(e2e_viewer viewer.test.mjs e2e-artifacts)
# The co-analysis panels (feature color map, coanalyze job with progress, label painting by
# click / shift-click / ctrl-click, save and reload) on a 12-chair sample.
partsynth_e2e_test(e2e_coanalysis coanalysis.test.mjs e2e-coanalysis-artifacts)
# The editing and collection features of the viewer (copy, proxy, delete edge, upload, remove,
# the parameterization job, fit options, gizmo modes, error messages) on a 40-chair sample.
partsynth_e2e_test(e2e_viewer_edit viewer_edit.test.mjs e2e-edit-artifacts)
# The Remix panel: a remix job with progress, the grid of thumbnails, opening a shape in the
# session, cancelling a long remix.
partsynth_e2e_test(e2e_remix remix.test.mjs e2e-remix-artifacts)
# The first look at the viewer: layout at 1280×860, one drag = one undo step, no missing glyph.
partsynth_e2e_test(e2e_viewer_basics viewer_basics.test.mjs e2e-basics-artifacts)
# 10,000 tiny analyzed shapes: the virtualized list, the last shape, the paged API, explore.
partsynth_e2e_test(e2e_scale scale.test.mjs e2e-scale-artifacts)
# The documentation's ```sh command blocks, run in order in a fresh folder laid out like a fresh
# clone (tests/docs/run_doc_commands.py): README.md and the docs/*.md that have runnable blocks
# (docs/API.md describes HTTP requests, not command lines).
add_test(NAME doc_commands
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/docs/run_doc_commands.py
                 --binary $<TARGET_FILE:partsynth> --source ${PROJECT_SOURCE_DIR}
                 --datasets ${PARTSYNTH_DATASETS} --work ${PROJECT_BINARY_DIR}/doc-commands
                 README.md docs/SCRIPT.md docs/FORMATS.md docs/SAMPLE.md docs/BENCHMARKS.md
                 docs/REMIX.md)
# Under the sanitizers the instrumented binary is 3-5x slower (520 s of 900 measured on a loaded
# machine): twice the time there.
if(PARTSYNTH_SANITIZE)
  set_tests_properties(doc_commands PROPERTIES TIMEOUT 1800)
else()
  set_tests_properties(doc_commands PROPERTIES TIMEOUT 900)
endif()
