# partsynth_stage(NAME DEPS ...): one static library per stage folder src/partsynth/NAME.
add_library(partsynth_warnings INTERFACE)
target_compile_options(partsynth_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
  $<$<BOOL:${PARTSYNTH_WERROR}>:-Werror>)

function(partsynth_stage name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/partsynth/${name}/*.cpp
                                      ${PROJECT_SOURCE_DIR}/src/partsynth/${name}/*/*.cpp)
  if(sources)
    add_library(partsynth_${name} STATIC ${sources})
    target_include_directories(partsynth_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(partsynth_${name} PUBLIC ${ARG_DEPS} PRIVATE partsynth_warnings)
    set_target_properties(partsynth_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()
    add_library(partsynth_${name} INTERFACE)
    target_include_directories(partsynth_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(partsynth_${name} INTERFACE ${ARG_DEPS})
  endif()
endfunction()
