# libFuzzer targets, one per reader and one for the server's request parsing (docs/FUZZING.md). Configured only with -DPARTSYNTH_FUZZ=ON,
# which also instruments every library (cmake/fuzzing.cmake); `make fuzz` builds and runs them.
set(PARTSYNTH_FUZZERS "")
function(partsynth_fuzzer name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${name} ${name}.cpp fuzz_init.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} partsynth_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(PARTSYNTH_FUZZERS ${PARTSYNTH_FUZZERS} ${name} PARENT_SCOPE)
endfunction()

partsynth_fuzzer(fuzz_off          DEPS partsynth_io)
partsynth_fuzzer(fuzz_obj          DEPS partsynth_io)
partsynth_fuzzer(fuzz_ply          DEPS partsynth_io)
partsynth_fuzzer(fuzz_stl          DEPS partsynth_io)
partsynth_fuzzer(fuzz_gltf         DEPS partsynth_io)
partsynth_fuzzer(fuzz_seg          DEPS partsynth_io)
partsynth_fuzzer(fuzz_label_csv    DEPS partsynth_io)
partsynth_fuzzer(fuzz_manifest     DEPS partsynth_io)
partsynth_fuzzer(fuzz_synth_script DEPS partsynth_synth)
# The server's request path in-process (no socket): the whole CLI library.
partsynth_fuzzer(fuzz_server_request DEPS partsynth_cli)
target_compile_definitions(fuzz_server_request PRIVATE PARTSYNTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_custom_target(fuzzers DEPENDS ${PARTSYNTH_FUZZERS})
