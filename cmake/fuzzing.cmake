# PARTSYNTH_FUZZ=ON: every library is compiled with libFuzzer's coverage instrumentation plus
# AddressSanitizer and UndefinedBehaviorSanitizer (any report aborts), and fuzz/ is built.
# Needs clang (Debian: clang-14 and libfuzzer-14-dev); see docs/FUZZING.md. Use a build folder of
# its own: the instrumented libraries are slower and must not be mixed with a normal build.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PARTSYNTH_FUZZ needs clang++ (configure with -DCMAKE_CXX_COMPILER=clang++-14)")
endif()
# Line tables only (-gline-tables-only): the reports keep file:line, the compile is cheaper than -g.
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer -gline-tables-only)
add_link_options(-fsanitize=address,undefined)
