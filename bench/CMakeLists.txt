# One Google Benchmark program per bench/*_bench.cpp; results go to docs/BENCHMARKS.md.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE partsynth_cli benchmark::benchmark partsynth_warnings)
  target_compile_definitions(${name} PRIVATE
    PARTSYNTH_DATASETS_DEFAULT="${PROJECT_SOURCE_DIR}/../shared/datasets")
endforeach()
# features_bench compares our SDF with CGAL::sdf_values: only it links CGAL.
if(TARGET features_bench AND TARGET CGAL::CGAL)
  target_link_libraries(features_bench PRIVATE CGAL::CGAL)
endif()
