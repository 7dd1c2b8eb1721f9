# partsynth_stage(NAME DEPS ...): one static library per stage folder src/partsynth/NAME,
# exported by cmake/install.cmake as partsynth::NAME.
add_library(partsynth_warnings INTERFACE)
target_compile_options(partsynth_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
  $<$<BOOL:${PARTSYNTH_WERROR}>:-Werror>)

function(partsynth_stage name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/partsynth/${name}/*.cpp
                                      ${PROJECT_SOURCE_DIR}/src/partsynth/${name}/*/*.cpp)
  set(includes $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:include>)
  if(sources)
    add_library(partsynth_${name} STATIC ${sources})
    target_include_directories(partsynth_${name} PUBLIC ${includes})
    target_link_libraries(partsynth_${name} PUBLIC ${ARG_DEPS}
                          PRIVATE $<BUILD_INTERFACE:partsynth_warnings>)
    set_target_properties(partsynth_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()
    add_library(partsynth_${name} INTERFACE)
    target_include_directories(partsynth_${name} INTERFACE ${includes})
    target_link_libraries(partsynth_${name} INTERFACE ${ARG_DEPS})
  endif()
  set_target_properties(partsynth_${name} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY PARTSYNTH_STAGES partsynth_${name})
endfunction()
