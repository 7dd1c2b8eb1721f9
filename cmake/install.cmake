# `cmake --install BUILD --prefix P` (docs/PYTHON.md "Installing"):
#   P/bin/partsynth                         the CLI
#   P/lib/libpartsynth_*.a, P/include/partsynth/**.h   the library stages and their headers
#   P/lib/cmake/partsynth/                  find_package(partsynth) -> partsynth::partsynth
#                                           (all stages) and partsynth::NAME per stage
#   P/lib/pkgconfig/partsynth.pc            pkg-config --cflags --libs partsynth
#   P/share/partsynth/web, .../node_modules/three   the viewer and the three.js files it loads
#   P/lib/python3.X/dist-packages/partsynth the Python module (python/CMakeLists.txt)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS partsynth RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

get_property(stages GLOBAL PROPERTY PARTSYNTH_STAGES)
# partsynth::partsynth: every stage, for consumers that want the whole library.
add_library(partsynth_package INTERFACE)
target_link_libraries(partsynth_package INTERFACE ${stages})
set_target_properties(partsynth_package PROPERTIES EXPORT_NAME partsynth)
install(TARGETS ${stages} partsynth_package EXPORT partsynthTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/partsynth DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/partsynth)
install(EXPORT partsynthTargets NAMESPACE partsynth:: DESTINATION ${config_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/partsynthConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/partsynthConfig.cmake
                              INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/partsynthConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/partsynthConfig.cmake
              ${PROJECT_BINARY_DIR}/partsynthConfigVersion.cmake DESTINATION ${config_dir})

# pkg-config: the stages in link order (each before what it uses), then their dependencies.
set(PARTSYNTH_PC_LIBS "")
foreach(stage synth explore param graph coanalysis sample io store geometry core)
  if(TARGET partsynth_${stage})
    get_target_property(type partsynth_${stage} TYPE)
    if(type STREQUAL "STATIC_LIBRARY")
      string(APPEND PARTSYNTH_PC_LIBS " -lpartsynth_${stage}")
    endif()
  endif()
endforeach()
file(RELATIVE_PATH PARTSYNTH_PC_INCLUDE_FROM_LIB /prefix/${CMAKE_INSTALL_LIBDIR}
     /prefix/${CMAKE_INSTALL_INCLUDEDIR})
set(PARTSYNTH_PC_EMBREE "-lembree${PARTSYNTH_EMBREE_MAJOR}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/partsynth.pc.in ${PROJECT_BINARY_DIR}/partsynth.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/partsynth.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The viewer and the three.js files its import map names (web/index.html): the module build
# and the two controls it loads. node_modules comes from `npm ci` (tools/install-deps.sh).
set(share_dir ${CMAKE_INSTALL_DATADIR}/partsynth)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/web/ DESTINATION ${share_dir}/web)
set(three ${PROJECT_SOURCE_DIR}/node_modules/three)
if(EXISTS ${three}/build/three.module.js)
  file(GLOB three_build ${three}/build/three.module.js ${three}/build/three.core.js)
  install(FILES ${three_build} DESTINATION ${share_dir}/node_modules/three/build)
  install(FILES ${three}/examples/jsm/controls/OrbitControls.js
                ${three}/examples/jsm/controls/TransformControls.js
          DESTINATION ${share_dir}/node_modules/three/examples/jsm/controls)
  install(FILES ${three}/LICENSE ${three}/package.json DESTINATION ${share_dir}/node_modules/three)
else()
  message(STATUS "partsynth: node_modules/three missing (npm ci): `cmake --install` will not "
                 "install three.js; an installed `partsynth serve` says so")
endif()
